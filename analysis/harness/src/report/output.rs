//! The report's folder, written whole or not at all: [`ReportDir::lock`] takes an
//! exclusive lock on the folder (a second report on the same folder is refused at once,
//! not interleaved), the report is written into a staging folder beside it, and
//! [`ReportDir::commit`] carries over what the report does not write (the baseline, a
//! user's own files) and swaps the staging folder in. A report that fails or is killed
//! before the swap leaves the folder as it was; the staging folder it leaves behind is
//! removed by the next report.
//!
//! The swap is two renames (the old folder aside, the new one in place); a report killed
//! between them leaves the old folder aside under `.<name>.old`, and the next report puts
//! it back before it starts.

use std::fs::File;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

/// What the report itself writes into its folder; everything else there is carried over.
const WRITTEN: [&str; 3] = ["data", "figures", "REPORT.md"];

/// A locked report folder and the staging folder the new report is written into.
#[derive(Debug)]
pub struct ReportDir {
    out: PathBuf,
    staging: PathBuf,
    aside: PathBuf,
    committed: bool,
    /// Held until the swap: the lock on the folder.
    _lock: File,
}

/// `dir/.<name of path>.<suffix>`: a sibling of `path` that listings of `dir` keep apart.
fn sibling(path: &Path, suffix: &str) -> anyhow::Result<PathBuf> {
    let name = path
        .file_name()
        .with_context(|| format!("{} has no folder name", path.display()))?;
    Ok(path.with_file_name(format!(".{}.{suffix}", name.to_string_lossy())))
}

impl ReportDir {
    /// Creates `out` if needed, puts back a folder a killed report left aside, locks `out`
    /// against other reports and prepares an empty staging folder beside it.
    pub fn lock(out: &Path) -> anyhow::Result<ReportDir> {
        let staging = sibling(out, "partial")?;
        let aside = sibling(out, "old")?;
        if !out.exists() && aside.is_dir() {
            std::fs::rename(&aside, out).with_context(|| {
                format!(
                    "cannot put back {} (left aside by an interrupted report) as {}",
                    aside.display(),
                    out.display()
                )
            })?;
            eprintln!(
                "put back {} as it was before an interrupted report",
                out.display()
            );
        }
        if out.exists() && !out.is_dir() {
            bail!("{} is not a folder", out.display());
        }
        std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
        let lock = File::open(out).with_context(|| format!("cannot open {}", out.display()))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => bail!(
                "another report is writing {} now; wait for it to finish",
                out.display()
            ),
            Err(std::fs::TryLockError::Error(err)) => {
                return Err(err).with_context(|| format!("cannot lock {}", out.display()));
            }
        }
        for stale in [&staging, &aside] {
            if stale.exists() {
                std::fs::remove_dir_all(stale)
                    .with_context(|| format!("cannot remove {}", stale.display()))?;
            }
        }
        std::fs::create_dir(&staging)
            .with_context(|| format!("cannot create {}", staging.display()))?;
        Ok(ReportDir {
            out: out.to_owned(),
            staging,
            aside,
            committed: false,
            _lock: lock,
        })
    }

    /// The folder the new report is written into.
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Copies into the staging folder every entry of the report's folder that the report
    /// does not write and the staging folder does not already hold (a baseline written
    /// there wins), then swaps the staging folder in.
    pub fn commit(mut self) -> anyhow::Result<()> {
        for entry in std::fs::read_dir(&self.out)
            .with_context(|| format!("cannot list {}", self.out.display()))?
        {
            let entry = entry.with_context(|| format!("cannot list {}", self.out.display()))?;
            let name = entry.file_name();
            let target = self.staging.join(&name);
            if WRITTEN.iter().any(|w| name == *w) || target.exists() {
                continue;
            }
            copy_tree(&entry.path(), &target)?;
        }
        std::fs::rename(&self.out, &self.aside)
            .with_context(|| format!("cannot move {} aside", self.out.display()))?;
        std::fs::rename(&self.staging, &self.out).with_context(|| {
            format!(
                "cannot move the new report into {} (the old one is in {})",
                self.out.display(),
                self.aside.display()
            )
        })?;
        self.committed = true;
        std::fs::remove_dir_all(&self.aside)
            .with_context(|| format!("cannot remove {}", self.aside.display()))
    }
}

