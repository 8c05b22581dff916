//! The interface definition of the hazard report that tasks 2 and 5 share, as a ROS
//! package of messages would hold it: whether an object the known map does not explain is
//! near, or the laser blind.

use serde::{Deserialize, Serialize};
use topic_service::impl_message;
use topic_service::msg::geometry_msgs::Point;
use topic_service::msg::std_msgs::Header;

/// `hazard_msgs/msg/Obstacle`: `std_msgs/Header header`, `bool blind`, `bool near`,
/// `float64 bearing`, `float64 range`, `geometry_msgs/Point position`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ObstacleMsg {
    /// The scan's time.
    pub header: Header,
    /// The scan was unusable.
    pub blind: bool,
    /// An unexplained object is near.
    pub near: bool,
    /// Its bearing in the robot frame, rad.
    pub bearing: f64,
    /// The range of its nearest return, m.
    pub range: f64,
    /// Where it is, in the map frame.
    pub position: Point,
}

impl_message!(ObstacleMsg => "hazard_msgs/msg/Obstacle");
