//! The interface definitions of a tour that tasks 1 and 5 share, as a ROS package of
//! messages, services and actions would hold them: the tour's stops, the tour-planning
//! service and the navigation action.

use serde::{Deserialize, Serialize};
use topic_service::msg::geometry_msgs::{Point, PoseStamped};
use topic_service::{define_action, define_service, impl_message};

/// `tour_msgs/msg/TourStop`: a stop of the tour (`string name`, `geometry_msgs/Point
/// position`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TourStop {
    /// The stop's name.
    pub name: String,
    /// Where it is, in the map frame.
    pub position: Point,
}

/// `tour_msgs/srv/PlanTour` request: `geometry_msgs/PoseStamped start`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanTourRequest {
    /// Where the tour starts.
    pub start: PoseStamped,
}

/// `tour_msgs/srv/PlanTour` response: `bool success`, `string message`, `TourStop[] tour`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanTourResponse {
    /// Whether a tour was planned.
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
    /// The stops in visiting order.
    pub tour: Vec<TourStop>,
}

/// `tour_msgs/action/NavigateTo` goal: `TourStop target`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToGoal {
    /// Where to go.
    pub target: TourStop,
}

/// `tour_msgs/action/NavigateTo` result: `bool success`, `string message`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToResult {
    /// Whether the target was reached.
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
}

/// `tour_msgs/action/NavigateTo` feedback: `float64 distance_left`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToFeedback {
    /// Straight-line distance to the target, metres.
    pub distance_left: f64,
}

impl_message!(TourStop => "tour_msgs/msg/TourStop");

define_service! {
    /// `tour_msgs/srv/PlanTour`: plan the visit order of the map's targets from a start.
    pub PlanTour: "tour_msgs/srv/PlanTour" { request: PlanTourRequest, response: PlanTourResponse }
}

define_action! {
    /// `tour_msgs/action/NavigateTo`: drive to one stop.
    pub NavigateTo: "tour_msgs/action/NavigateTo" {
        goal: NavigateToGoal, result: NavigateToResult, feedback: NavigateToFeedback
    }
}
