//! Technical algorithms shared by the three implementations of each task. They take plain
//! geometry, grids and scans (nalgebra types) and know nothing about behavior trees, topics
//! or the simulator's internals.
//!
//! The two top-level modules are counted differently by the reuse analysis: [`solvers`] is
//! the analogue of the paper's third-party planners, [`skills`] of its task-specific
//! technical algorithms.
#![deny(missing_docs)]

pub mod skills;
pub mod solvers;
