//! The states of a goal and the transitions between them (ROS 2's goal state machine).

use crate::error::{Error, Result};
use crate::msg::action_msgs::GoalStatus;
use crate::msg::unique_identifier_msgs::UUID;

/// The state of a goal, as `action_msgs/msg/GoalStatus` numbers it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum GoalStatusCode {
    /// Not known (a goal not yet answered, or one the server does not know).
    Unknown,
    /// Accepted, not executing yet.
    Accepted,
    /// Executing.
    Executing,
    /// Canceling after an accepted cancel request.
    Canceling,
    /// Reached (terminal).
    Succeeded,
    /// Canceled (terminal).
    Canceled,
    /// Aborted by the server (terminal).
    Aborted,
}

impl GoalStatusCode {
    /// The `action_msgs` number.
    pub fn as_i8(self) -> i8 {
        match self {
            GoalStatusCode::Unknown => GoalStatus::STATUS_UNKNOWN,
            GoalStatusCode::Accepted => GoalStatus::STATUS_ACCEPTED,
            GoalStatusCode::Executing => GoalStatus::STATUS_EXECUTING,
            GoalStatusCode::Canceling => GoalStatus::STATUS_CANCELING,
            GoalStatusCode::Succeeded => GoalStatus::STATUS_SUCCEEDED,
            GoalStatusCode::Canceled => GoalStatus::STATUS_CANCELED,
            GoalStatusCode::Aborted => GoalStatus::STATUS_ABORTED,
        }
    }

    /// The state of an `action_msgs` number; unknown numbers are [`GoalStatusCode::Unknown`].
    pub fn from_i8(status: i8) -> GoalStatusCode {
        match status {
            GoalStatus::STATUS_ACCEPTED => GoalStatusCode::Accepted,
            GoalStatus::STATUS_EXECUTING => GoalStatusCode::Executing,
            GoalStatus::STATUS_CANCELING => GoalStatusCode::Canceling,
            GoalStatus::STATUS_SUCCEEDED => GoalStatusCode::Succeeded,
            GoalStatus::STATUS_CANCELED => GoalStatusCode::Canceled,
            GoalStatus::STATUS_ABORTED => GoalStatusCode::Aborted,
            _ => GoalStatusCode::Unknown,
        }
    }

    /// Whether the goal has ended (succeeded, canceled or aborted).
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            GoalStatusCode::Succeeded | GoalStatusCode::Canceled | GoalStatusCode::Aborted
        )
    }

    /// Whether a cancel request can still move the goal to canceling.
    pub fn is_cancelable(self) -> bool {
        matches!(self, GoalStatusCode::Accepted | GoalStatusCode::Executing)
    }

    /// The lower-case name, as in error messages.
    pub fn name(self) -> &'static str {
        match self {
            GoalStatusCode::Unknown => "unknown",
            GoalStatusCode::Accepted => "accepted",
            GoalStatusCode::Executing => "executing",
            GoalStatusCode::Canceling => "canceling",
            GoalStatusCode::Succeeded => "succeeded",
            GoalStatusCode::Canceled => "canceled",
            GoalStatusCode::Aborted => "aborted",
        }
    }

    /// The state after moving to `to`, if ROS 2's state machine allows it: accepted goes to
    /// executing or canceling; executing to canceling, succeeded or aborted; canceling to
    /// succeeded, canceled or aborted.
    pub(crate) fn transition(
        self,
        to: GoalStatusCode,
        action: &str,
        goal_id: &UUID,
    ) -> Result<GoalStatusCode> {
        use GoalStatusCode::{Aborted, Accepted, Canceled, Canceling, Executing, Succeeded};
        let allowed = matches!(
            (self, to),
            (Accepted, Executing | Canceling)
                | (Executing, Canceling | Succeeded | Aborted)
                | (Canceling, Succeeded | Canceled | Aborted)
        );
        if allowed {
            Ok(to)
        } else {
            Err(Error::InvalidGoalTransition {
                action: action.to_owned(),
                goal_id: goal_id.to_string(),
                from: self.name(),
                to: to.name(),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_machine_is_ros2s() {
        use GoalStatusCode::*;
        let id = UUID::ZERO;
        assert_eq!(Accepted.transition(Executing, "a", &id).unwrap(), Executing);
        assert!(Accepted.transition(Succeeded, "a", &id).is_err());
        assert!(Executing.transition(Canceled, "a", &id).is_err());
        assert_eq!(Canceling.transition(Canceled, "a", &id).unwrap(), Canceled);
        let e = Succeeded.transition(Aborted, "/fib", &id).unwrap_err();
        assert!(e.to_string().contains("from succeeded to aborted"), "{e}");
        for code in [
            Unknown, Accepted, Executing, Canceling, Succeeded, Canceled, Aborted,
        ] {
            assert_eq!(GoalStatusCode::from_i8(code.as_i8()), code);
        }
        assert!(Accepted.is_cancelable() && !Canceling.is_cancelable());
    }
}
