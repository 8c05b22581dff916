//! `nav_msgs`: odometry, paths, occupancy-grid maps and the planning service.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use super::geometry_msgs::{Pose, PoseStamped, PoseWithCovariance, TwistWithCovariance};
use super::std_msgs::Header;
use crate::{define_service, impl_message};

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

/// `nav_msgs/msg/MapMetaData`: size, resolution and placement of an occupancy grid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct MapMetaData {
    /// When the map was loaded.
    pub map_load_time: Time,
    /// Cell edge length, m.
    pub resolution: f32,
    /// Cells per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Pose of cell (0, 0)'s corner in the map frame.
    pub origin: Pose,
}

/// `nav_msgs/msg/OccupancyGrid`: a 2-D map of occupancy probabilities (the `/map` message).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct OccupancyGrid {
    /// Time and frame of the map.
    pub header: Header,
    /// Size and placement.
    pub info: MapMetaData,
    /// Row-major cells starting at (0, 0): occupancy 0-100, -1 unknown.
    pub data: Vec<i8>,
}

/// `nav_msgs/srv/GetPlan` request: `geometry_msgs/PoseStamped start`,
/// `geometry_msgs/PoseStamped goal`, `float32 tolerance`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetPlanRequest {
    /// Where the plan starts.
    pub start: PoseStamped,
    /// Where it should end.
    pub goal: PoseStamped,
    /// How far from the goal the plan may end if the goal is blocked, m.
    pub tolerance: f32,
}

/// `nav_msgs/srv/GetPlan` response: `nav_msgs/Path plan`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GetPlanResponse {
    /// The plan; no poses if none was found.
    pub plan: Path,
}

define_service! {
    /// `nav_msgs/srv/GetPlan`: ask a planner for a plan between two poses.
    pub GetPlan: "nav_msgs/srv/GetPlan" { request: GetPlanRequest, response: GetPlanResponse }
}

impl_message!(
    Odometry => "nav_msgs/msg/Odometry",
    Path => "nav_msgs/msg/Path",
    MapMetaData => "nav_msgs/msg/MapMetaData",
    OccupancyGrid => "nav_msgs/msg/OccupancyGrid",
);
