//! Help → *Guide for this view*: the page of the guide (`docs/`) that answers the task the
//! view in use is for, opened in the browser. In the browser build it is the site's own copy
//! (`guide/`, which `scripts/build-web.sh` builds beside the page); on the desktop, a local
//! copy: the web book `scripts/build-guide.sh` builds, beside the program or in the checkout
//! it was built from, else the guide's Markdown page in that checkout.

use super::state::View;
use std::path::{Path, PathBuf};

/// The guide's page for a view (its file name without `.md`) and the heading on it.
pub fn page(view: View) -> (&'static str, &'static str) {
    match view {
        // One technique, large: tuning α by eye on the sphere and the user's asset.
        View::Single => ("artists", "3-move-α-and-read-the-number"),
        // The talk's figure: the framework, taught.
        View::Figure1 => ("teaching", "1-the-framework-in-one-picture"),
        // Two techniques and their difference: figures for a paper.
        View::Compare => (
            "figures",
            "2-two-techniques-and-their-difference-zoomed-onto-the-band",
        ),
    }
}

/// Where the guide's page for `view` is, as an address to open; `None` on a desktop with no
/// copy of the guide.
pub fn url(view: View) -> Option<String> {
    let (stem, anchor) = page(view);
    if cfg!(target_arch = "wasm32") {
        // Relative to the page: the site carries the book in guide/.
        return Some(format!("guide/{stem}.html#{anchor}"));
    }
    let exe_dir = std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf));
    let checkout = Path::new(env!("CARGO_MANIFEST_DIR"));
    local(exe_dir.as_deref(), checkout, stem, anchor)
}

/// The first local copy of the page: the web book in `guide/` beside the program (an installed
/// copy), then in the checkout's `dist/guide/` or `dist/web/guide/`, then the Markdown page in
/// the checkout's `docs/`.
pub fn local(exe_dir: Option<&Path>, checkout: &Path, stem: &str, anchor: &str) -> Option<String> {
    let books: Vec<PathBuf> = exe_dir
        .map(|d| d.join("guide"))
        .into_iter()
        .chain([
            checkout.join("dist").join("guide"),
            checkout.join("dist").join("web").join("guide"),
        ])
        .collect();
    let html = books
        .iter()
        .map(|b| b.join(format!("{stem}.html")))
        .find(|p| p.is_file());
    let markdown =
        || Some(checkout.join("docs").join(format!("{stem}.md"))).filter(|p| p.is_file());
    let file = html.or_else(markdown)?;
    Some(format!("{}#{anchor}", file_url(&file)))
}

/// A `file://` address for an absolute path, with the characters a URL cannot hold escaped.
fn file_url(path: &Path) -> String {
    let mut url = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                url.push(byte as char)
            }
            b'\\' => url.push('/'),
            _ => url.push_str(&format!("%{byte:02X}")),
        }
    }
    url
}

/// What the status bar says where no copy of the guide is on this machine.
pub const MISSING: &str = "No copy of the guide here: `bash scripts/build-guide.sh` in the checkout \
                           builds it into dist/guide/ (or read docs/ on the code host)";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_view_names_a_page_and_a_heading_of_the_guide() {
        let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
        for view in View::ALL {
            let (stem, anchor) = page(view);
            let text = std::fs::read_to_string(docs.join(format!("{stem}.md")))
                .unwrap_or_else(|e| panic!("docs/{stem}.md: {e}"));
            // The heading's anchor as the code host and the web book make it.
            let found = text.lines().filter_map(|l| l.strip_prefix("## ")).any(|h| {
                let slug: String = h
                    .to_lowercase()
                    .chars()
                    .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-')
                    .map(|c| if c == ' ' { '-' } else { c })
                    .collect();
                slug == anchor
            });
            assert!(found, "docs/{stem}.md has no heading #{anchor}");
        }
    }

    #[test]
    fn the_book_comes_before_the_markdown_and_nothing_is_none() {
        let dir = tempfile::tempdir().unwrap();
        let checkout = dir.path().join("my checkout");
        std::fs::create_dir_all(checkout.join("docs")).unwrap();
        assert_eq!(local(None, &checkout, "artists", "a"), None);
        std::fs::write(checkout.join("docs/artists.md"), "# A").unwrap();
        let md = local(None, &checkout, "artists", "a").unwrap();
        assert!(
            md.starts_with("file://") && md.ends_with("/my%20checkout/docs/artists.md#a"),
            "{md}"
        );
        std::fs::create_dir_all(checkout.join("dist/guide")).unwrap();
        std::fs::write(checkout.join("dist/guide/artists.html"), "<p>").unwrap();
        let html = local(None, &checkout, "artists", "a").unwrap();
        assert!(html.ends_with("/dist/guide/artists.html#a"), "{html}");
        let exe = dir.path().join("bin");
        std::fs::create_dir_all(exe.join("guide")).unwrap();
        std::fs::write(exe.join("guide/artists.html"), "<p>").unwrap();
        let installed = local(Some(&exe), &checkout, "artists", "a").unwrap();
        assert!(
            installed.ends_with("/bin/guide/artists.html#a"),
            "{installed}"
        );
    }
}
