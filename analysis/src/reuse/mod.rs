//! The reuse analyzer: reads Rust sources (syn) and behavior-tree XML, and computes for each
//! task implementation how much of it is reused framework code, following the metric
//! definitions of `docs/metrics.md`. It reads sources only: it never builds, links or runs
//! the code it measures.
//!
//! Pipeline: [`config`] names the crates, approaches, components and tasks; [`parse`]
//! builds the [`model`] (modules, items, impls, raw references collected by [`refs`]);
//! [`resolve`] resolves names through `use` declarations; [`reach`] computes what each
//! implementation reaches; [`lines`] counts code lines with tokei and [`tokens`] Rust
//! tokens; [`clones`] finds the glue copied between tasks; [`change`] measures the
//! configured changes with [`diff`]; [`analyze`] puts it all together into a
//! [`report::Report`], with [`ordering`] ranking each task's approaches
//! under every rule and [`diagnostics`] for everything it could not do; [`render`] prints
//! the tables.

pub mod analyze;
pub mod change;
pub mod clones;
pub mod config;
pub mod diagnostics;
pub mod diff;
pub mod error;
pub mod lines;
pub mod macros;
pub mod model;
pub mod ordering;
pub mod parse;
pub mod reach;
pub mod refs;
pub mod render;
pub mod report;
pub mod resolve;
pub mod rustfmt;
pub mod tokens;
pub mod xml;

pub use analyze::analyze;
pub use config::Config;
pub use error::ReuseError;
pub use report::Report;

/// Loads a configuration file and analyzes what it describes.
pub fn analyze_file(path: &std::path::Path) -> Result<Report, ReuseError> {
    let config = Config::load(path)?;
    Ok(analyze(&config))
}
