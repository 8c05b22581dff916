//! The robot interface every task implementation uses, whatever its framework: read time,
//! pose estimate, odometry, laser scan and detections; write velocity commands.

use crate::types::{Detections, LaserScan, Odometry, PoseEstimate, Twist};

/// What software sees of the robot. Reads return the latest sample the simulator took on
/// its own fixed schedule (see [`crate::SensorRates`]), so reading more or less often
/// changes nothing in the simulated world. A command holds until the next command.
///
/// [`crate::Sim`] implements it; the ROS bridge exposes the same data as topics.
pub trait RobotInterface {
    /// Simulation time in seconds since the episode started.
    fn time(&self) -> f64;
    /// The latest pose estimate (localization in the world frame).
    fn pose(&self) -> PoseEstimate;
    /// The latest wheel odometry.
    fn odometry(&self) -> Odometry;
    /// The latest laser scan.
    fn scan(&self) -> &LaserScan;
    /// The latest camera detector output.
    fn detections(&self) -> &Detections;
    /// Commands forward speed and turn rate; the robot applies its velocity and
    /// acceleration limits.
    fn command(&mut self, cmd: Twist);
}
