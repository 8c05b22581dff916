//! Message and service types: plain Rust structs with the ROS 2 type names and field
//! layouts, so that they travel over DDS as real ROS 2 messages (CDR, field by field).

pub mod builtin_interfaces;
pub mod example_interfaces;
pub mod foxglove_msgs;
pub mod geometry_msgs;
pub mod nav_msgs;
pub mod robot_msgs;
pub mod rosgraph_msgs;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;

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

macro_rules! impl_message {
    ($($ty:ty => $name:literal),* $(,)?) => {
        $(impl $crate::msg::Message for $ty {
            const TYPE_NAME: &'static str = $name;
        })*
    };
}
pub(crate) use impl_message;

#[cfg(test)]
mod tests {
    use super::*;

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
