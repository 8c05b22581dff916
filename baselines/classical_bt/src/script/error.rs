//! Errors of scripts: syntax errors found when a tree is built, and evaluation errors
//! raised while ticking.

use std::fmt;

/// A syntax error at a byte offset of the script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SyntaxError {
    /// Byte offset in the script where the error was found.
    pub offset: usize,
    /// What is wrong.
    pub message: String,
}

impl SyntaxError {
    pub(crate) fn new(offset: usize, message: impl Into<String>) -> Self {
        Self {
            offset,
            message: message.into(),
        }
    }

    /// The 1-based character column of the error in the (one-line) script.
    pub fn column_in(&self, script: &str) -> usize {
        script[..self.offset.min(script.len())].chars().count() + 1
    }
}

impl fmt::Display for SyntaxError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at offset {}: {}", self.offset, self.message)
    }
}
