//! The analyzer's errors: only problems that stop the whole analysis (an unreadable or
//! invalid configuration). Everything else is a [`super::diagnostics::Diagnostic`].

use std::path::PathBuf;

/// An error that stops the analysis.
#[derive(Debug, thiserror::Error)]
pub enum ReuseError {
    /// A file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The configuration is not valid TOML, does not follow the schema, or names a crate or
    /// approach it does not define.
    #[error("{}:{line}:{column}: {message}", path.display())]
    Config {
        /// The configuration file.
        path: PathBuf,
        /// 1-based line (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        column: usize,
        /// What is wrong.
        message: String,
    },
}