impl Drop for ReportDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// Copies the file or folder `from` to `to`.
fn copy_tree(from: &Path, to: &Path) -> anyhow::Result<()> {
    if from.is_dir() {
        std::fs::create_dir(to).with_context(|| format!("cannot create {}", to.display()))?;
        for entry in
            std::fs::read_dir(from).with_context(|| format!("cannot list {}", from.display()))?
        {
            let entry = entry.with_context(|| format!("cannot list {}", from.display()))?;
            copy_tree(&entry.path(), &to.join(entry.file_name()))?;
        }
        Ok(())
    } else {
        std::fs::copy(from, to)
            .map(drop)
            .with_context(|| format!("cannot copy {} to {}", from.display(), to.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("harness-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_committed_report_replaces_what_it_writes_and_keeps_the_rest() {
        let root = scratch("commit");
        let out = root.join("reports");
        std::fs::create_dir_all(out.join("data")).unwrap();
        std::fs::write(out.join("data/stale.csv"), "old").unwrap();
        std::fs::write(out.join("baseline.json"), "{}").unwrap();
        std::fs::write(out.join("REPORT.md"), "old").unwrap();
        let dir = ReportDir::lock(&out).unwrap();
        std::fs::create_dir(dir.staging().join("data")).unwrap();
        std::fs::write(dir.staging().join("data/new.csv"), "new").unwrap();
        std::fs::write(dir.staging().join("REPORT.md"), "new").unwrap();
        dir.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("REPORT.md")).unwrap(),
            "new"
        );
        assert!(out.join("data/new.csv").exists());
        assert!(!out.join("data/stale.csv").exists());
        assert_eq!(
            std::fs::read_to_string(out.join("baseline.json")).unwrap(),
            "{}"
        );
        let names: Vec<_> = std::fs::read_dir(&root)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["reports"], "nothing left beside the folder");
    }

    #[test]
    fn an_abandoned_report_leaves_the_folder_as_it_was() {
        let root = scratch("abandon");
        let out = root.join("reports");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("REPORT.md"), "old").unwrap();
        let dir = ReportDir::lock(&out).unwrap();
        std::fs::write(dir.staging().join("REPORT.md"), "half").unwrap();
        drop(dir);
        assert_eq!(
            std::fs::read_to_string(out.join("REPORT.md")).unwrap(),
            "old"
        );
        assert_eq!(std::fs::read_dir(&root).unwrap().count(), 1);
    }

    #[test]
    fn a_second_report_on_the_folder_is_refused_while_the_first_runs() {
        let out = scratch("lock").join("reports");
        let first = ReportDir::lock(&out).unwrap();
        let err = ReportDir::lock(&out).unwrap_err().to_string();
        assert!(err.contains("another report is writing"), "{err}");
        drop(first);
        ReportDir::lock(&out).unwrap();
    }

    #[test]
    fn a_folder_left_aside_by_a_killed_swap_is_put_back() {
        let root = scratch("aside");
        let out = root.join("reports");
        let aside = root.join(".reports.old");
        std::fs::create_dir_all(&aside).unwrap();
        std::fs::write(aside.join("REPORT.md"), "old").unwrap();
        let dir = ReportDir::lock(&out).unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("REPORT.md")).unwrap(),
            "old"
        );
        drop(dir);
        assert!(!aside.exists());
    }

    #[test]
    fn a_file_is_not_a_report_folder() {
        let file = scratch("file").join("reports");
        std::fs::write(&file, "").unwrap();
        let err = ReportDir::lock(&file).unwrap_err().to_string();
        assert!(err.contains("is not a folder"), "{err}");
    }
}
