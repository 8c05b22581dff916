//! `robot_msgs`: the project's own messages and services (camera detections, planning
//! requests), defined in ROS 2 style as if by a `robot_msgs` package.

use serde::{Deserialize, Serialize};

use super::ServiceType;
use super::geometry_msgs::{Point, PoseStamped};
use super::impl_message;
use super::nav_msgs::Path;
use super::std_msgs::Header;

/// `robot_msgs/msg/Detection`: one object seen by the camera.
///
/// As `.msg`: `string id`, `string label`, `geometry_msgs/Point position`, `float64 range`,
/// `float64 bearing`, `float64 confidence`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// Identifier of the detected object.
    pub id: String,
    /// Class of the object (for example `target`).
    pub label: String,
    /// Estimated position, in the header's frame.
    pub position: Point,
    /// Estimated distance from the camera, m.
    pub range: f64,
    /// Estimated bearing from the camera's axis, rad, counter-clockwise.
    pub bearing: f64,
    /// Detector confidence in [0, 1].
    pub confidence: f64,
}

/// `robot_msgs/msg/DetectionArray`: everything the camera saw in one frame (the
/// `/camera/detections` message).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DetectionArray {
    /// Time of the frame, and the frame the positions are in.
    pub header: Header,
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

/// `robot_msgs/srv/PlanPath`: ask a planner for a path between two poses.
#[derive(Debug, Clone, Copy)]
pub struct PlanPath;

impl ServiceType for PlanPath {
    type Request = PlanPathRequest;
    type Response = PlanPathResponse;
    const TYPE_NAME: &'static str = "robot_msgs/srv/PlanPath";
}

impl_message!(
    Detection => "robot_msgs/msg/Detection",
    DetectionArray => "robot_msgs/msg/DetectionArray",
    PlanPathRequest => "robot_msgs/srv/PlanPath_Request",
    PlanPathResponse => "robot_msgs/srv/PlanPath_Response",
);
