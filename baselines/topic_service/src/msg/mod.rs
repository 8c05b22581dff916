//! Message, service and action types: plain Rust structs with the ROS 2 type names and
//! field layouts, so that they travel over DDS as real ROS 2 messages (CDR, field by field).
//!
//! The standard interfaces shipped here are a subset of ROS 2's: `std_msgs` (Bool, Int32,
//! Float64, String, Empty, Header), `std_srvs` (Empty, SetBool, Trigger), `geometry_msgs`
//! (Vector3, Point, Quaternion, Pose, PoseArray, PoseStamped, PoseWithCovariance, Twist,
//! TwistStamped, TwistWithCovariance, Transform, TransformStamped), `nav_msgs` (Odometry,
//! Path, MapMetaData, OccupancyGrid, GetPlan), `sensor_msgs` (LaserScan), `tf2_msgs`
//! (TFMessage), `rosgraph_msgs` (Clock), `builtin_interfaces` (Time, Duration),
//! `action_msgs` and `unique_identifier_msgs` (the action protocol), `example_interfaces`
//! (AddTwoInts, Fibonacci) and the Foxglove scene messages; `robot_msgs` holds this
//! project's own.
//!
//! # Defining your own
//!
//! A message is a struct deriving serde's `Serialize` and `Deserialize` (serde is
//! re-exported as `topic_service::serde`), `Clone` and `Debug`, with its fields in the order
//! of its `.msg` file; [`impl_message!`](crate::impl_message) gives it its ROS 2 name.
//! [`define_service!`](crate::define_service) and [`define_action!`](crate::define_action)
//! declare a service or action type from its messages. ROS 2 gives an empty message one
//! `uint8 structure_needs_at_least_one_member` field, and so must a struct here.
//!
//! ```
//! use serde::{Deserialize, Serialize};
//! use topic_service::msg::geometry_msgs::PoseStamped;
//! use topic_service::msg::nav_msgs::Path;
//! use topic_service::{ActionType, Message, ServiceType};
//!
//! /// `my_msgs/msg/Battery`: `float32 charge`, `bool charging`.
//! #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
//! pub struct Battery {
//!     pub charge: f32,
//!     pub charging: bool,
//! }
//! topic_service::impl_message!(Battery => "my_msgs/msg/Battery");
//!
//! #[derive(Debug, Clone, Default, Serialize, Deserialize)]
//! pub struct DockRequest {
//!     pub station: String,
//! }
//! #[derive(Debug, Clone, Default, Serialize, Deserialize)]
//! pub struct DockResponse {
//!     pub success: bool,
//! }
//! topic_service::define_service! {
//!     /// `my_msgs/srv/Dock`: drive to a charging station.
//!     pub Dock: "my_msgs/srv/Dock" { request: DockRequest, response: DockResponse }
//! }
//!
//! #[derive(Debug, Clone, Default, Serialize, Deserialize)]
//! pub struct FollowGoal {
//!     pub path: Path,
//! }
//! #[derive(Debug, Clone, Default, Serialize, Deserialize)]
//! pub struct FollowResult {
//!     pub reached: bool,
//! }
//! #[derive(Debug, Clone, Default, Serialize, Deserialize)]
//! pub struct FollowFeedback {
//!     pub current: PoseStamped,
//! }
//! topic_service::define_action! {
//!     /// `my_msgs/action/Follow`: follow a path.
//!     pub Follow: "my_msgs/action/Follow" {
//!         goal: FollowGoal,
//!         result: FollowResult,
//!         feedback: FollowFeedback,
//!     }
//! }
//!
//! assert_eq!(Battery::TYPE_NAME, "my_msgs/msg/Battery");
//! assert_eq!(DockRequest::TYPE_NAME, "my_msgs/srv/Dock_Request");
//! assert_eq!(<Dock as ServiceType>::TYPE_NAME, "my_msgs/srv/Dock");
//! assert_eq!(FollowFeedback::TYPE_NAME, "my_msgs/action/Follow_Feedback");
//! assert_eq!(Follow::NAMES.feedback_message, "my_msgs/action/Follow_FeedbackMessage");
//! ```

pub mod action_msgs;
pub mod builtin_interfaces;
pub mod example_interfaces;
pub mod foxglove_msgs;
pub mod geometry_msgs;
pub mod nav_msgs;
pub mod robot_msgs;
pub mod rosgraph_msgs;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod std_srvs;
pub mod tf2_msgs;
pub mod unique_identifier_msgs;

mod fixed_array;

use std::fmt::Debug;

use serde::Serialize;
use serde::de::DeserializeOwned;

/// A message type that can travel on a topic.
///
/// The serde field order is the wire order: a struct's fields must be declared exactly as in
/// its ROS 2 `.msg` definition for CDR to match other ROS 2 implementations.
pub trait Message: Serialize + DeserializeOwned + Clone + Debug + 'static {
    /// The ROS 2 type name, `package/msg/Type`, for example `sensor_msgs/msg/LaserScan`.
    const TYPE_NAME: &'static str;
}

/// A service type: a request message and a response message under one name.
pub trait ServiceType: 'static {
    /// The request sent by a client.
    type Request: Message;
    /// The response returned by the service.
    type Response: Message;
    /// The ROS 2 type name, `package/srv/Type`, for example `robot_msgs/srv/PlanPath`.
    const TYPE_NAME: &'static str;
}

