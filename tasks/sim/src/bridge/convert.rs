//! Conversions between the simulator's robot-interface types and ROS 2 messages: what the
//! bridge publishes and the recorder writes, and back (`/cmd_vel` to a velocity command, and
//! the recorded messages to the types the reader returns).

use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::geometry_msgs::{
    self, Point, Pose, PoseStamped, Quaternion, Transform, TransformStamped, TwistStamped, Vector3,
};
use topic_service::msg::nav_msgs;
use topic_service::msg::robot_msgs::{Detection, DetectionArray};
use topic_service::msg::sensor_msgs;
use topic_service::msg::std_msgs::Header;
use topic_service::msg::tf2_msgs::TFMessage;

use crate::types::{self, Detections, LaserScan, Odometry, Pose2, PoseEstimate, Twist};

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

/// A ROS time stamp as simulation seconds (the nearest `f64` to its nanosecond count, so
/// a stamp made by [`stamp`] reads back as the rounded time).
pub fn seconds(stamp: &Time) -> f64 {
    stamp.as_nanos() as f64 / 1e9
}

fn header(seconds: f64, frame: &str) -> Header {
    Header {
        stamp: stamp(seconds),
        frame_id: frame.to_owned(),
    }
}

/// A planar pose as a 3D pose (z = 0, rotation about z).
pub fn pose(p: &Pose2) -> Pose {
    Pose {
        position: Point {
            x: p.position.x,
            y: p.position.y,
            z: 0.0,
        },
        orientation: Quaternion::from_yaw(p.heading),
    }
}

/// The planar pose of a 3D pose (position x, y and the rotation about z).
pub fn planar(pose: &Pose) -> Pose2 {
    Pose2::new(pose.position.x, pose.position.y, pose.orientation.yaw())
}

/// A planar pose in `frame` at time `seconds` as `geometry_msgs/msg/PoseStamped`.
pub fn pose_stamped(seconds: f64, frame: &str, p: &Pose2) -> PoseStamped {
    PoseStamped {
        header: header(seconds, frame),
        pose: pose(p),
    }
}

/// The transform placing `child` at the planar pose `p` of `parent`, at time `seconds`, as
/// the one transform of a `tf2_msgs/msg/TFMessage`.
pub fn transform(seconds: f64, parent: &str, child: &str, p: &Pose2) -> TFMessage {
    let Pose {
        position,
        orientation,
    } = pose(p);
    TFMessage {
        transforms: vec![TransformStamped {
            header: header(seconds, parent),
            child_frame_id: child.to_owned(),
            transform: Transform {
                translation: Vector3 {
                    x: position.x,
                    y: position.y,
                    z: position.z,
                },
                rotation: orientation,
            },
        }],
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

/// A scan back from `sensor_msgs/msg/LaserScan`: the ranges and geometry as the `f32` they
/// were sent as, +inf and NaN kept, so a scan made by [`laser_scan`] reads back exactly up to
/// that rounding (none for the simulator's scans, already in `f32`) and the stamp's to the
/// nanosecond.
pub fn scan(msg: &sensor_msgs::LaserScan) -> LaserScan {
    LaserScan {
        stamp: seconds(&msg.header.stamp),
        angle_min: f64::from(msg.angle_min),
        angle_increment: f64::from(msg.angle_increment),
        range_min: f64::from(msg.range_min),
        range_max: f64::from(msg.range_max),
        ranges: msg.ranges.iter().map(|&r| f64::from(r)).collect(),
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
    pose_stamped(estimate.stamp, MAP_FRAME, &estimate.pose)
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

/// A camera frame back from `robot_msgs/msg/DetectionArray` (labels, bearings, ranges).
pub fn detections_from(msg: &DetectionArray) -> Detections {
    Detections {
        stamp: seconds(&msg.header.stamp),
        valid: msg.valid,
        items: msg
            .detections
            .iter()
            .map(|d| types::Detection {
                label: d.label.clone(),
                bearing: d.bearing,
                distance: d.range,
            })
            .collect(),
    }
}

/// A velocity command given at time `seconds` as `geometry_msgs/msg/TwistStamped` in
/// `base_link`.
pub fn twist_stamped(seconds: f64, cmd: Twist) -> TwistStamped {
    TwistStamped {
        header: header(seconds, BASE_FRAME),
        twist: geometry_msgs::Twist::planar(cmd.v, cmd.omega),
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
        // Back: these values are exact in f32, so the scan returns unchanged.
        let back = super::scan(&msg);
        assert_eq!(back.ranges[..2], scan.ranges[..2]);
        assert!(back.ranges[2].is_nan());
        assert_eq!(back.ranges[3..], scan.ranges[3..]);
        assert_eq!(
            (back.stamp, back.angle_min, back.angle_increment),
            (1.5, -1.0, 0.5)
        );
    }

    #[test]
    fn transforms_and_detections_carry_the_pose_and_the_frame() {
        let p = Pose2::new(1.0, -2.0, 0.75);
        let tf = transform(3.0, MAP_FRAME, BASE_FRAME, &p);
        let t = &tf.transforms[0];
        assert_eq!(
            (t.header.frame_id.as_str(), t.child_frame_id.as_str()),
            ("map", "base_link")
        );
        assert_eq!(
            (t.transform.translation.x, t.transform.translation.y),
            (1.0, -2.0)
        );
        assert_eq!(t.transform.rotation, Quaternion::from_yaw(0.75));
        let frame = Detections {
            stamp: 0.25,
            valid: true,
            items: vec![types::Detection {
                label: "target".into(),
                bearing: 0.5,
                distance: 2.0,
            }],
        };
        assert_eq!(detections_from(&detections(&frame)), frame);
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
        assert!((planar(&msg.pose).heading - 0.75).abs() < 1e-12);
        assert_eq!(seconds(&msg.header.stamp), 2.0);
        let cmd = twist_stamped(2.0, Twist::new(0.3, -0.2));
        assert_eq!(cmd.header.frame_id, BASE_FRAME);
        assert_eq!(
            command(&geometry_msgs::Twist::planar(0.3, -0.2)),
            Twist::new(0.3, -0.2)
        );
    }
}
