//! Why a tour problem could not be built or solved.

use thiserror::Error;

/// Errors of the tour problem, its generator and its planner.
#[derive(Debug, Error, PartialEq)]
pub enum TourError {
    /// The cost matrix is not square with one row per waypoint.
    #[error("cost matrix is {rows}x{cols} but there are {waypoints} waypoints")]
    MatrixShape {
        /// Rows of the matrix.
        rows: usize,
        /// Columns of the matrix.
        cols: usize,
        /// Number of waypoints.
        waypoints: usize,
    },
    /// A cost is negative or NaN.
    #[error("cost from waypoint {from} to {to} is {cost}, expected a non-negative number")]
    BadCost {
        /// Index of the source waypoint.
        from: usize,
        /// Index of the destination waypoint.
        to: usize,
        /// The offending value.
        cost: f64,
    },
    /// There is no start waypoint.
    #[error("a tour problem needs the robot's start waypoint")]
    NoStart,
    /// A waypoint name is not a PDDL identifier (a letter, then letters, digits, `-`, `_`).
    #[error("waypoint name {0:?} is not a PDDL identifier")]
    BadName(String),
    /// Two waypoints share a name.
    #[error("waypoint name {0:?} is used twice")]
    DuplicateName(String),
    /// The robot start is outside the map or in an obstacle.
    #[error("robot position ({0:.3}, {1:.3}) is outside the map or has no free cell nearby")]
    StartBlocked(f64, f64),
    /// A target is outside the map or in an obstacle.
    #[error("target {0:?} is outside the map or has no free cell nearby")]
    TargetBlocked(String),
    /// A target cannot be reached from the robot's position.
    #[error("target {0:?} cannot be reached from the robot's position")]
    TargetUnreachable(String),
    /// More targets than the exact planner accepts.
    #[error("{0} targets: the exact planner accepts at most {max}", max = super::held_karp::MAX_TARGETS)]
    TooManyTargets(usize),
    /// Some targets cannot all be visited (infinite costs in a given matrix).
    #[error("no finite-cost tour visits every target")]
    NoTour,
}
