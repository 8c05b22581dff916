//! A small wander node for demos and bridge tests: it drives forward and turns away from
//! whatever the laser sees ahead, publishing `/cmd_vel` at the control rate (10 Hz of
//! simulated time). Not a task implementation; it only makes the robot move.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use topic_service::msg::geometry_msgs::Twist;
use topic_service::msg::sensor_msgs::LaserScan;
use topic_service::{Executor, Node, Publisher, Qos, Subscription, Timer};

/// What the node knows and has done.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct WanderStats {
    /// Scans received.
    pub scans: u64,
    /// Commands published.
    pub commands: u64,
    /// Nearest range ahead in the latest scan, metres.
    pub nearest_ahead: Option<f64>,
}

#[derive(Debug, Default)]
struct State {
    stats: WanderStats,
    /// Mean clearance on the left minus on the right in the latest scan, metres.
    left_minus_right: f64,
}

/// The wander node.
pub struct WanderNode {
    state: Rc<RefCell<State>>,
    cmd_vel: Publisher<Twist>,
    _scan: Subscription<LaserScan>,
    _timer: Timer,
    node: Node,
}

impl std::fmt::Debug for WanderNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WanderNode")
            .field("stats", &self.stats())
            .finish_non_exhaustive()
    }
}

/// Beams within this angle of straight ahead count as "ahead", radians.
const AHEAD: f64 = 0.5;

impl WanderNode {
    /// Creates the node in `executor`; parameters `speed` (m/s, default 0.4) and
    /// `safe_distance` (m, default 0.8).
    pub fn new(executor: &Executor) -> Result<WanderNode, topic_service::Error> {
        let node = executor.create_node("wander")?;
        let speed = node.declare_parameter("speed", 0.4)?;
        let safe_distance = node.declare_parameter("safe_distance", 0.8)?;
        let state = Rc::new(RefCell::new(State::default()));

        let seen = Rc::clone(&state);
        let scan =
            node.create_subscription("/scan", Qos::sensor_data(), move |m: &LaserScan| {
                let mut state = seen.borrow_mut();
                let clearance = |r: f32| {
                    if r.is_nan() {
                        None
                    } else {
                        Some(f64::from(r.min(m.range_max)))
                    }
                };
                let beams = m.ranges.iter().enumerate().filter_map(|(i, &r)| {
                    clearance(r).map(|c| {
                        (
                            f64::from(m.angle_min) + i as f64 * f64::from(m.angle_increment),
                            c,
                        )
                    })
                });
                let (mut nearest, mut left, mut right) = (None::<f64>, (0.0, 0), (0.0, 0));
                for (angle, c) in beams {
                    if angle.abs() <= AHEAD {
                        nearest = Some(nearest.map_or(c, |n| n.min(c)));
                    } else if angle > AHEAD && angle < 3.0 * AHEAD {
                        left = (left.0 + c, left.1 + 1);
                    } else if angle < -AHEAD && angle > -3.0 * AHEAD {
                        right = (right.0 + c, right.1 + 1);
                    }
                }
                let mean = |(sum, n): (f64, u32)| if n == 0 { 0.0 } else { sum / f64::from(n) };
                state.left_minus_right = mean(left) - mean(right);
                state.stats.nearest_ahead = nearest;
                state.stats.scans += 1;
            })?;

        let cmd_vel: Publisher<Twist> = node.create_publisher("/cmd_vel", Qos::keep_last(10))?;
        let deciding = Rc::clone(&state);
        let publisher = cmd_vel.clone();
        let timer = node.create_timer(Duration::from_millis(100), move || {
            let mut state = deciding.borrow_mut();
            let turn = if state.left_minus_right >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let command = match state.stats.nearest_ahead {
                None => return,
                Some(d) if d < safe_distance => Twist::planar(0.0, turn),
                Some(_) => Twist::planar(speed, (0.3 * state.left_minus_right).clamp(-0.5, 0.5)),
            };
            // A failed publish (after shutdown) only means the demo is over.
            if publisher.publish(&command).is_ok() {
                state.stats.commands += 1;
            }
        })?;
        Ok(WanderNode {
            state,
            cmd_vel,
            _scan: scan,
            _timer: timer,
            node,
        })
    }

    /// What the node has done so far.
    pub fn stats(&self) -> WanderStats {
        self.state.borrow().stats
    }

    /// Over DDS, waits until the bridge's `/cmd_vel` subscription is discovered (in-process:
    /// checks at once).
    pub fn wait_for_bridge(&self, timeout: Duration) -> Result<(), topic_service::Error> {
        self.cmd_vel.wait_for_subscriptions(1, timeout)
    }

    /// The node.
    pub fn node(&self) -> &Node {
        &self.node
    }
}
