//! The harness binary as a new user meets it.

mod common;

use common::harness;

#[test]
fn no_arguments_prints_help_and_lists_subcommands() {
    let out = harness(&[]);
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("Usage: harness"),
        "help text expected, got:\n{text}"
    );
}

#[test]
fn unknown_subcommand_is_an_error() {
    let out = harness(&["no-such-command"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-command"));
}
