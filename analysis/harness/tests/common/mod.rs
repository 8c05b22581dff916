//! Helpers the harness CLI tests share: running the binary and reading what it printed.
// Each test crate uses a part of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the harness binary with `args` from the `analysis` crate's directory.
pub fn harness(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the harness binary starts")
}

/// What a run printed on standard output.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// What a run printed on standard error.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A path for `name` in the directory of the test crate `group` under cargo's scratch
/// directory, with no file there yet.
pub fn scratch_path(group: &str, name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(group);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// Copies `from` into `to`, folders included.
pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

/// A fresh copy, in the scratch directory of `group`, of what the workspace's reuse
/// analysis measures: the measured crates' sources, `reuse.toml` and
/// `reports/baseline.json`; returns its root.
pub fn measured_copy(group: &str, name: &str) -> PathBuf {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let root = scratch_path(group, name);
    let _ = std::fs::remove_dir_all(&root);
    let config = analysis::reuse::Config::load(&workspace.join("reuse.toml")).unwrap();
    for crate_root in config.crates.values() {
        let src = crate_root.parent().unwrap();
        copy_tree(&workspace.join(src), &root.join(src));
    }
    std::fs::copy(workspace.join("reuse.toml"), root.join("reuse.toml")).unwrap();
    std::fs::create_dir_all(root.join("reports")).unwrap();
    let baseline = workspace.join("reports/baseline.json");
    std::fs::copy(baseline, root.join("reports/baseline.json")).unwrap();
    root
}
