//! Task code that several tasks share, kept once (the reuse analysis counts each file as D
//! of every implementation of a task that lists it in `reuse.toml`'s `shared`):
//!
//! - [`walls`]: the known map's walls as segments and for ray casting;
//! - [`grid`]: the known map as an inflated planning grid;
//! - [`pursuit`]: pure-pursuit parameters within the robot's exported speed limits;
//! - [`scan`]: the simulator's laser scan as the skills' scan;
//! - [`tour`]: the tour problem, its PDDL and the decisions of a tour (tasks 1 and 5);
//! - [`tour_msgs`]: the tour's message, service and action types (tasks 1 and 5);
//! - [`hazard`]: the detection of and evasion from unexplained obstacles (tasks 2 and 5);
//! - [`hazard_msgs`]: the hazard report's message type (tasks 2 and 5).
//!
//! And the scenario side the scenarios share (environment, listed in no `shared`):
//!
//! - [`placement`]: seeded placements on a floor and the moving obstacles' phases;
//! - [`visits`]: the ground-truth visits a claimed visit order is judged by.

pub mod grid;
pub mod hazard;
pub mod hazard_msgs;
pub mod placement;
pub mod pursuit;
pub mod scan;
pub mod tour;
pub mod tour_msgs;
pub mod visits;
pub mod walls;
