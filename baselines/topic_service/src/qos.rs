//! Quality of service: history depth, reliability and durability, with the ROS 2 rules for
//! which publisher and subscription profiles match.

use std::time::Duration;

/// Whether lost samples are retransmitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reliability {
    /// Every sample is delivered (retransmitted over DDS if lost).
    Reliable,
    /// Samples may be lost; nothing is retransmitted.
    BestEffort,
}

/// Whether samples published before a subscription existed reach it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    /// Only samples published while the subscription exists.
    Volatile,
    /// A late subscription also gets the publisher's last `depth` samples ("latched").
    TransientLocal,
}

/// A QoS profile, as in rclcpp's `rclcpp::QoS`.
///
/// History is always "keep last `depth`": a subscription whose callbacks fall behind keeps
/// only the newest `depth` messages and drops the oldest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    /// How many samples are kept (at least 1).
    pub depth: usize,
    /// Reliability policy.
    pub reliability: Reliability,
    /// Durability policy.
    pub durability: Durability,
}

impl Qos {
    /// Reliable, volatile, keep last `depth`: rclcpp's `QoS(depth)` default.
    pub fn keep_last(depth: usize) -> Qos {
        Qos {
            depth: depth.max(1),
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
        }
    }

    /// Best effort, volatile, keep last 5: rclcpp's `SensorDataQoS`.
    pub fn sensor_data() -> Qos {
        Qos::keep_last(5).best_effort()
    }

    /// Reliable, transient local, keep last 1: for latched state such as a map.
    pub fn latched() -> Qos {
        Qos::keep_last(1).transient_local()
    }

    /// Best effort, keep last 1: the QoS of a node's own `/clock` subscription.
    pub fn clock() -> Qos {
        Qos::keep_last(1).best_effort()
    }

    /// Reliable, volatile, keep last 10: the default of service requests and responses.
    pub fn services() -> Qos {
        Qos::keep_last(10)
    }

    /// The same profile with reliable delivery.
    pub fn reliable(self) -> Qos {
        Qos {
            reliability: Reliability::Reliable,
            ..self
        }
    }

    /// The same profile with best-effort delivery.
    pub fn best_effort(self) -> Qos {
        Qos {
            reliability: Reliability::BestEffort,
            ..self
        }
    }

    /// The same profile with transient-local durability.
    pub fn transient_local(self) -> Qos {
        Qos {
            durability: Durability::TransientLocal,
            ..self
        }
    }

    /// The same profile with volatile durability.
    pub fn volatile(self) -> Qos {
        Qos {
            durability: Durability::Volatile,
            ..self
        }
    }

    /// Whether a publisher with profile `self` is matched with a subscription with profile
    /// `subscription` (ROS 2 "request vs offered"): a reliable subscription needs a reliable
    /// publisher, a transient-local subscription a transient-local publisher.
    pub fn matches(&self, subscription: &Qos) -> bool {
        let reliability_ok = !(subscription.reliability == Reliability::Reliable
            && self.reliability == Reliability::BestEffort);
        let durability_ok = !(subscription.durability == Durability::TransientLocal
            && self.durability == Durability::Volatile);
        reliability_ok && durability_ok
    }

    /// The equivalent ros2-client profile.
    pub(crate) fn to_ros2(self) -> ros2_client::QosProfile {
        use ros2_client::qos::{Durability as D, History, WhenFull};
        let profile = ros2_client::QosProfile::publisher_default()
            .history(History::KeepLast { depth: self.depth })
            .durability(match self.durability {
                Durability::Volatile => D::Volatile,
                Durability::TransientLocal => D::TransientLocal,
            });
        match self.reliability {
            Reliability::Reliable => {
                profile.reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
            }
            Reliability::BestEffort => profile.reliability_best_effort(),
        }
    }
}

impl Default for Qos {
    /// Reliable, volatile, keep last 10 (rclcpp's usual `10`).
    fn default() -> Self {
        Qos::keep_last(10)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qos_matching_follows_request_versus_offered() {
        let reliable = Qos::keep_last(10);
        let best_effort = Qos::sensor_data();
        assert!(reliable.matches(&best_effort));
        assert!(!best_effort.matches(&reliable));
        assert!(Qos::latched().matches(&reliable));
        assert!(!reliable.matches(&Qos::latched()));
        assert_eq!(Qos::keep_last(0).depth, 1);
    }
}
