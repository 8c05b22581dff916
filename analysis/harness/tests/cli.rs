//! The harness binary as a new user meets it.

mod common;

use common::harness;

#[test]
fn help_lists_the_subcommands_and_the_default_report() {
    let out = harness(&["--help"]);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success());
    for needle in [
        "Usage: harness",
        "report",
        "check",
        "eval",
        "(the default command)",
    ] {
        assert!(text.contains(needle), "{needle:?} not in the help:\n{text}");
    }
}

#[test]
fn no_arguments_regenerates_the_report_from_the_workspace_root() {
    // The tests run in analysis/harness, which holds no reuse.toml: the default command is
    // the report, and it says where to run it.
    let out = harness(&[]);
    assert!(!out.status.success());
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("reuse.toml not found: run the harness from the workspace root"),
        "{text}"
    );
}

#[test]
fn unknown_subcommand_is_an_error() {
    let out = harness(&["no-such-command"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-command"));
}
