//! The messages and services of the action protocol, derived from an action's goal, result
//! and feedback as ROS 2's code generator derives them, with its type names and layouts.

use std::marker::PhantomData;

use serde::{Deserialize, Serialize};

use super::ActionType;
use crate::msg::builtin_interfaces::Time;
use crate::msg::unique_identifier_msgs::UUID;
use crate::msg::{Message, ServiceType};

/// `<action>_SendGoal` request: a new goal and the id the client chose for it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct SendGoalRequest<A: ActionType> {
    /// The goal's id.
    pub goal_id: UUID,
    /// The goal.
    pub goal: A::Goal,
}

/// `<action>_SendGoal` response: whether the server accepted the goal, and when.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct SendGoalResponse<A: ActionType> {
    /// Whether the goal was accepted.
    pub accepted: bool,
    /// When it was accepted (zero if rejected).
    pub stamp: Time,
    #[serde(skip)]
    action: PhantomData<A>,
}

impl<A: ActionType> SendGoalResponse<A> {
    /// The response with these values.
    pub fn new(accepted: bool, stamp: Time) -> SendGoalResponse<A> {
        SendGoalResponse {
            accepted,
            stamp,
            action: PhantomData,
        }
    }
}

/// `<action>_GetResult` request: the goal whose result the client waits for.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct GetResultRequest<A: ActionType> {
    /// The goal's id.
    pub goal_id: UUID,
    #[serde(skip)]
    action: PhantomData<A>,
}

impl<A: ActionType> GetResultRequest<A> {
    /// The request for the result of `goal_id`.
    pub fn new(goal_id: UUID) -> GetResultRequest<A> {
        GetResultRequest {
            goal_id,
            action: PhantomData,
        }
    }
}

/// `<action>_GetResult` response: the goal's final state (an `action_msgs` `STATUS_`
/// value) and its result.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct GetResultResponse<A: ActionType> {
    /// The final state; `STATUS_UNKNOWN` for a goal the server does not know.
    pub status: i8,
    /// The result.
    pub result: A::Result,
}

/// `<action>_FeedbackMessage`: one feedback of one goal (the `<action>/_action/feedback`
/// message).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct FeedbackMessage<A: ActionType> {
    /// The goal the feedback is about.
    pub goal_id: UUID,
    /// The feedback.
    pub feedback: A::Feedback,
}

/// `<action>_SendGoal`: the `<action>/_action/send_goal` service.
#[derive(Debug, Clone, Copy)]
pub struct SendGoal<A>(PhantomData<A>);

/// `<action>_GetResult`: the `<action>/_action/get_result` service.
#[derive(Debug, Clone, Copy)]
pub struct GetResult<A>(PhantomData<A>);

impl<A: ActionType> Message for SendGoalRequest<A> {
    const TYPE_NAME: &'static str = A::NAMES.send_goal_request;
}

impl<A: ActionType> Message for SendGoalResponse<A> {
    const TYPE_NAME: &'static str = A::NAMES.send_goal_response;
}

impl<A: ActionType> Message for GetResultRequest<A> {
    const TYPE_NAME: &'static str = A::NAMES.get_result_request;
}

impl<A: ActionType> Message for GetResultResponse<A> {
    const TYPE_NAME: &'static str = A::NAMES.get_result_response;
}

impl<A: ActionType> Message for FeedbackMessage<A> {
    const TYPE_NAME: &'static str = A::NAMES.feedback_message;
}

impl<A: ActionType> ServiceType for SendGoal<A> {
    type Request = SendGoalRequest<A>;
    type Response = SendGoalResponse<A>;
    const TYPE_NAME: &'static str = A::NAMES.send_goal;
}

impl<A: ActionType> ServiceType for GetResult<A> {
    type Request = GetResultRequest<A>;
    type Response = GetResultResponse<A>;
    const TYPE_NAME: &'static str = A::NAMES.get_result;
}

/// The names of an action's services and topics, from its fully qualified name.
pub(crate) struct Endpoints {
    /// `<action>/_action/send_goal`.
    pub(crate) send_goal: String,
    /// `<action>/_action/cancel_goal`.
    pub(crate) cancel_goal: String,
    /// `<action>/_action/get_result`.
    pub(crate) get_result: String,
    /// `<action>/_action/feedback`.
    pub(crate) feedback: String,
    /// `<action>/_action/status`.
    pub(crate) status: String,
}

impl Endpoints {
    /// The endpoints of the action `name` (fully qualified).
    pub(crate) fn of(name: &str) -> Endpoints {
        let endpoint = |suffix: &str| format!("{name}/_action/{suffix}");
        Endpoints {
            send_goal: endpoint("send_goal"),
            cancel_goal: endpoint("cancel_goal"),
            get_result: endpoint("get_result"),
            feedback: endpoint("feedback"),
            status: endpoint("status"),
        }
    }
}
