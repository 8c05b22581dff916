//! `std_srvs`: the generic services (trigger, set a flag, nothing at all).

use serde::{Deserialize, Serialize};

use crate::define_service;

/// `std_srvs/srv/Empty` request: no data (one placeholder byte, as ROS 2 sends it).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EmptyRequest {
    /// ROS 2's placeholder for empty messages; always 0.
    pub structure_needs_at_least_one_member: u8,
}

/// `std_srvs/srv/Empty` response: no data.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EmptyResponse {
    /// ROS 2's placeholder for empty messages; always 0.
    pub structure_needs_at_least_one_member: u8,
}

/// `std_srvs/srv/SetBool` request: `bool data`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SetBoolRequest {
    /// The value to set (for example: enable or disable).
    pub data: bool,
}

/// `std_srvs/srv/SetBool` response: `bool success`, `string message`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SetBoolResponse {
    /// Whether the value was set.
    pub success: bool,
    /// Informational, for example an error message.
    pub message: String,
}

/// `std_srvs/srv/Trigger` request: no data.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TriggerRequest {
    /// ROS 2's placeholder for empty messages; always 0.
    pub structure_needs_at_least_one_member: u8,
}

/// `std_srvs/srv/Trigger` response: `bool success`, `string message`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TriggerResponse {
    /// Whether the triggered action succeeded.
    pub success: bool,
    /// Informational, for example an error message.
    pub message: String,
}

define_service! {
    /// `std_srvs/srv/Empty`: a call without data.
    pub Empty: "std_srvs/srv/Empty" { request: EmptyRequest, response: EmptyResponse }
}

define_service! {
    /// `std_srvs/srv/SetBool`: set a boolean (enable/disable something).
    pub SetBool: "std_srvs/srv/SetBool" { request: SetBoolRequest, response: SetBoolResponse }
}

define_service! {
    /// `std_srvs/srv/Trigger`: start something and hear whether it worked.
    pub Trigger: "std_srvs/srv/Trigger" { request: TriggerRequest, response: TriggerResponse }
}
