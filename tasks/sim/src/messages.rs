//! The JSON message of a recording, the event streams' `sim.Event` (see
//! [`crate::schemas`]): the recorder serializes it borrowing the event's data, and the
//! reader deserializes the same struct. The other channels are ROS 2 messages in CDR,
//! [`topic_service::msg`]'s types.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Nanoseconds of a simulation time.
pub fn nanos(t: f64) -> u64 {
    (t * 1e9).round() as u64
}

/// `foxglove.Time`: a time as seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: u64,
    /// Nanoseconds past `sec`.
    pub nsec: u64,
}

impl Time {
    /// The time `t` seconds, rounded to the nanosecond.
    pub fn from_seconds(t: f64) -> Time {
        let ns = nanos(t);
        Time {
            sec: ns / 1_000_000_000,
            nsec: ns % 1_000_000_000,
        }
    }

    /// The time in seconds (the nearest `f64` to the nanosecond count).
    pub fn seconds(&self) -> f64 {
        (self.sec as u128 * 1_000_000_000 + self.nsec as u128) as f64 / 1e9
    }
}

/// `sim.Event`: an event of an arbitrary stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EventMsg<'a> {
    /// Time of the event.
    pub timestamp: Time,
    /// The event's data.
    pub data: Cow<'a, Value>,
}
