//! The formatting check of the measured files: lines are counted on rustfmt-formatted code,
//! so every measured file that `rustfmt --check` would change is flagged. [`Checks`] starts
//! a `rustfmt` process on each batch of files as soon as the analysis knows them (the files
//! that may be measured, as they load), so the checks run beside the analysis, and
//! [`Checks::finish`] collects what they found for the files measured in the end; it picks
//! up the workspace's `rustfmt.toml`.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use super::diagnostics::{Diagnostic, Kind};

/// The formatting checks of one analysis, each file checked at most once.
#[derive(Debug)]
pub struct Checks {
    edition: String,
    /// The files checked, by the path shown.
    started: HashSet<PathBuf>,
    pending: Vec<Pending>,
}

impl Checks {
    /// No check started yet; `edition` is the Rust edition rustfmt parses with.
    pub fn new(edition: &str) -> Self {
        Checks {
            edition: edition.to_string(),
            started: HashSet::new(),
            pending: Vec::new(),
        }
    }

    /// Starts checking those of `files` not checked yet, each with the path to open and the
    /// path to show.
    pub fn start(&mut self, files: impl IntoIterator<Item = (PathBuf, PathBuf)>) {
        let batch: Vec<(PathBuf, PathBuf)> = files
            .into_iter()
            .filter(|(_, display)| self.started.insert(display.clone()))
            .collect();
        if !batch.is_empty() {
            self.pending.push(start(batch, &self.edition));
        }
    }

    /// Takes over the checks another started (on a loader's thread).
    pub fn append(&mut self, other: Checks) {
        self.started.extend(other.started);
        self.pending.extend(other.pending);
    }

    /// Waits for every check: one diagnostic per file that `keep` accepts (by its path
    /// shown) and that is not formatted, and one note for each check of such files that
    /// could not be run.
    pub fn finish(self, keep: impl Fn(&Path) -> bool) -> Vec<Diagnostic> {
        let mut out = Vec::new();
        for check in self.pending {
            let kept = check.files.iter().any(|(_, display)| keep(display));
            let found = check.finish();
            if !kept {
                continue;
            }
            out.extend(
                found
                    .into_iter()
                    .filter(|d| d.file.as_deref().is_none_or(&keep)),
            );
        }
        out
    }
}

/// A `rustfmt --check` of some files, running.
#[derive(Debug)]
struct Pending {
    /// The files (pairs of the path to open and the path to show).
    files: Vec<(PathBuf, PathBuf)>,
    /// The process, or why it could not be started.
    child: std::io::Result<Child>,
}

/// Starts checking `files` (pairs of the path to open and the path to show).
fn start(files: Vec<(PathBuf, PathBuf)>, edition: &str) -> Pending {
    let child = Command::new("rustfmt")
        .arg("--check")
        .arg("--edition")
        .arg(edition)
        // each file alone: by default rustfmt also checks every out-of-line module of a
        // file it is given, which would check a crate root's whole crate again
        .arg("--config")
        .arg("skip_children=true")
        .args(files.iter().map(|(path, _)| path))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    Pending { files, child }
}

impl Pending {
    /// Waits for the check; one diagnostic per file that is not formatted, or one note
    /// when rustfmt cannot be run.
    fn finish(self) -> Vec<Diagnostic> {
        diagnose(&self.files, self.child.and_then(Child::wait_with_output))
    }
}

fn diagnose(
    files: &[(PathBuf, PathBuf)],
    output: std::io::Result<std::process::Output>,
) -> Vec<Diagnostic> {
    let output = match output {
        Ok(output) => output,
        Err(err) => {
            return vec![Diagnostic::note(
                Kind::RustfmtUnavailable,
                format!("cannot run rustfmt ({err}); formatting of measured code is not checked"),
            )];
        }
    };
    let stdout = String::from_utf8_lossy(&output.stdout);
    let mut out = Vec::new();
    for (path, line) in stdout.lines().filter_map(diff_location) {
        if let Some((_, display)) = files.iter().find(|(p, _)| *p == path)
            && !out
                .iter()
                .any(|d: &Diagnostic| d.file.as_ref() == Some(display))
        {
            out.push(
                Diagnostic::warning(
                    Kind::NotRustfmtClean,
                    "measured code is not rustfmt-clean (`rustfmt --check` would change it)",
                )
                .at(display, line, 1),
            );
        }
    }
    if out.is_empty() && !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let first = stderr.lines().next().unwrap_or("no message");
        out.push(Diagnostic::note(
            Kind::RustfmtUnavailable,
            format!("rustfmt --check failed without a diff ({first}); formatting is not checked"),
        ));
    }
    out
}

/// Parses `Diff in /path/file.rs:12:` (the line rustfmt prints before each hunk).
fn diff_location(line: &str) -> Option<(PathBuf, usize)> {
    let rest = line
        .strip_prefix("Diff in ")?
        .trim_end()
        .strip_suffix(':')?;
    let (path, number) = rest.rsplit_once(':')?;
    Some((PathBuf::from(path), number.parse().ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_diff_headers() {
        assert_eq!(
            diff_location("Diff in /a/b c.rs:12:"),
            Some((PathBuf::from("/a/b c.rs"), 12))
        );
        assert_eq!(diff_location("-fn f(){}"), None);
    }
}
