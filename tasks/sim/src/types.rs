//! The plain data the robot interface exchanges: poses, velocity commands, odometry, laser
//! scans and camera detections, in nalgebra types and SI units (metres, radians, seconds).

use nalgebra::{Isometry2, Point2, Vector2};
use serde::{Deserialize, Serialize};

/// A planar pose: position in the world frame (metres) and heading (radians,
/// counter-clockwise from the world x axis, normalized to `(-pi, pi]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose2 {
    /// Position in metres.
    pub position: Point2<f64>,
    /// Heading in radians.
    pub heading: f64,
}

impl Pose2 {
    /// A pose from coordinates and heading (the heading is normalized).
    pub fn new(x: f64, y: f64, heading: f64) -> Self {
        Self {
            position: Point2::new(x, y),
            heading: normalize_angle(heading),
        }
    }

    /// The pose as a rigid transform from the body frame to the world frame.
    pub fn isometry(&self) -> Isometry2<f64> {
        Isometry2::new(self.position.coords, self.heading)
    }

    /// The unit vector the pose is facing.
    pub fn direction(&self) -> Vector2<f64> {
        Vector2::new(self.heading.cos(), self.heading.sin())
    }

    /// Distance between the positions of two poses.
    pub fn distance_to(&self, other: &Pose2) -> f64 {
        nalgebra::distance(&self.position, &other.position)
    }
}

/// Normalizes an angle to `(-pi, pi]`.
pub fn normalize_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut a = angle.rem_euclid(TAU);
    if a > PI {
        a -= TAU;
    }
    a
}

/// A velocity command or measured body velocity of the differential-drive robot.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Twist {
    /// Forward speed in m/s.
    pub v: f64,
    /// Turn rate in rad/s, counter-clockwise positive.
    pub omega: f64,
}

impl Twist {
    /// A twist from forward speed and turn rate.
    pub fn new(v: f64, omega: f64) -> Self {
        Self { v, omega }
    }
}

/// The robot's pose estimate (a localization result, like AMCL's): the true pose with
/// small seeded noise, sampled on the simulator's pose schedule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseEstimate {
    /// Simulation time of the sample, seconds.
    pub stamp: f64,
    /// The estimated pose in the world (map) frame.
    pub pose: Pose2,
}

/// Wheel odometry: a pose integrated from noisy wheel motion in the odometry frame (which
/// starts at the robot's start pose and drifts), and the measured body velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Simulation time of the sample, seconds.
    pub stamp: f64,
    /// Integrated pose in the odometry frame.
    pub pose: Pose2,
    /// Measured body velocity.
    pub twist: Twist,
}

/// One laser scan, laid out like a ROS `sensor_msgs/LaserScan`: beam `i` points at
/// `angle_min + i * angle_increment` in the robot frame. A range is `f64::INFINITY` when
/// nothing was hit within `range_max`, and `f64::NAN` for a dropped (invalid) beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserScan {
    /// Simulation time of the sample, seconds.
    pub stamp: f64,
    /// Angle of the first beam, radians, in the robot frame.
    pub angle_min: f64,
    /// Angle between consecutive beams, radians.
    pub angle_increment: f64,
    /// Shortest range reported, metres.
    pub range_min: f64,
    /// Longest range reported, metres.
    pub range_max: f64,
    /// One range per beam, metres.
    pub ranges: Vec<f64>,
}

impl LaserScan {
    /// The angle of beam `i` in the robot frame.
    pub fn angle(&self, i: usize) -> f64 {
        self.angle_min + i as f64 * self.angle_increment
    }

    /// Whether a range is a valid hit (finite, within the limits).
    pub fn is_hit(&self, range: f64) -> bool {
        range.is_finite() && range >= self.range_min && range <= self.range_max
    }
}

/// One object the camera's detector reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// What the detector recognized the object as (for example `target`); with the
    /// "partial view" the label can be wrong, see [`crate::CameraParams`].
    pub label: String,
    /// Bearing of the object in the robot frame, radians (noisy).
    pub bearing: f64,
    /// Estimated distance to the object, metres (noisy).
    pub distance: f64,
}

/// The detector's output for one camera frame.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Detections {
    /// Simulation time of the frame, seconds.
    pub stamp: f64,
    /// `false` when the camera produced no valid frame (a camera dropout fault).
    pub valid: bool,
    /// The detections of the frame (empty when nothing was seen).
    pub items: Vec<Detection>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_are_normalized_to_half_open_interval() {
        use std::f64::consts::PI;
        assert!((normalize_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-0.5) + 0.5).abs() < 1e-12);
        assert!((Pose2::new(0.0, 0.0, 7.0).heading - (7.0 - 2.0 * PI)).abs() < 1e-12);
    }

    #[test]
    fn pose_isometry_maps_body_x_to_heading() {
        let p = Pose2::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        let q = p.isometry() * Point2::new(1.0, 0.0);
        assert!((q.x - 1.0).abs() < 1e-12 && (q.y - 3.0).abs() < 1e-12);
    }
}
