//! `nav_msgs`: odometry and paths.

use serde::{Deserialize, Serialize};

use super::geometry_msgs::{PoseStamped, PoseWithCovariance, TwistWithCovariance};
use super::impl_message;
use super::std_msgs::Header;

/// `nav_msgs/msg/Odometry`: the robot's pose estimate and velocity (the `/odom` message).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Time, and the frame of the pose (usually `odom`).
    pub header: Header,
    /// The frame of the twist (usually `base_link`).
    pub child_frame_id: String,
    /// Pose in the header's frame.
    pub pose: PoseWithCovariance,
    /// Velocity in the child frame.
    pub twist: TwistWithCovariance,
}

/// `nav_msgs/msg/Path`: a sequence of poses to follow.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Path {
    /// Time and frame of the path.
    pub header: Header,
    /// The waypoints, in order.
    pub poses: Vec<PoseStamped>,
}

impl_message!(Odometry => "nav_msgs/msg/Odometry", Path => "nav_msgs/msg/Path");
