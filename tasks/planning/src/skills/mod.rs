//! Skills: path following and goal seeking, laser-scan processing, obstacle detection
//! (frontal, or against a known map), avoidance and evasion, wander and covering search,
//! approach, target recognition and tracking, and the greedy chase rule.

pub mod angles;
pub mod approach;
pub mod avoidance;
pub mod chase;
pub mod command;
pub mod coverage;
pub mod evasion;
pub mod free_direction;
pub mod goal_seeking;
pub mod hazard;
pub mod obstacle;
pub mod path_following;
pub mod scan;
pub mod sighting;
pub mod tracking;
pub mod wander;
