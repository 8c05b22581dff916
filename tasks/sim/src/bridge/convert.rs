//! Conversions from the simulator's robot-interface types to ROS 2 messages, and from
//! `/cmd_vel` back to a velocity command.

use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::geometry_msgs::{self, Point, Pose, PoseStamped, Quaternion};
use topic_service::msg::nav_msgs;
use topic_service::msg::robot_msgs::{Detection, DetectionArray};
use topic_service::msg::sensor_msgs;
use topic_service::msg::std_msgs::Header;

use crate::types::{Detections, LaserScan, Odometry, Pose2, PoseEstimate, Twist};

/// The robot's body frame (the laser and camera sit at its centre).
pub const BASE_FRAME: &str = "base_link";
/// The odometry frame.
pub const ODOM_FRAME: &str = "odom";
/// The world frame of the pose estimate.
pub const MAP_FRAME: &str = "map";

/// Simulation seconds as a ROS time stamp.
pub fn stamp(seconds: f64) -> Time {
    Time::from_secs_f64(seconds)
}

fn header(seconds: f64, frame: &str) -> Header {
    Header {
        stamp: stamp(seconds),
        frame_id: frame.to_owned(),
    }
}

fn pose(p: &Pose2) -> Pose {
    Pose {
        position: Point {
            x: p.position.x,
            y: p.position.y,
            z: 0.0,
        },
        orientation: Quaternion::from_yaw(p.heading),
    }
}

/// A scan as `sensor_msgs/msg/LaserScan`. Ranges keep the REP 117 conventions the
/// simulator already follows: `+inf` for no return, NaN for an invalid beam.
pub fn laser_scan(scan: &LaserScan, scan_time: f64) -> sensor_msgs::LaserScan {
    let last = scan.ranges.len().saturating_sub(1);
    sensor_msgs::LaserScan {
        header: header(scan.stamp, BASE_FRAME),
        angle_min: scan.angle_min as f32,
        angle_max: scan.angle(last) as f32,
        angle_increment: scan.angle_increment as f32,
        time_increment: 0.0,
        scan_time: scan_time as f32,
        range_min: scan.range_min as f32,
        range_max: scan.range_max as f32,
        ranges: scan.ranges.iter().map(|&r| r as f32).collect(),
        intensities: Vec::new(),
    }
}

/// Wheel odometry as `nav_msgs/msg/Odometry` (pose in `odom`, twist in `base_link`).
pub fn odometry(odom: &Odometry) -> nav_msgs::Odometry {
    nav_msgs::Odometry {
        header: header(odom.stamp, ODOM_FRAME),
        child_frame_id: BASE_FRAME.to_owned(),
        pose: geometry_msgs::PoseWithCovariance {
            pose: pose(&odom.pose),
            covariance: [0.0; 36],
        },
        twist: geometry_msgs::TwistWithCovariance {
            twist: geometry_msgs::Twist::planar(odom.twist.v, odom.twist.omega),
            covariance: [0.0; 36],
        },
    }
}

/// The pose estimate as `geometry_msgs/msg/PoseStamped` in `map`.
pub fn pose_estimate(estimate: &PoseEstimate) -> PoseStamped {
    PoseStamped {
        header: header(estimate.stamp, MAP_FRAME),
        pose: pose(&estimate.pose),
    }
}

/// A camera frame's detections as `robot_msgs/msg/DetectionArray` in `base_link`.
pub fn detections(frame: &Detections) -> DetectionArray {
    DetectionArray {
        header: header(frame.stamp, BASE_FRAME),
        valid: frame.valid,
        detections: frame
            .items
            .iter()
            .map(|d| Detection {
                label: d.label.clone(),
                bearing: d.bearing,
                range: d.distance,
                position: Point {
                    x: d.distance * d.bearing.cos(),
                    y: d.distance * d.bearing.sin(),
                    z: 0.0,
                },
            })
            .collect(),
    }
}

/// A `/cmd_vel` message as the planar command the robot takes (forward speed, turn rate).
pub fn command(twist: &geometry_msgs::Twist) -> Twist {
    Twist::new(twist.linear.x, twist.angular.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scan_keeps_its_geometry_and_special_ranges() {
        let scan = LaserScan {
            stamp: 1.5,
            angle_min: -1.0,
            angle_increment: 0.5,
            range_min: 0.1,
            range_max: 8.0,
            ranges: vec![1.0, f64::INFINITY, f64::NAN, 2.0, 3.0],
        };
        let msg = laser_scan(&scan, 0.1);
        assert_eq!(
            msg.header.stamp,
            Time {
                sec: 1,
                nanosec: 500_000_000
            }
        );
        assert_eq!(msg.angle_max, 1.0);
        assert_eq!(msg.ranges.len(), 5);
        assert!(msg.ranges[1].is_infinite() && msg.ranges[2].is_nan());
    }

    #[test]
    fn poses_and_commands_round_trip() {
        let estimate = PoseEstimate {
            stamp: 2.0,
            pose: Pose2::new(1.0, -2.0, 0.75),
        };
        let msg = pose_estimate(&estimate);
        assert_eq!(msg.header.frame_id, MAP_FRAME);
        assert!((msg.pose.orientation.yaw() - 0.75).abs() < 1e-12);
        assert_eq!(
            command(&geometry_msgs::Twist::planar(0.3, -0.2)),
            Twist::new(0.3, -0.2)
        );
    }
}
