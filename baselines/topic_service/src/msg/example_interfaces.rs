//! `example_interfaces`: the standard ROS 2 example service, used in tests and demos of
//! services.

use serde::{Deserialize, Serialize};

use super::{ServiceType, impl_message};

/// `example_interfaces/srv/AddTwoInts` request.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AddTwoIntsRequest {
    /// First addend.
    pub a: i64,
    /// Second addend.
    pub b: i64,
}

/// `example_interfaces/srv/AddTwoInts` response.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AddTwoIntsResponse {
    /// `a + b`.
    pub sum: i64,
}

/// `example_interfaces/srv/AddTwoInts`: add two integers.
#[derive(Debug, Clone, Copy)]
pub struct AddTwoInts;

impl ServiceType for AddTwoInts {
    type Request = AddTwoIntsRequest;
    type Response = AddTwoIntsResponse;
    const TYPE_NAME: &'static str = "example_interfaces/srv/AddTwoInts";
}

impl_message!(
    AddTwoIntsRequest => "example_interfaces/srv/AddTwoInts_Request",
    AddTwoIntsResponse => "example_interfaces/srv/AddTwoInts_Response",
);
