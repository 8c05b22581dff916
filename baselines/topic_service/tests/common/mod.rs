//! Helpers of the DDS tests: entering the private network namespace and spawning peer
//! processes of the same test binary.
// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::process::{Child, Command, Output, Stdio};
use std::time::Duration;

use test_support::netns;

/// Set in the environment of a peer process, to its role.
const ROLE: &str = "TOPIC_SERVICE_TEST_ROLE";
/// How long one run inside the namespace may take.
const RUN_LIMIT: Duration = Duration::from_secs(120);

/// Whether this process is inside the private namespace; if not, runs `test_name` there and
/// asserts that it passed.
pub fn in_private_network(test_name: &str) -> bool {
    if netns::is_inside() {
        return true;
    }
    let run = netns::run_test_inside(test_name, RUN_LIMIT).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        run.passed(),
        "{test_name} inside `unshare -n` failed:\n--- stdout\n{}\n--- stderr\n{}",
        run.stdout,
        run.stderr
    );
    false
}

/// The role of this process if it is a peer spawned by [`spawn_peer`].
pub fn role() -> Option<String> {
    std::env::var(ROLE).ok()
}

/// Starts this test binary again as a peer process with `role`, running `test_name` (which
/// must check [`role`]); it inherits the namespace.
pub fn spawn_peer(test_name: &str, role: &str) -> Child {
    Command::new(std::env::current_exe().expect("the test binary's path"))
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env(ROLE, role)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the peer process")
}

/// Waits for a child, failing the test if it runs past `limit`.
pub fn wait_with_limit(child: Child, limit: Duration, what: &str) -> Output {
    netns::wait_with_limit(child, limit, what).unwrap_or_else(|e| panic!("{e}"))
}
