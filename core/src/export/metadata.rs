//! What an exported file records about how it was made.

use crate::colormap::Colormap;
use crate::field::Field;
use crate::grid::GridSize;

/// Key–value pairs written into PNG text chunks and EXR header attributes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Metadata {
    /// The entries, in order. Keys are short ASCII words.
    pub entries: Vec<(String, String)>,
}

impl Metadata {
    /// The software entry alone.
    pub fn software() -> Self {
        let mut m = Self::default();
        m.push(
            "Software",
            concat!("terminator-explorer ", env!("CARGO_PKG_VERSION")),
        );
        m
    }

    /// Everything that decides a heatmap: technique, parameters, quantity, grid and colour map.
    pub fn for_field(field: &Field, size: GridSize, colormap: Option<Colormap>) -> Self {
        let mut m = Self::software();
        m.push("Technique", field.technique.id());
        if let Some(u) = field.technique.user() {
            m.push_user(u);
        }
        m.push("Parameters", &field.params.summary());
        m.push("Quantity", field.quantity.id());
        m.push("Grid", &size.to_string());
        if !size.window.is_full() {
            m.push(
                "Window",
                &format!(
                    "x {}:{}, y {}:{} (radians)",
                    size.window.x0, size.window.x1, size.window.y0, size.window.y1
                ),
            );
        }
        if let Some(c) = colormap {
            m.push("Colormap", c.name());
        }
        m.push(
            "Convention",
            "x = angle(Ns, Ng) in [0, pi/2] left to right; y = signed angle(Ns, wi) in [-pi/2, pi/2] top to bottom, negative toward Ng; cell centres",
        );
        m
    }

    /// Records a user technique's expression and parameter values, so the file says how to
    /// remake it.
    pub fn push_user(&mut self, u: &crate::UserRef) {
        let name = &u.technique.name;
        self.push("Expression", &format!("{name}: {}", u.technique.expr));
        if !u.technique.params.is_empty() {
            self.push("Values", &format!("{name}: {}", u.values_summary()));
        }
    }

    /// Adds an entry; the value is folded onto one line without control characters (no NUL,
    /// no newline), whatever a user technique's name or expression holds.
    pub fn push(&mut self, key: &str, value: &str) {
        let value = crate::text::excerpt(value, usize::MAX);
        self.entries.push((key.to_owned(), value));
    }

    /// The value of the first entry with this key.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.entries
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}
