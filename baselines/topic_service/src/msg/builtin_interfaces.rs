//! `builtin_interfaces`: time stamps, the type of every header stamp and of `/clock`, and
//! durations.

use std::time;

use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Time`: a point in time, seconds and nanoseconds since the epoch
/// of its clock (for simulated time, the start of the simulation).
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize,
)]
pub struct Time {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds within the second, below 1e9.
    pub nanosec: u32,
}

impl Time {
    /// The zero time: what a node with simulated time reads before its first `/clock`.
    pub const ZERO: Time = Time { sec: 0, nanosec: 0 };

    /// The time `nanos` nanoseconds after the epoch (negative values clamp to zero).
    pub fn from_nanos(nanos: i64) -> Time {
        let nanos = nanos.max(0);
        Time {
            sec: i32::try_from(nanos / 1_000_000_000).unwrap_or(i32::MAX),
            nanosec: (nanos % 1_000_000_000) as u32,
        }
    }

    /// The time `seconds` after the epoch, rounded to the nanosecond.
    pub fn from_secs_f64(seconds: f64) -> Time {
        Time::from_nanos((seconds * 1e9).round() as i64)
    }

    /// Nanoseconds since the epoch.
    pub fn as_nanos(self) -> i64 {
        i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec)
    }

    /// Seconds since the epoch.
    pub fn as_secs_f64(self) -> f64 {
        self.as_nanos() as f64 * 1e-9
    }

    /// This time plus a duration.
    pub fn after(self, duration: time::Duration) -> Time {
        Time::from_nanos(self.as_nanos().saturating_add(duration_nanos(duration)))
    }

    /// How long after `earlier` this time is; zero if it is not later.
    pub fn since(self, earlier: Time) -> time::Duration {
        time::Duration::from_nanos(u64::try_from(self.as_nanos() - earlier.as_nanos()).unwrap_or(0))
    }
}

/// `builtin_interfaces/msg/Duration`: a span of time, seconds and nanoseconds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds within the second, below 1e9.
    pub nanosec: u32,
}

/// A duration in nanoseconds, saturating at `i64::MAX`.
pub(crate) fn duration_nanos(duration: time::Duration) -> i64 {
    i64::try_from(duration.as_nanos()).unwrap_or(i64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn time_arithmetic_round_trips() {
        let t = Time::from_secs_f64(12.25);
        assert_eq!(
            t,
            Time {
                sec: 12,
                nanosec: 250_000_000
            }
        );
        assert_eq!(
            t.after(Duration::from_millis(800)),
            Time {
                sec: 13,
                nanosec: 50_000_000
            }
        );
        assert_eq!(
            t.after(Duration::from_secs(1)).since(t),
            Duration::from_secs(1)
        );
        assert_eq!(t.since(t.after(Duration::from_secs(1))), Duration::ZERO);
    }
}
