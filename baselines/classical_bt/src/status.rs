//! The status a node reports after a tick.

use std::fmt;

use crate::ports::FromPortStr;

/// Result of ticking a node, as in BehaviorTree.CPP's `NodeStatus`.
///
/// A word wide (`repr(u64)`): then `Result<Status, BtError>`, what every tick returns, is
/// a pair of words that a tick returns in two registers, where a byte-wide status made it
/// a 16-byte aggregate returned through memory (a store in the node and a load in its
/// parent on every node-tick).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[repr(u64)]
pub enum Status {
    /// Not ticked since it was created, last finished or was halted.
    #[default]
    Idle,
    /// Did not run this time (its parent goes on as if it were not there). Only ever a tick
    /// result: a node that returns it keeps the status it had before the tick, as in
    /// BehaviorTree.CPP. (Declared next to Idle so that the engine tells both apart from the
    /// other results with one comparison.)
    Skipped,
    /// Still working: tick again.
    Running,
    /// Finished successfully.
    Success,
    /// Finished unsuccessfully.
    Failure,
}

impl Status {
    /// Idle or Skipped: the results after which a node's status stays as it was.
    pub(crate) fn sets_no_status(self) -> bool {
        (self as u64) <= (Status::Skipped as u64)
    }

    /// Success or Failure.
    pub fn is_completed(self) -> bool {
        matches!(self, Status::Success | Status::Failure)
    }

    /// The name BehaviorTree.CPP prints: `IDLE`, `RUNNING`, `SUCCESS`, `FAILURE`, `SKIPPED`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Idle => "IDLE",
            Status::Running => "RUNNING",
            Status::Success => "SUCCESS",
            Status::Failure => "FAILURE",
            Status::Skipped => "SKIPPED",
        }
    }
}

/// BehaviorTree.CPP's names (`SUCCESS`, `FAILURE`, `SKIPPED`, ...), as ports such as a
/// loop's `if_empty` are written.
impl FromPortStr for Status {
    fn from_port_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "IDLE" => Ok(Status::Idle),
            "RUNNING" => Ok(Status::Running),
            "SUCCESS" => Ok(Status::Success),
            "FAILURE" => Ok(Status::Failure),
            "SKIPPED" => Ok(Status::Skipped),
            other => Err(format!(
                "expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED, found `{other}`"
            )),
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
