//! `action_msgs`: the goal status and cancel messages every ROS 2 action uses.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use super::unique_identifier_msgs::UUID;
use crate::{define_service, impl_message};

/// `action_msgs/msg/GoalInfo`: a goal's id and when the server accepted it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GoalInfo {
    /// The goal's id.
    pub goal_id: UUID,
    /// When the goal was accepted.
    pub stamp: Time,
}

/// `action_msgs/msg/GoalStatus`: a goal and its state (one of the `STATUS_` constants).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GoalStatus {
    /// The goal.
    pub goal_info: GoalInfo,
    /// Its state.
    pub status: i8,
}

impl GoalStatus {
    /// The state is not known (also: no such goal).
    pub const STATUS_UNKNOWN: i8 = 0;
    /// Accepted, waiting to execute.
    pub const STATUS_ACCEPTED: i8 = 1;
    /// Executing.
    pub const STATUS_EXECUTING: i8 = 2;
    /// A cancel request was accepted; the goal is winding down.
    pub const STATUS_CANCELING: i8 = 3;
    /// Reached successfully (terminal).
    pub const STATUS_SUCCEEDED: i8 = 4;
    /// Canceled on request (terminal).
    pub const STATUS_CANCELED: i8 = 5;
    /// Ended by the server without reaching it (terminal).
    pub const STATUS_ABORTED: i8 = 6;
}

/// `action_msgs/msg/GoalStatusArray`: the states of all goals a server knows (the
/// `<action>/_action/status` message).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GoalStatusArray {
    /// One entry per goal, in the order the goals were accepted.
    pub status_list: Vec<GoalStatus>,
}

/// `action_msgs/srv/CancelGoal` request: which goals to cancel. A zero id and a zero stamp
/// cancel all goals; a zero id and a stamp, all accepted at or before it; an id and a zero
/// stamp, that goal; an id and a stamp, that goal and all accepted at or before the stamp.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CancelGoalRequest {
    /// The goal id and stamp, as above.
    pub goal_info: GoalInfo,
}

/// `action_msgs/srv/CancelGoal` response: a code (one of the `ERROR_` constants) and the
/// goals that are now canceling.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CancelGoalResponse {
    /// The outcome.
    pub return_code: i8,
    /// The goals that transitioned to canceling.
    pub goals_canceling: Vec<GoalInfo>,
}

impl CancelGoalResponse {
    /// At least one goal is now canceling.
    pub const ERROR_NONE: i8 = 0;
    /// The server rejected every goal the request named.
    pub const ERROR_REJECTED: i8 = 1;
    /// The request named a goal the server does not know.
    pub const ERROR_UNKNOWN_GOAL_ID: i8 = 2;
    /// The goal named has already ended.
    pub const ERROR_GOAL_TERMINATED: i8 = 3;
}

define_service! {
    /// `action_msgs/srv/CancelGoal`: the `<action>/_action/cancel_goal` service.
    pub CancelGoal: "action_msgs/srv/CancelGoal" {
        request: CancelGoalRequest,
        response: CancelGoalResponse,
    }
}

impl_message!(
    GoalInfo => "action_msgs/msg/GoalInfo",
    GoalStatus => "action_msgs/msg/GoalStatus",
    GoalStatusArray => "action_msgs/msg/GoalStatusArray",
);
