//! The formatting check of the measured files: lines are counted on rustfmt-formatted code,
//! so every measured file that `rustfmt --check` would change is flagged. A `rustfmt`
//! process checks a batch of files in the background ([`start`]) while the analysis goes on,
//! and [`Pending::finish`] collects what it found; it picks up the workspace's
//! `rustfmt.toml`.

use std::path::PathBuf;
use std::process::{Child, Command, Stdio};

use super::diagnostics::{Diagnostic, Kind};

/// A `rustfmt --check` of some files, running.
#[derive(Debug)]
pub struct Pending {
    /// The files (pairs of the path to open and the path to show).
    files: Vec<(PathBuf, PathBuf)>,
    /// The process, or why it could not be started; None for no files.
    child: Option<std::io::Result<Child>>,
}

/// Starts checking `files` (pairs of the path to open and the path to show).
pub fn start(files: Vec<(PathBuf, PathBuf)>, edition: &str) -> Pending {
    let child = (!files.is_empty()).then(|| {
        Command::new("rustfmt")
            .arg("--check")
            .arg("--edition")
            .arg(edition)
            .args(files.iter().map(|(path, _)| path))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
    });
    Pending { files, child }
}

impl Pending {
    /// Waits for the check; one diagnostic per file that is not formatted, or one note
    /// when rustfmt cannot be run.
    pub fn finish(self) -> Vec<Diagnostic> {
        let Some(child) = self.child else {
            return Vec::new();
        };
        diagnose(&self.files, child.and_then(Child::wait_with_output))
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
