//! Wheel odometry: the robot's true motion of each step, measured with seeded relative
//! noise and heading drift, integrated into a pose in the odometry frame.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::params::OdometryParams;
use crate::types::{Odometry, Pose2, Twist, normalize_angle};

/// The integrating odometer.
pub(crate) struct Odometer {
    rng: ChaCha8Rng,
    pose: Pose2,
    twist: Twist,
}

impl Odometer {
    /// An odometer whose frame coincides with the world frame at `start`.
    pub(crate) fn new(start: Pose2, rng: ChaCha8Rng) -> Self {
        Self {
            rng,
            pose: start,
            twist: Twist::default(),
        }
    }

    /// Measures the motion from `before` to `after` during `dt` seconds.
    pub(crate) fn measure(&mut self, before: &Pose2, after: &Pose2, dt: f64, p: &OdometryParams) {
        let n1: f64 = self.rng.sample(StandardNormal);
        let n2: f64 = self.rng.sample(StandardNormal);
        let n3: f64 = self.rng.sample(StandardNormal);
        let d = after.position - before.position;
        let ds = d.dot(&before.direction());
        let dtheta = normalize_angle(after.heading - before.heading);
        let ds_m = ds * (1.0 + p.linear_sigma * n1);
        let dtheta_m = dtheta * (1.0 + p.angular_sigma * n2) + p.drift_per_metre * ds.abs() * n3;
        let mid = self.pose.heading + dtheta_m / 2.0;
        self.pose = Pose2::new(
            self.pose.position.x + ds_m * mid.cos(),
            self.pose.position.y + ds_m * mid.sin(),
            self.pose.heading + dtheta_m,
        );
        self.twist = Twist::new(ds_m / dt, dtheta_m / dt);
    }

    /// The current reading.
    pub(crate) fn reading(&self, stamp: f64) -> Odometry {
        Odometry {
            stamp,
            pose: self.pose,
            twist: self.twist,
        }
    }
}
