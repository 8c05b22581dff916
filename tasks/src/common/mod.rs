//! Task code that several tasks share, kept once (the reuse analysis counts each file as D
//! of every implementation of a task that lists it in `reuse.toml`'s `shared`):
//!
//! - [`walls`]: the known map's walls as segments;
//! - [`grid`]: the known map as an inflated planning grid;
//! - [`pursuit`]: pure-pursuit parameters within the robot's exported speed limits;
//! - [`scan`]: the simulator's laser scan as the skills' scan.

pub mod grid;
pub mod pursuit;
pub mod scan;
pub mod walls;
