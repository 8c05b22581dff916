//! The built-in benchmark models: Tiger, Tag and LaserTag, with the online planner's
//! heuristics for the two chases.

pub mod grid_chase;
pub mod laser_tag;
pub mod tag;
pub mod tiger;

pub use laser_tag::LaserTag;
pub use tag::Tag;
pub use tiger::{TIGER_POMDP, tiger};
