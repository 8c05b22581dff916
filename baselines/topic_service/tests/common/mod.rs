//! Running DDS tests inside a private network namespace, and spawning peer processes.
//!
//! A DDS test calls [`in_private_network`] first: outside the namespace it re-executes the
//! same test binary, filtered to exactly that test, under `unshare -n` with `lo` brought up,
//! and checks that the inner run passed; inside, it returns `true` and the test does its
//! work, where no packet can leave the machine.
// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Set in the environment of runs inside the namespace.
const INSIDE: &str = "TOPIC_SERVICE_TEST_NETNS";
/// Set in the environment of a peer process, to its role.
const ROLE: &str = "TOPIC_SERVICE_TEST_ROLE";
/// How long one run inside the namespace may take.
const RUN_LIMIT: Duration = Duration::from_secs(120);

/// The test binary's own path.
fn this_binary() -> PathBuf {
    std::env::current_exe().expect("the test binary's path")
}

/// Whether this process is inside the private namespace; if not, runs `test_name` there and
/// asserts that it passed.
pub fn in_private_network(test_name: &str) -> bool {
    if std::env::var_os(INSIDE).is_some() {
        return true;
    }
    let child = Command::new("unshare")
        .args(["-n", "sh", "-c", "ip link set lo up && exec \"$0\" \"$@\""])
        .arg(this_binary())
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env(INSIDE, "1")
        .env_remove(ROLE)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect(
            "DDS tests need `unshare -n` (util-linux) and permission to create a network namespace",
        );
    let output = wait_with_limit(child, RUN_LIMIT, test_name);
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success() && stdout.contains("1 passed"),
        "{test_name} inside `unshare -n` failed ({}):\n--- stdout\n{stdout}\n--- stderr\n{stderr}",
        output.status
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
    Command::new(this_binary())
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env(ROLE, role)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the peer process")
}

/// Waits for a child, killing it after `limit`; its output, with a failed status if killed.
pub fn wait_with_limit(mut child: Child, limit: Duration, what: &str) -> Output {
    let started = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) if started.elapsed() < limit => std::thread::sleep(Duration::from_millis(20)),
            Ok(None) => {
                let _ = child.kill();
                let output = child
                    .wait_with_output()
                    .expect("collect the killed child's output");
                panic!(
                    "{what} did not finish within {limit:?}; killed.\n--- stdout\n{}\n--- stderr\n{}",
                    String::from_utf8_lossy(&output.stdout),
                    String::from_utf8_lossy(&output.stderr)
                );
            }
            Err(e) => panic!("waiting for {what}: {e}"),
        }
    }
    child
        .wait_with_output()
        .expect("collect the child's output")
}
