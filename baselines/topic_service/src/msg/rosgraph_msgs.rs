//! `rosgraph_msgs`: the `/clock` message that carries simulated time.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use crate::impl_message;

/// `rosgraph_msgs/msg/Clock`: the current simulated time, published on `/clock`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clock {
    /// The simulated time.
    pub clock: Time,
}

impl_message!(Clock => "rosgraph_msgs/msg/Clock");
