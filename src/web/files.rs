//! Files in the browser: its own file picker and dropped files read into bytes, and downloads
//! of what the window exports. What is read is bounded before a byte of it is: a file larger
//! than the picker allows is refused from its size.

use crate::app::opened::Opened;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, channel};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

/// Opens the browser's file picker for files matching `accept` (".png,.jpg"); the file chosen
/// arrives on the receiver once read. `None` where the page has no document to pick in.
pub fn pick(
    ctx: &egui::Context,
    accept: &str,
    max: u64,
) -> Option<Receiver<Result<Opened, String>>> {
    let document = web_sys::window()?.document()?;
    let input: web_sys::HtmlInputElement =
        document.create_element("input").ok()?.dyn_into().ok()?;
    input.set_type("file");
    input.set_accept(accept);
    let (tx, rx) = channel();
    let (chosen, repaint) = (input.clone(), ctx.clone());
    let on_change = Closure::once_into_js(move || {
        if let Some(file) = chosen.files().and_then(|list| list.get(0)) {
            read_into(file, max, tx, repaint);
        }
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    // The click comes within the frame that saw the user's, so the browser lets it open.
    input.click();
    Some(rx)
}

/// Reads a file the browser handed over (a drop); it arrives on the receiver.
pub fn read(
    ctx: &egui::Context,
    file: web_sys::File,
    max: u64,
) -> Receiver<Result<Opened, String>> {
    let (tx, rx) = channel();
    read_into(file, max, tx, ctx.clone());
    rx
}

/// Reads `file` (refused unread past `max` bytes) and sends it, then asks for a frame.
fn read_into(
    file: web_sys::File,
    max: u64,
    tx: std::sync::mpsc::Sender<Result<Opened, String>>,
    repaint: egui::Context,
) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.name();
        let size = file.size() as u64;
        let read = if size > max {
            Err(format!(
                "{name} is {size} bytes, more than the {max} a file opened here may have"
            ))
        } else {
            match wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await {
                Ok(buffer) => Ok(Opened::Bytes {
                    name: PathBuf::from(&name),
                    bytes: js_sys::Uint8Array::new(&buffer).to_vec().into(),
                }),
                Err(_) => Err(format!("the browser could not read {name}")),
            }
        };
        let _ = tx.send(read);
        repaint.request_repaint();
    });
}

/// Offers `bytes` as a download named `name`. `Err` is one line.
pub fn download(name: &str, bytes: &[u8]) -> Result<(), String> {
    let fail = |what: &str| format!("the browser could not start the download of {name} ({what})");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no document"))?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/octet-stream");
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("no blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("no URL"))?;
    let link: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .ok()
        .and_then(|e| e.dyn_into().ok())
        .ok_or_else(|| fail("no link"))?;
    link.set_href(&url);
    link.set_download(name);
    link.click();
    // The download has taken its copy once the click is handled; the URL can go after that.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(window) = web_sys::window() {
        let _ = window
            .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}
