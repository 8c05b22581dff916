//! Actions, shaped like rclcpp_action: long-running goals with feedback, a result, goal
//! status and cancellation, between an [`ActionServer`] and [`ActionClient`]s.
//!
//! An action is built from the crate's services and topics, as in ROS 2: the services
//! `<action>/_action/send_goal`, `cancel_goal` and `get_result` and the topics
//! `<action>/_action/feedback` and `status`, with the `action_msgs` and
//! `unique_identifier_msgs` types. Over DDS they carry ROS 2's names and types
//! (`<package>::action::dds_::<Name>_SendGoal_Request_`, ...), so ROS 2 tools and nodes see a
//! real action. Declare an action type with [`define_action!`](crate::define_action).
//!
//! A server's execution is stepped by the executor, which in-process is single-threaded
//! and deterministic: the accepted callback keeps the [`ServerGoalHandle`], and later
//! callbacks (a timer, a subscription) publish feedback on it and end it.
//!
//! ```
//! use std::cell::RefCell;
//! use std::rc::Rc;
//! use std::time::Duration;
//! use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
//! use topic_service::msg::example_interfaces::{
//!     Fibonacci, FibonacciFeedback, FibonacciGoal, FibonacciResult,
//! };
//! use topic_service::msg::rosgraph_msgs::Clock;
//! use topic_service::{Executor, GoalStatusCode, Qos};
//!
//! let executor = Executor::default();
//! let node = executor.create_node("fibonacci_server").unwrap();
//! // The goal being worked on, advanced by a timer.
//! let current: Rc<RefCell<Option<ServerGoalHandle<Fibonacci>>>> = Rc::default();
//! let keep = Rc::clone(&current);
//! let _server = node
//!     .create_action_server::<Fibonacci>(
//!         "fibonacci",
//!         |_id, goal: &FibonacciGoal| {
//!             if goal.order > 0 { GoalResponse::AcceptAndExecute } else { GoalResponse::Reject }
//!         },
//!         |_handle| CancelResponse::Accept,
//!         move |handle| *keep.borrow_mut() = Some(handle),
//!     )
//!     .unwrap();
//! let work = Rc::clone(&current);
//! let sequence = RefCell::new(vec![0, 1]);
//! let _step = node
//!     .create_timer(Duration::from_millis(100), move || {
//!         let Some(handle) = work.borrow().clone() else { return };
//!         let mut sequence = sequence.borrow_mut();
//!         if sequence.len() as i32 > handle.goal().order {
//!             let result = FibonacciResult { sequence: sequence.clone() };
//!             handle.succeed(result).unwrap();
//!             *work.borrow_mut() = None;
//!         } else {
//!             let next = sequence[sequence.len() - 1] + sequence[sequence.len() - 2];
//!             sequence.push(next);
//!             let feedback = FibonacciFeedback { sequence: sequence.clone() };
//!             handle.publish_feedback(&feedback).unwrap();
//!         }
//!     })
//!     .unwrap();
//!
//! let client = node.create_action_client::<Fibonacci>("fibonacci").unwrap();
//! client.wait_for_action_server(Duration::ZERO).unwrap();
//! let heard = Rc::new(RefCell::new(Vec::new()));
//! let sink = Rc::clone(&heard);
//! let options = SendGoalOptions::new()
//!     .feedback(move |_handle, feedback: &FibonacciFeedback| {
//!         sink.borrow_mut().push(feedback.sequence.len())
//!     });
//! let goal = client.async_send_goal(&FibonacciGoal { order: 4 }, options).unwrap();
//! let handle = executor.spin_until_future_complete(&goal, Duration::from_secs(1)).unwrap().unwrap();
//! // The goal response came first; the status topic then tells that the goal executes.
//! assert_eq!(handle.status(), GoalStatusCode::Accepted);
//! executor.spin_some(100).unwrap();
//! assert_eq!(handle.status(), GoalStatusCode::Executing);
//!
//! // Simulated time drives the timer: publish /clock as a simulator does.
//! let clock = node.create_publisher::<Clock>("/clock", Qos::clock()).unwrap();
//! let result = client.async_get_result(&handle);
//! let mut t = 0.0;
//! while !result.is_ready() {
//!     t += 0.1;
//!     clock.publish(&Clock { clock: topic_service::msg::builtin_interfaces::Time::from_secs_f64(t) }).unwrap();
//!     executor.spin_some(100).unwrap();
//! }
//! let wrapped = result.take().unwrap().unwrap();
//! assert_eq!(wrapped.code, GoalStatusCode::Succeeded);
//! assert_eq!(wrapped.result.sequence, [0, 1, 1, 2, 3]);
//! assert_eq!(*heard.borrow(), [3, 4, 5]);
//! ```

mod client;
mod dds;
mod protocol;
mod server;
mod status;

pub use client::{ActionClient, ClientGoalHandle, GoalResult, SendGoalOptions, WrappedResult};
pub use protocol::{
    FeedbackMessage, GetResult, GetResultRequest, GetResultResponse, SendGoal, SendGoalRequest,
    SendGoalResponse,
};
pub use server::{ActionServer, CancelResponse, GoalResponse, RESULT_TIMEOUT, ServerGoalHandle};
pub use status::GoalStatusCode;

use crate::msg::Message;

/// An action type: a goal, a result and a feedback message under one name (the analogue
/// of a ROS 2 `.action` file). Declare one with [`define_action!`](crate::define_action),
/// which also fills in [`ActionType::NAMES`].
pub trait ActionType: Clone + std::fmt::Debug + 'static {
    /// What a client asks for.
    type Goal: Message;
    /// What the server reports at the end; its default is what a request for the result of
    /// an unknown goal gets.
    type Result: Message + Default;
    /// What the server reports on the way.
    type Feedback: Message;
    /// The ROS 2 type name, `package/action/Type`, for example
    /// `example_interfaces/action/Fibonacci`.
    const TYPE_NAME: &'static str;
    /// The type names of the action's protocol messages and services.
    const NAMES: ActionTypeNames;
}

/// The ROS 2 type names ROS 2's code generator gives an action's protocol messages and
/// services, each `TYPE_NAME` followed by a suffix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ActionTypeNames {
    /// `<action>_SendGoal`.
    pub send_goal: &'static str,
    /// `<action>_SendGoal_Request`.
    pub send_goal_request: &'static str,
    /// `<action>_SendGoal_Response`.
    pub send_goal_response: &'static str,
    /// `<action>_GetResult`.
    pub get_result: &'static str,
    /// `<action>_GetResult_Request`.
    pub get_result_request: &'static str,
    /// `<action>_GetResult_Response`.
    pub get_result_response: &'static str,
    /// `<action>_FeedbackMessage`.
    pub feedback_message: &'static str,
}
