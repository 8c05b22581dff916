//! The sources this binary was built from: the digest of every Rust source, tree XML,
//! world and data file it compiles in (embedded by `build.rs`), checked against the files
//! on disk before `run`, `eval`, `report` and `check` describe them. A binary built before
//! a tree or source was edited would otherwise run the old code while the analysis reads
//! the new files; it refuses instead, naming the files, and asks for a rebuild.

use std::path::{Path, PathBuf};

use anyhow::bail;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

mod embedded {
    include!(concat!(env!("OUT_DIR"), "/sources.rs"));
}

/// The folder the binary was built in (the workspace root), for commands that take no
/// configuration file.
pub fn build_root() -> PathBuf {
    PathBuf::from(embedded::BUILD_ROOT)
}

/// The files under `root` whose contents differ from the ones compiled in, or that are
/// missing, each with what differs.
pub fn changed(root: &Path) -> Vec<String> {
    embedded::SOURCES
        .iter()
        .filter_map(|(path, digest)| match std::fs::read(root.join(path)) {
            Ok(bytes) if hex(&Sha256::digest(&bytes)) == *digest => None,
            Ok(_) => Some(format!("{path} (changed)")),
            Err(_) => Some(format!("{path} (missing)")),
        })
        .collect()
}

/// Fails, naming the files, when the sources under `root` are not the ones compiled in.
pub fn check(root: &Path) -> anyhow::Result<()> {
    let changed = changed(root);
    if changed.is_empty() {
        return Ok(());
    }
    let shown: Vec<&str> = changed.iter().take(10).map(String::as_str).collect();
    let more = changed.len().saturating_sub(shown.len());
    let folder = if root.as_os_str().is_empty() {
        Path::new(".")
    } else {
        root
    };
    bail!(
        "the sources in {} differ from the ones this binary was built from: {}{}; rebuild it \
         (`cargo build --release`, or run it through `cargo run --release --`)",
        folder.display(),
        shown.join(", "),
        if more > 0 {
            format!(" and {more} more")
        } else {
            String::new()
        }
    )
}

/// [`check`] against the folder the binary was built in, when that folder is still there
/// (a binary copied to another machine has nothing on disk to contradict).
pub fn check_build_root() -> anyhow::Result<()> {
    let root = build_root();
    if root.is_dir() { check(&root) } else { Ok(()) }
}

/// [`check`] when `root` is the folder the binary was built in. `check` measures whatever
/// tree its configuration names (a copy of the workspace with edits, for example), but
/// on the workspace it was built from, the figures must describe the code it runs.
pub fn check_if_built_here(root: &Path) -> anyhow::Result<()> {
    let here = if root.as_os_str().is_empty() {
        Path::new(".")
    } else {
        root
    };
    match here.canonicalize() {
        Ok(folder) if folder == build_root() => check(root),
        _ => Ok(()),
    }
}

/// What a record says about the binary that made it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stamp {
    /// The git commit checked out where the binary ran (`unknown` outside git).
    pub commit: String,
    /// The digest of the sources compiled in.
    pub sources: String,
}

impl Stamp {
    /// The stamp of this binary, with the commit checked out in `root`.
    pub fn current(root: &Path) -> Stamp {
        let commit = std::process::Command::new("git")
            .args(["rev-parse", "HEAD"])
            .current_dir(root)
            .output()
            .ok()
            .filter(|out| out.status.success())
            .map_or_else(
                || "unknown".to_string(),
                |out| String::from_utf8_lossy(&out.stdout).trim().to_string(),
            );
        Stamp {
            commit,
            sources: embedded::DIGEST.to_string(),
        }
    }
}

/// Lower-case hex of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_build_tree_holds_the_sources_compiled_in() {
        assert!(embedded::SOURCES.len() > 100, "{}", embedded::SOURCES.len());
        assert!(
            embedded::SOURCES
                .iter()
                .any(|(p, _)| *p == "tasks/src/t1_navigation/classical_bt.xml")
        );
        check(&build_root()).unwrap();
    }

    #[test]
    fn an_edited_tree_is_named() {
        let dir = std::env::temp_dir().join(format!("harness-sources-{}", std::process::id()));
        let tree = "tasks/src/t1_navigation/classical_bt.xml";
        for (path, _) in embedded::SOURCES {
            let to = dir.join(path);
            std::fs::create_dir_all(to.parent().unwrap()).unwrap();
            std::fs::copy(build_root().join(path), &to).unwrap();
        }
        check(&dir).unwrap();
        std::fs::write(dir.join(tree), "<root/>").unwrap();
        let err = check(&dir).unwrap_err().to_string();
        assert!(err.contains(&format!("{tree} (changed)")), "{err}");
        assert!(err.contains("rebuild"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
