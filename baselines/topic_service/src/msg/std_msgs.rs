//! `std_msgs`: the header and the single-value messages.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use crate::impl_message;

/// `std_msgs/msg/Header`: when and in which coordinate frame data was measured.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// When the data was measured.
    pub stamp: Time,
    /// The coordinate frame the data is expressed in.
    pub frame_id: std::string::String,
}

/// `std_msgs/msg/String`: one string.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct String {
    /// The text.
    pub data: std::string::String,
}

/// `std_msgs/msg/Bool`: one boolean.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Bool {
    /// The value.
    pub data: bool,
}

/// `std_msgs/msg/Int32`: one 32-bit integer.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Int32 {
    /// The value.
    pub data: i32,
}

/// `std_msgs/msg/Float64`: one 64-bit float.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64 {
    /// The value.
    pub data: f64,
}

/// `std_msgs/msg/Empty`: no data. As every empty ROS 2 message, it carries one placeholder
/// byte on the wire.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Empty {
    /// The placeholder ROS 2 generates for empty messages; always 0.
    pub structure_needs_at_least_one_member: u8,
}

impl_message!(
    Header => "std_msgs/msg/Header",
    String => "std_msgs/msg/String",
    Bool => "std_msgs/msg/Bool",
    Int32 => "std_msgs/msg/Int32",
    Float64 => "std_msgs/msg/Float64",
    Empty => "std_msgs/msg/Empty",
);
