//! `robot_msgs`: the project's own messages and services (camera detections, planning
//! requests), defined in ROS 2 style as if by a `robot_msgs` package.

use serde::{Deserialize, Serialize};

use super::geometry_msgs::{Point, PoseStamped};
use super::nav_msgs::Path;
use super::std_msgs::Header;
use crate::{define_service, impl_message};

/// `robot_msgs/msg/Detection`: one object the camera's detector reported.
///
/// As `.msg`: `string label`, `float64 bearing`, `float64 range`,
/// `geometry_msgs/Point position`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// What the detector recognized the object as (for example `target`).
    pub label: String,
    /// Bearing of the object from the camera's axis, rad, counter-clockwise.
    pub bearing: f64,
    /// Estimated distance to the object, m.
    pub range: f64,
    /// The same estimate as a point in the header's frame.
    pub position: Point,
}

/// `robot_msgs/msg/DetectionArray`: the detector's output for one camera frame (the
/// `/camera/detections` message).
///
/// As `.msg`: `std_msgs/Header header`, `bool valid`, `Detection[] detections`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DetectionArray {
    /// Time of the frame, and the frame the positions are in.
    pub header: Header,
    /// `false` when the camera produced no valid frame (a dropout).
    pub valid: bool,
    /// The detections; empty when nothing was seen.
    pub detections: Vec<Detection>,
}

/// `robot_msgs/srv/PlanPath` request: `geometry_msgs/PoseStamped start`,
/// `geometry_msgs/PoseStamped goal`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanPathRequest {
    /// Where the path starts.
    pub start: PoseStamped,
    /// Where it should end.
    pub goal: PoseStamped,
}

/// `robot_msgs/srv/PlanPath` response: `bool success`, `nav_msgs/Path path`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanPathResponse {
    /// Whether a path was found.
    pub success: bool,
    /// The path, empty on failure.
    pub path: Path,
}

define_service! {
    /// `robot_msgs/srv/PlanPath`: ask a planner for a path between two poses.
    pub PlanPath: "robot_msgs/srv/PlanPath" {
        request: PlanPathRequest,
        response: PlanPathResponse,
    }
}

impl_message!(
    Detection => "robot_msgs/msg/Detection",
    DetectionArray => "robot_msgs/msg/DetectionArray",
);
