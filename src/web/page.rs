//! The page's address: where the app is served from, and the fragment (`#…`) that holds the
//! view as a link (see [`crate::app::link`]).

/// The page's address without its fragment: what a copied link starts with.
pub fn address() -> String {
    let Some(location) = web_sys::window().map(|w| w.location()) else {
        return String::new();
    };
    let part = |p: Result<String, wasm_bindgen::JsValue>| p.unwrap_or_default();
    format!(
        "{}{}{}",
        part(location.origin()),
        part(location.pathname()),
        part(location.search())
    )
}

/// The address's fragment, without its `#` ("" when there is none).
pub fn fragment() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .map(|h| h.trim_start_matches('#').to_owned())
        .unwrap_or_default()
}

/// Puts `fragment` in the address bar in place of the one there, without a new history entry
/// or a reload: the address is always a link to what is on screen.
pub fn replace_fragment(fragment: &str) {
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        let url = format!("#{fragment}");
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url));
    }
}
