//! The traffic tap: a hook that sees every message published by the nodes of an executor,
//! as ROS 2 serialized bytes, so it can be recorded (for example to MCAP).

use crate::msg::builtin_interfaces::Time;

/// One published message, as the tap sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct TapRecord {
    /// The fully qualified topic name, such as `/scan`.
    pub topic: String,
    /// The ROS 2 message type, such as `sensor_msgs/msg/LaserScan`.
    pub type_name: &'static str,
    /// The fully qualified name of the publishing node.
    pub node: String,
    /// The publishing node's time at publication (simulated time when it uses `/clock`).
    pub stamp: Time,
    /// The message as CDR with its encapsulation header: exactly the bytes DDS sends, and
    /// what MCAP's `ros2msg` channels store.
    pub cdr: Vec<u8>,
}

/// A function called with every published message.
pub type Tap = Box<dyn FnMut(&TapRecord)>;
