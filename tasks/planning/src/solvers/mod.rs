//! Solvers: grid path planning, tour planning and POMDP planning.

pub mod astar;
pub mod distances;
mod frontier;
pub mod geometry;
pub mod grid;
pub mod path_planner;
pub mod pomdp;
pub mod raycast;
pub mod smoothing;
pub mod tour;
