//! Skills: path following, laser-scan processing, avoidance, wander, approach, target
//! tracking and the greedy chase rule.

pub mod angles;
pub mod approach;
pub mod avoidance;
pub mod chase;
pub mod command;
pub mod free_direction;
pub mod obstacle;
pub mod path_following;
pub mod scan;
pub mod tracking;
pub mod wander;
