//! The expression language's two refusals, kept low in the layers so that the crate's
//! [`crate::Error`] can carry them: where a user expression fails to parse, and why a declared
//! parameter cannot be used. The language itself is [`crate::expr`].

use std::fmt;

/// A parse error: where (0-based character index) and what was expected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// The character index of the problem.
    pub pos: usize,
    /// What went wrong and what was expected.
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at column {}: {}", self.pos + 1, self.message)
    }
}

impl std::error::Error for ParseError {}

/// Why a declared parameter cannot be used (see [`crate::expr::check_params`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// The name is not letters, digits and `_`, or names a built-in variable.
    #[error("parameter name '{0}' is not allowed (letters, digits and _, not a built-in variable)")]
    BadName(String),
    /// The name is declared twice.
    #[error("parameter '{0}' is declared twice")]
    Twice(String),
    /// The range is empty or not finite, or the default lies outside it.
    #[error(
        "parameter '{name}' needs finite min < max and a default between them (min {min}, max {max}, default {default})"
    )]
    BadRange {
        /// The parameter.
        name: String,
        /// Its declared minimum.
        min: f32,
        /// Its declared maximum.
        max: f32,
        /// Its declared default.
        default: f32,
    },
}
