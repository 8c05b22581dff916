//! `tf2_msgs`: the message of the `/tf` topic.

use serde::{Deserialize, Serialize};

use super::geometry_msgs::TransformStamped;
use crate::impl_message;

/// `tf2_msgs/msg/TFMessage`: a batch of transforms (the `/tf` and `/tf_static` message).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TFMessage {
    /// The transforms, each with its own time and frames.
    pub transforms: Vec<TransformStamped>,
}

impl_message!(TFMessage => "tf2_msgs/msg/TFMessage");
