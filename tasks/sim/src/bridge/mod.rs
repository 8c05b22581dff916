//! The ROS bridge, the environment side of the topic-service approach (like a Gazebo
//! plugin): a node that publishes the simulated robot's sensors as ROS 2 topics and applies
//! the velocity commands it receives, over either transport.
//!
//! | topic | type | direction | rate |
//! |---|---|---|---|
//! | `/clock` | `rosgraph_msgs/msg/Clock` | out | every physics step (20 Hz) |
//! | `/scan` | `sensor_msgs/msg/LaserScan` | out | laser rate (10 Hz) |
//! | `/odom` | `nav_msgs/msg/Odometry` | out | odometry rate (20 Hz) |
//! | `/pose` | `geometry_msgs/msg/PoseStamped` | out | pose-estimate rate (20 Hz) |
//! | `/camera/detections` | `robot_msgs/msg/DetectionArray` | out | camera rate (10 Hz) |
//! | `/cmd_vel` | `geometry_msgs/msg/Twist` | in | applied before the next physics step |
//! | `/map` | `sim_msgs/msg/KnownMap` | out, latched ([`map_server`]) | once |
//!
//! The bridge does not run the simulator on its own: whoever owns the [`Sim`] calls
//! [`RosBridge::step`] once per physics step and spins the executor in between (in real
//! time over DDS, as fast as possible in-process), so the software's callbacks and timers
//! see simulated time advance exactly as the simulator does.
//!
//! A step's samples are published in this order: odometry and the pose estimate, then the
//! laser scan and the camera frame, then the `/clock` message that moves time to the
//! step's end. In-process, messages are delivered in publishing order and a due timer runs
//! before queued messages (as rclcpp's executor does), so a callback on a scan or a frame
//! finds the pose estimate of its own instant, and a timer due at time `t` runs after every
//! sample stamped up to `t` has been delivered: a 10 Hz control timer reads the sensors of
//! its own instant, as a behavior tree ticked after the step does, rather than those of the
//! step before. Over DDS there is no order across topics.

pub mod convert;
pub mod demo;
pub mod map_server;
pub mod wander;

use std::cell::Cell;
use std::rc::Rc;
use std::time::Duration;

use topic_service::msg::geometry_msgs::{PoseStamped, Twist as TwistMsg};
use topic_service::msg::nav_msgs::Odometry as OdometryMsg;
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::msg::rosgraph_msgs::Clock;
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;
use topic_service::{Executor, Node, NodeOptions, Publisher, Qos, Subscription};

use crate::interface::RobotInterface;
use crate::sim::Sim;
use crate::types::Twist;

/// The bridge node's name.
pub const NODE_NAME: &str = "sim_bridge";

/// The publishers' QoS: reliable keep-last 10, so that reliable and best-effort
/// subscribers (such as `ros2 topic echo` or a Cyclone DDS reader) both match.
fn sensor_qos() -> Qos {
    Qos::keep_last(10)
}

/// The bridge: owns its node, publishers and the `/cmd_vel` subscription.
pub struct RosBridge {
    node: Node,
    clock: Publisher<Clock>,
    scan: Publisher<LaserScanMsg>,
    odom: Publisher<OdometryMsg>,
    pose: Publisher<PoseStamped>,
    detections: Publisher<DetectionArray>,
    pending_command: Rc<Cell<Option<Twist>>>,
    commands_received: Rc<Cell<u64>>,
    _cmd_vel: Subscription<TwistMsg>,
}

impl std::fmt::Debug for RosBridge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosBridge")
            .field("node", &self.node.fully_qualified_name())
            .field("commands_received", &self.commands_received.get())
            .finish_non_exhaustive()
    }
}

impl RosBridge {
    /// Creates the bridge node in `executor`. It keeps the system clock (it is the source
    /// of `/clock`, not a follower).
    pub fn new(executor: &Executor) -> Result<RosBridge, topic_service::Error> {
        let node =
            executor.create_node_with_options(NODE_NAME, NodeOptions::new().use_sim_time(false))?;
        let pending_command = Rc::new(Cell::new(None));
        let commands_received = Rc::new(Cell::new(0));
        let (pending, count) = (Rc::clone(&pending_command), Rc::clone(&commands_received));
        let cmd_vel =
            node.create_subscription("/cmd_vel", Qos::keep_last(10), move |m: &TwistMsg| {
                pending.set(Some(convert::command(m)));
                count.set(count.get() + 1);
            })?;
        Ok(RosBridge {
            clock: node.create_publisher("/clock", sensor_qos())?,
            scan: node.create_publisher("/scan", sensor_qos())?,
            odom: node.create_publisher("/odom", sensor_qos())?,
            pose: node.create_publisher("/pose", sensor_qos())?,
            detections: node.create_publisher("/camera/detections", sensor_qos())?,
            node,
            pending_command,
            commands_received,
            _cmd_vel: cmd_vel,
        })
    }

    /// The bridge's node.
    pub fn node(&self) -> &Node {
        &self.node
    }

    /// How many `/cmd_vel` messages have arrived.
    pub fn commands_received(&self) -> u64 {
        self.commands_received.get()
    }

    /// Publishes the simulator's current time and every sensor's latest sample (for the
    /// start of an episode, before the first step).
    pub fn publish_all(&self, sim: &Sim) -> Result<(), topic_service::Error> {
        self.odom.publish(&convert::odometry(&sim.odometry()))?;
        self.pose.publish(&convert::pose_estimate(&sim.pose()))?;
        self.publish_scan(sim)?;
        self.detections
            .publish(&convert::detections(sim.detections()))?;
        self.publish_clock(sim)
    }

    /// Applies the latest `/cmd_vel` (if one came since the last step), advances the
    /// simulator one physics step, and publishes the samples the step produced, then
    /// `/clock` (see the module docs for why in this order).
    pub fn step(&self, sim: &mut Sim) -> Result<(), topic_service::Error> {
        if let Some(command) = self.pending_command.take() {
            sim.command(command);
        }
        sim.step();
        let updates = sim.updates();
        if updates.odometry {
            self.odom.publish(&convert::odometry(&sim.odometry()))?;
        }
        if updates.pose {
            self.pose.publish(&convert::pose_estimate(&sim.pose()))?;
        }
        if updates.laser {
            self.publish_scan(sim)?;
        }
        if updates.camera {
            self.detections
                .publish(&convert::detections(sim.detections()))?;
        }
        self.publish_clock(sim)
    }

    fn publish_clock(&self, sim: &Sim) -> Result<(), topic_service::Error> {
        self.clock.publish(&Clock {
            clock: convert::stamp(sim.time()),
        })
    }

    fn publish_scan(&self, sim: &Sim) -> Result<(), topic_service::Error> {
        let scan_time = 1.0 / sim.params().rates.laser;
        self.scan
            .publish(&convert::laser_scan(sim.scan(), scan_time))
    }

    /// Over DDS, waits until `subscribers` subscriptions have been discovered on `/clock`
    /// and `/scan`, so that the first samples are not lost (in-process: checks at once).
    pub fn wait_for_subscribers(
        &self,
        subscribers: usize,
        timeout: Duration,
    ) -> Result<(), topic_service::Error> {
        self.clock.wait_for_subscriptions(subscribers, timeout)?;
        self.scan.wait_for_subscriptions(subscribers, timeout)
    }
}
