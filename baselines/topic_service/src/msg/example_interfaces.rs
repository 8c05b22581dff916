//! `example_interfaces`: the standard ROS 2 example service and action, used in tests and
//! demos of services and actions.

use serde::{Deserialize, Serialize};

use crate::{define_action, define_service};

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

define_service! {
    /// `example_interfaces/srv/AddTwoInts`: add two integers.
    pub AddTwoInts: "example_interfaces/srv/AddTwoInts" {
        request: AddTwoIntsRequest,
        response: AddTwoIntsResponse,
    }
}

/// `example_interfaces/action/Fibonacci` goal: `int32 order`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FibonacciGoal {
    /// How many numbers of the sequence to compute.
    pub order: i32,
}

/// `example_interfaces/action/Fibonacci` result: `int32[] sequence`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FibonacciResult {
    /// The sequence computed.
    pub sequence: Vec<i32>,
}

/// `example_interfaces/action/Fibonacci` feedback: `int32[] sequence`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FibonacciFeedback {
    /// The sequence so far.
    pub sequence: Vec<i32>,
}

define_action! {
    /// `example_interfaces/action/Fibonacci`: compute the Fibonacci sequence up to an order,
    /// reporting the partial sequence as feedback.
    pub Fibonacci: "example_interfaces/action/Fibonacci" {
        goal: FibonacciGoal,
        result: FibonacciResult,
        feedback: FibonacciFeedback,
    }
}
