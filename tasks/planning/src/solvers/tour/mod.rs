//! Tour planning for target navigation, in the way ROSPlan works: a problem generator turns
//! the map, the robot position and the targets into a planning problem, which can be
//! written out as PDDL or solved exactly by the built-in planner.

pub mod error;
pub mod generator;
pub mod held_karp;
pub mod pddl;
pub mod problem;
