//! Diagnostics: what the analyzer could not do or found suspicious, reported beside the
//! figures instead of silently guessing (unresolved names, unparsable files, missing
//! configured files or items, and the fairness flags of the measurement).

use std::path::PathBuf;

use serde::Serialize;

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// The figures may be wrong because of it.
    Warning,
    /// Information about a limit of the analysis.
    Note,
}

/// What kind of problem a diagnostic reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// A configured file does not exist or cannot be read.
    MissingFile,
    /// A Rust or XML file does not parse (or nests too deeply to parse); its items are not
    /// counted.
    ParseError,
    /// A source or tree XML file that is not valid UTF-8; its items are not counted.
    NotUtf8,
    /// A `mod` declaration (through `#[path]`) naming a file that contains it; the module
    /// is not loaded again.
    ModuleCycle,
    /// A `mod name;` declaration whose file does not exist.
    MissingModule,
    /// A configured framework item (component item, constructor, XML node type) does not
    /// exist in the parsed crates.
    MissingItem,
    /// A path into an analyzed crate, or a type name, that the analyzer cannot resolve.
    UnresolvedName,
    /// A configured implementation file that is not part of any configured crate's module
    /// tree (it is analyzed as a standalone module).
    NotInCrate,
    /// A tree XML element that names no known node type.
    UnknownXmlElement,
    /// A macro whose body does not parse as expressions; references in it are not seen.
    OpaqueMacro,
    /// Fairness: a domain item that not every implementation of its task uses.
    DomainItemNotShared,
    /// Fairness: the domain file references a framework.
    FrameworkInDomain,
    /// Fairness: an implementation references another approach's framework.
    ForeignFramework,
    /// Fairness: an implementation or domain file references task code outside its own
    /// files, its domain file and the runner's interface.
    OutsideTaskCode,
    /// A registration under an id that is no string literal: its node type counts at the
    /// registration.
    UnnamedRegistration,
    /// Fairness: measured code that is not rustfmt-clean.
    NotRustfmtClean,
    /// Fairness: measured code that uses `#[rustfmt::skip]`.
    RustfmtSkip,
    /// `rustfmt` could not be run, so formatting was not checked.
    RustfmtUnavailable,
}

/// One diagnostic, located when a location is known.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub struct Diagnostic {
    /// How serious it is.
    pub severity: Severity,
    /// What kind of problem.
    pub kind: Kind,
    /// The file, relative to the configuration's folder when possible.
    pub file: Option<PathBuf>,
    /// 1-based line, 0 when unknown.
    pub line: usize,
    /// 1-based column, 0 when unknown.
    pub column: usize,
    /// The message.
    pub message: String,
}

impl Diagnostic {
    /// A warning of this kind.
    pub fn warning(kind: Kind, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            kind,
            file: None,
            line: 0,
            column: 0,
            message: message.into(),
        }
    }

    /// A note of this kind.
    pub fn note(kind: Kind, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Note,
            ..Diagnostic::warning(kind, message)
        }
    }

    /// The same diagnostic located at a file position.
    pub fn at(mut self, file: impl Into<PathBuf>, line: usize, column: usize) -> Self {
        self.file = Some(file.into());
        self.line = line;
        self.column = column;
        self
    }
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let severity = match self.severity {
            Severity::Warning => "warning",
            Severity::Note => "note",
        };
        write!(f, "{severity}")?;
        if let Some(file) = &self.file {
            write!(f, " {}", file.display())?;
            if self.line > 0 {
                write!(f, ":{}", self.line)?;
                if self.column > 0 {
                    write!(f, ":{}", self.column)?;
                }
            }
        }
        write!(f, ": {}", self.message)
    }
}

/// Sorts and removes duplicate diagnostics.
pub fn normalize(diagnostics: &mut Vec<Diagnostic>) {
    diagnostics.sort();
    diagnostics.dedup();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_shows_location_and_dedup_removes_repeats() {
        let d = Diagnostic::warning(Kind::ParseError, "expected `;`").at("a/b.rs", 3, 7);
        assert_eq!(d.to_string(), "warning a/b.rs:3:7: expected `;`");
        let mut all = vec![d.clone(), Diagnostic::note(Kind::OpaqueMacro, "m"), d];
        normalize(&mut all);
        assert_eq!(all.len(), 2);
        assert_eq!(all[0].severity, Severity::Warning);
    }
}
