//! `std_msgs`: the header and the string message.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use super::impl_message;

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

impl_message!(Header => "std_msgs/msg/Header", String => "std_msgs/msg/String");
