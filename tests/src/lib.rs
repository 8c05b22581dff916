//! Helpers for the workspace's end-to-end tests: locating and running the `harness` binary.
#![deny(missing_docs)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The workspace root (the folder of the root `Cargo.toml`).
pub fn workspace_root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests crate lives one level below the workspace root")
}

/// Path of the `harness` binary, built once per test process with the same cargo that runs
/// the tests (so `cargo test -p tests` alone works too).
pub fn harness_path() -> &'static Path {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
        let status = Command::new(cargo)
            .args(["build", "--quiet", "-p", "analysis", "--bin", "harness"])
            .current_dir(workspace_root())
            .status()
            .expect("cargo can be started to build the harness");
        assert!(status.success(), "building the harness failed");
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| workspace_root().join("target"));
        target.join("debug").join("harness")
    })
}

/// Runs the harness with `args` in the workspace root and returns its output.
pub fn run_harness(args: &[&str]) -> Output {
    Command::new(harness_path())
        .args(args)
        .current_dir(workspace_root())
        .output()
        .expect("the harness binary can be started")
}
