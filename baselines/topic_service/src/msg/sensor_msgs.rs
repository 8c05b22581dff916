//! `sensor_msgs`: the laser scan.

use serde::{Deserialize, Serialize};

use super::std_msgs::Header;
use crate::impl_message;

/// `sensor_msgs/msg/LaserScan`: one sweep of a planar range finder (the `/scan` message).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LaserScan {
    /// Time of the first beam, and the scanner's frame.
    pub header: Header,
    /// Angle of the first beam, rad.
    pub angle_min: f32,
    /// Angle of the last beam, rad.
    pub angle_max: f32,
    /// Angle between beams, rad.
    pub angle_increment: f32,
    /// Time between beams, s.
    pub time_increment: f32,
    /// Time between scans, s.
    pub scan_time: f32,
    /// Shortest valid range, m.
    pub range_min: f32,
    /// Longest valid range, m.
    pub range_max: f32,
    /// Measured ranges, m; values outside [range_min, range_max] are invalid (dropouts).
    pub ranges: Vec<f32>,
    /// Intensities, device-specific units; may be empty.
    pub intensities: Vec<f32>,
}

impl_message!(LaserScan => "sensor_msgs/msg/LaserScan");
