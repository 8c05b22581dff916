//! Output files written whole or not at all: an [`OutputFile`] is written under a temporary
//! name beside its destination and renamed into place when complete, so an interrupted or
//! failed command leaves the previous file (or none) rather than a truncated one. Creating
//! one checks, before any work, that the destination is a writable file path, and
//! [`distinct`] that no two outputs of one command share a path.

use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

/// A file being written: its destination and the temporary file beside it.
#[derive(Debug)]
pub struct OutputFile {
    path: PathBuf,
    partial: PathBuf,
}

impl OutputFile {
    /// Prepares `path`: fails when it is a folder or its folder is not writable.
    pub fn new(path: &Path) -> anyhow::Result<OutputFile> {
        if path.is_dir() {
            bail!("{} is a folder, not a file", path.display());
        }
        let name = path
            .file_name()
            .with_context(|| format!("{} is not a file name", path.display()))?;
        let partial = path.with_file_name(format!(".partial-{}", name.to_string_lossy()));
        std::fs::write(&partial, b"")
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(OutputFile {
            path: path.to_owned(),
            partial,
        })
    }

    /// The destination.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file to write into.
    pub fn partial(&self) -> &Path {
        &self.partial
    }

    /// Writes `bytes` to the temporary file and renames it into place.
    pub fn write(self, bytes: &[u8]) -> anyhow::Result<()> {
        std::fs::write(&self.partial, bytes)
            .with_context(|| format!("cannot write {}", self.path.display()))?;
        self.commit()
    }

    /// Renames the temporary file, written by someone else, into place.
    pub fn commit(self) -> anyhow::Result<()> {
        std::fs::rename(&self.partial, &self.path)
            .with_context(|| format!("cannot write {}", self.path.display()))
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.partial);
    }
}

/// Checks, before any work, that `path` (the value of `option`) can be written as a file:
/// not a folder, in a folder that exists.
pub fn check_path(option: &str, path: &Path) -> anyhow::Result<()> {
    if path.is_dir() {
        bail!("{option} {} is a folder, not a file", path.display());
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(parent) = parent
        && !parent.is_dir()
    {
        bail!(
            "{option} {}: the folder {} does not exist",
            path.display(),
            parent.display()
        );
    }
    Ok(())
}

/// Fails, naming both options, when two of `outputs` (option name, path) are one file.
pub fn distinct(outputs: &[(&str, Option<&Path>)]) -> anyhow::Result<()> {
    let resolved: Vec<(&str, PathBuf)> = outputs
        .iter()
        .filter_map(|(option, path)| path.map(|p| (*option, absolute(p))))
        .collect();
    for (i, (first, a)) in resolved.iter().enumerate() {
        if let Some((second, _)) = resolved[i + 1..].iter().find(|(_, b)| b == a) {
            bail!(
                "{first} and {second} name the same file {}: one would replace the other",
                a.display()
            );
        }
    }
    Ok(())
}

/// `path` made absolute, with its folder's links resolved when the folder exists.
fn absolute(path: &Path) -> PathBuf {
    let path = std::path::absolute(path).unwrap_or_else(|_| path.to_owned());
    match (path.parent(), path.file_name()) {
        (Some(parent), Some(name)) => parent
            .canonicalize()
            .map_or_else(|_| path.clone(), |p| p.join(name)),
        _ => path,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_outputs_on_one_path_are_refused() {
        let a = Path::new("out/x.png");
        let err = distinct(&[
            ("--record", Some(a)),
            ("--plot", Some(Path::new("out/./x.png"))),
        ])
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("--record and --plot name the same file"),
            "{err}"
        );
        distinct(&[
            ("--record", Some(a)),
            ("--plot", None),
            ("--x", Some(Path::new("y"))),
        ])
        .unwrap();
    }

    #[test]
    fn a_file_appears_complete_or_not_at_all() {
        let dir = std::env::temp_dir().join(format!("harness-output-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.txt");
        std::fs::write(&path, "old").unwrap();
        let out = OutputFile::new(&path).unwrap();
        drop(out);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        OutputFile::new(&path).unwrap().write(b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        let err = OutputFile::new(&dir).unwrap_err().to_string();
        assert!(err.contains("is a folder"), "{err}");
    }
}
