//! The status a node reports after a tick.

use std::fmt;

/// Result of ticking a node, as in BehaviorTree.CPP's `NodeStatus` (without `SKIPPED`,
/// which this engine does not support).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Status {
    /// Not ticked since it was created, last finished or was halted.
    #[default]
    Idle,
    /// Still working: tick again.
    Running,
    /// Finished successfully.
    Success,
    /// Finished unsuccessfully.
    Failure,
}

impl Status {
    /// Success or Failure.
    pub fn is_completed(self) -> bool {
        matches!(self, Status::Success | Status::Failure)
    }

    /// The name BehaviorTree.CPP prints: `IDLE`, `RUNNING`, `SUCCESS`, `FAILURE`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Idle => "IDLE",
            Status::Running => "RUNNING",
            Status::Success => "SUCCESS",
            Status::Failure => "FAILURE",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