/// Splits a ROS 2 type name `package/kind/Type` into its package and type parts.
pub(crate) fn split_type_name(full: &'static str) -> (&'static str, &'static str) {
    let mut parts = full.split('/');
    let package = parts.next().unwrap_or(full);
    let type_name = parts.next_back().unwrap_or(full);
    (package, type_name)
}

/// Implements [`Message`] for one or more struct types, each with its ROS 2 type name
/// (`package/msg/Type`); see the [module docs](crate::msg) for an example.
#[macro_export]
macro_rules! impl_message {
    ($($ty:ty => $name:expr),* $(,)?) => {
        $(impl $crate::msg::Message for $ty {
            const TYPE_NAME: &'static str = $name;
        })*
    };
}

/// Declares a service type: a unit struct implementing [`ServiceType`] with the given
/// request and response messages, which get their ROS 2 names (`<service>_Request`,
/// `<service>_Response`); see the [module docs](crate::msg) for an example.
///
/// Syntax: `attributes visibility Name: "package/srv/Name" { request: Type, response: Type }`.
#[macro_export]
macro_rules! define_service {
    ($(#[$attr:meta])* $vis:vis $service:ident : $name:literal {
        request: $request:ty, response: $response:ty $(,)?
    }) => {
        $(#[$attr])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis struct $service;

        impl $crate::msg::ServiceType for $service {
            type Request = $request;
            type Response = $response;
            const TYPE_NAME: &'static str = $name;
        }

        $crate::impl_message!(
            $request => concat!($name, "_Request"),
            $response => concat!($name, "_Response"),
        );
    };
}

/// Declares an action type: a unit struct implementing
/// [`ActionType`](crate::ActionType) with the given goal, result and feedback messages,
/// which get their ROS 2 names (`<action>_Goal`, `<action>_Result`, `<action>_Feedback`),
/// as do the messages and services of the action protocol; see the
/// [module docs](crate::msg) for an example.
///
/// Syntax: `attributes visibility Name: "package/action/Name" { goal: Type, result: Type,
/// feedback: Type }`. The result type must implement `Default` (it is what a request for
/// the result of an unknown goal gets, as in ROS 2).
#[macro_export]
macro_rules! define_action {
    ($(#[$attr:meta])* $vis:vis $action:ident : $name:literal {
        goal: $goal:ty, result: $result:ty, feedback: $feedback:ty $(,)?
    }) => {
        $(#[$attr])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis struct $action;

        impl $crate::ActionType for $action {
            type Goal = $goal;
            type Result = $result;
            type Feedback = $feedback;
            const TYPE_NAME: &'static str = $name;
            const NAMES: $crate::ActionTypeNames = $crate::ActionTypeNames {
                send_goal: concat!($name, "_SendGoal"),
                send_goal_request: concat!($name, "_SendGoal_Request"),
                send_goal_response: concat!($name, "_SendGoal_Response"),
                get_result: concat!($name, "_GetResult"),
                get_result_request: concat!($name, "_GetResult_Request"),
                get_result_response: concat!($name, "_GetResult_Response"),
                feedback_message: concat!($name, "_FeedbackMessage"),
            };
        }

        $crate::impl_message!(
            $goal => concat!($name, "_Goal"),
            $result => concat!($name, "_Result"),
            $feedback => concat!($name, "_Feedback"),
        );
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_macros_give_ros2_names() {
        use super::std_srvs::{Trigger, TriggerRequest, TriggerResponse};
        assert_eq!(<Trigger as ServiceType>::TYPE_NAME, "std_srvs/srv/Trigger");
        assert_eq!(TriggerRequest::TYPE_NAME, "std_srvs/srv/Trigger_Request");
        assert_eq!(TriggerResponse::TYPE_NAME, "std_srvs/srv/Trigger_Response");
        use super::example_interfaces::{Fibonacci, FibonacciGoal};
        use crate::action::{ActionType, FeedbackMessage, SendGoal};
        assert_eq!(
            FibonacciGoal::TYPE_NAME,
            "example_interfaces/action/Fibonacci_Goal"
        );
        assert_eq!(
            <SendGoal<Fibonacci> as ServiceType>::TYPE_NAME,
            "example_interfaces/action/Fibonacci_SendGoal"
        );
        assert_eq!(
            FeedbackMessage::<Fibonacci>::TYPE_NAME,
            "example_interfaces/action/Fibonacci_FeedbackMessage"
        );
        assert_eq!(Fibonacci::TYPE_NAME, "example_interfaces/action/Fibonacci");
    }

    #[test]
    fn empty_messages_carry_the_placeholder_byte_ros2_sends() {
        let bytes = crate::cdr::encode(&std_msgs::Empty::default()).unwrap();
        assert_eq!(bytes, [0, 1, 0, 0, 0]);
        let request = crate::cdr::encode(&std_srvs::TriggerRequest::default()).unwrap();
        assert_eq!(request, [0, 1, 0, 0, 0]);
    }

    #[test]
    fn type_names_split_into_package_and_type() {
        assert_eq!(
            split_type_name(sensor_msgs::LaserScan::TYPE_NAME),
            ("sensor_msgs", "LaserScan")
        );
        assert_eq!(
            split_type_name(robot_msgs::PlanPath::TYPE_NAME),
            ("robot_msgs", "PlanPath")
        );
    }
}
