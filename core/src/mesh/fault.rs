//! What is wrong with a mesh file, as the OBJ and glTF readers find it before the file's path
//! is attached and it becomes [`crate::Error::MeshFile`]: the kind of problem and the sentence
//! that names the first bad value.

use std::fmt::Display;

/// One problem in a mesh file. Every kind carries the sentence the user reads, naming the
/// line, accessor or node and the value that is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Fault {
    /// The bytes break the format's grammar: not UTF-8, not JSON or GLB, a cut-short header,
    /// bad base64, a vertex line that is not numbers.
    #[error("{0}")]
    Malformed(String),
    /// Values the format can hold but the file gets wrong against each other: an index past
    /// its list, attribute counts that disagree, a node reached twice.
    #[error("{0}")]
    Inconsistent(String),
    /// A part of the format this tool does not read: a required extension, sparse
    /// accessors, quantized components, an external path outside the file's folder.
    #[error("{0}")]
    Unsupported(String),
    /// More geometry than a mesh may have here ([`super::MAX_TRIANGLES`] triangles or as
    /// many vertices).
    #[error("{0}")]
    TooLarge(String),
}

impl Fault {
    /// The same problem with `context` (where it is: a line, an accessor) before its sentence.
    #[must_use]
    pub fn within(self, context: impl Display) -> Self {
        let at = |s: String| format!("{context}: {s}");
        match self {
            Self::Malformed(s) => Self::Malformed(at(s)),
            Self::Inconsistent(s) => Self::Inconsistent(at(s)),
            Self::Unsupported(s) => Self::Unsupported(at(s)),
            Self::TooLarge(s) => Self::TooLarge(at(s)),
        }
    }
}

/// A missing piece named by a fixed sentence ("its buffer view is missing") is malformed.
impl From<&str> for Fault {
    fn from(s: &str) -> Self {
        Self::Malformed(s.to_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn context_keeps_the_kind_and_leads_the_sentence() {
        let f = Fault::Inconsistent("index 9 is past 3 vertices".into()).within("line 4");
        assert_eq!(
            f,
            Fault::Inconsistent("line 4: index 9 is past 3 vertices".into())
        );
        assert_eq!(f.to_string(), "line 4: index 9 is past 3 vertices");
        assert!(matches!(Fault::from("gone"), Fault::Malformed(_)));
    }
}
