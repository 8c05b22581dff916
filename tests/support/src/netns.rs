//! Running a test inside a private network namespace, so that DDS traffic cannot leave the
//! machine: the test re-executes its own test binary, filtered to exactly itself, under
//! `unshare -n` with the loopback interface brought up, and checks the inner run's result.
//!
//! ```no_run
//! # fn dds_test() {
//! if !test_support::netns::is_inside() {
//!     let run = test_support::netns::run_test_inside("dds_test", std::time::Duration::from_secs(60)).unwrap();
//!     assert!(run.passed(), "{}\n{}", run.stdout, run.stderr);
//!     return;
//! }
//! // ... the DDS part of the test, in the namespace ...
//! # }
//! ```

use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Set in the environment of a run inside the namespace (and inherited by its children).
pub const INSIDE_ENV: &str = "TEST_SUPPORT_NETNS";

/// Why a run inside the namespace could not be made.
#[derive(Debug, thiserror::Error)]
pub enum NetnsError {
    /// `unshare` could not be started, or the test binary's path is unknown.
    #[error(
        "could not start `unshare -n` (DDS tests need util-linux's unshare and permission to \
         create a network namespace): {0}"
    )]
    Start(std::io::Error),
    /// The run did not finish in time and was killed.
    #[error(
        "{what} did not finish within {limit:?} and was killed\n--- stdout\n{stdout}\n--- stderr\n{stderr}"
    )]
    TimedOut {
        /// What was run.
        what: String,
        /// The limit.
        limit: Duration,
        /// What it printed.
        stdout: String,
        /// What it printed on stderr.
        stderr: String,
    },
    /// Waiting for the child failed.
    #[error("waiting for {what}: {source}")]
    Wait {
        /// What was run.
        what: String,
        /// The error.
        source: std::io::Error,
    },
}

/// The result of a run inside the namespace.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InnerRun {
    /// Whether the process exited successfully.
    pub success: bool,
    /// Its standard output.
    pub stdout: String,
    /// Its standard error.
    pub stderr: String,
}

impl InnerRun {
    /// Whether exactly the one test ran and passed (a filter that matched nothing would
    /// exit successfully too).
    pub fn passed(&self) -> bool {
        self.success && self.stdout.contains("1 passed")
    }
}

/// Whether this process runs inside the private namespace.
pub fn is_inside() -> bool {
    std::env::var_os(INSIDE_ENV).is_some()
}

/// Runs the test `test_name` (its full path in the test binary) of the current test binary
/// inside a new network namespace with only `lo`, killing it after `limit`.
pub fn run_test_inside(test_name: &str, limit: Duration) -> Result<InnerRun, NetnsError> {
    let binary = std::env::current_exe().map_err(NetnsError::Start)?;
    let child = Command::new("unshare")
        .args(["-n", "sh", "-c", "ip link set lo up && exec \"$0\" \"$@\""])
        .arg(binary)
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env(INSIDE_ENV, "1")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(NetnsError::Start)?;
    let output = wait_with_limit(child, limit, test_name)?;
    Ok(InnerRun {
        success: output.status.success(),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    })
}

/// Waits for a child with piped output, killing it after `limit`.
pub fn wait_with_limit(
    mut child: Child,
    limit: Duration,
    what: &str,
) -> Result<Output, NetnsError> {
    let started = Instant::now();
    let wait_error = |source| NetnsError::Wait {
        what: what.to_owned(),
        source,
    };
    // Drain the pipes in threads, so a chatty child cannot block on a full pipe.
    let stdout = child.stdout.take().map(drain);
    let stderr = child.stderr.take().map(drain);
    let collect = |h: Option<std::thread::JoinHandle<Vec<u8>>>| {
        h.map(|h| h.join().unwrap_or_default()).unwrap_or_default()
    };
    loop {
        match child.try_wait().map_err(wait_error)? {
            Some(status) => {
                return Ok(Output {
                    status,
                    stdout: collect(stdout),
                    stderr: collect(stderr),
                });
            }
            None if started.elapsed() < limit => std::thread::sleep(Duration::from_millis(20)),
            None => {
                // Killing can only fail if the child has just exited, which is fine.
                let _ = child.kill();
                child.wait().map_err(wait_error)?;
                return Err(NetnsError::TimedOut {
                    what: what.to_owned(),
                    limit,
                    stdout: String::from_utf8_lossy(&collect(stdout)).into_owned(),
                    stderr: String::from_utf8_lossy(&collect(stderr)).into_owned(),
                });
            }
        }
    }
}

fn drain(mut pipe: impl std::io::Read + Send + 'static) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        // A read error ends the capture; what was read so far is kept.
        let _ = pipe.read_to_end(&mut bytes);
        bytes
    })
}
