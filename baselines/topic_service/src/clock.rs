//! A node's clock: simulated time taken from `/clock`, or the system clock.

use std::cell::Cell;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use crate::msg::builtin_interfaces::Time;

/// Where a node's time comes from.
#[derive(Debug)]
pub(crate) enum NodeClock {
    /// Simulated time: the latest `/clock` message received (zero before the first).
    Simulated(Cell<Time>),
    /// The system clock, advanced monotonically from the node's creation.
    System {
        /// System time at creation.
        start: Time,
        /// Monotonic instant at creation.
        started: Instant,
    },
}

impl NodeClock {
    /// A clock for a node, simulated or system.
    pub(crate) fn new(use_sim_time: bool) -> NodeClock {
        if use_sim_time {
            NodeClock::Simulated(Cell::new(Time::ZERO))
        } else {
            let since_epoch = SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .unwrap_or_default();
            NodeClock::System {
                start: Time::ZERO.after(since_epoch),
                started: Instant::now(),
            }
        }
    }

    /// The current time.
    pub(crate) fn now(&self) -> Time {
        match self {
            NodeClock::Simulated(time) => time.get(),
            NodeClock::System { start, started } => start.after(started.elapsed()),
        }
    }

    /// Records a `/clock` message; time never runs backwards.
    pub(crate) fn set_simulated(&self, time: Time) {
        if let NodeClock::Simulated(current) = self
            && time > current.get()
        {
            current.set(time);
        }
    }
}
