//! Task 1's models, shared by its three implementations: the targets as tour waypoints and
//! the generated PDDL problem's name; the tour problem, its PDDL and the decisions the three
//! record are the tour's that task 5 shares (`common::tour`).

use planning::solvers::tour::problem::{TourProblem, Waypoint};
use sim::KnownMap;

use crate::common::tour;

/// The name of the generated PDDL problem.
pub const PROBLEM_NAME: &str = "t1_navigation";
/// The kind of the map's objects the robot must visit.
pub const TARGET_KIND: &str = "target";

/// The map's targets as named waypoints, in the map's order.
pub fn targets(map: &KnownMap) -> Vec<Waypoint> {
    tour::waypoints(map, TARGET_KIND)
}

/// The problem as a PDDL problem file (the domain is `planning`'s `goto_waypoint` domain).
pub fn pddl_problem(problem: &TourProblem) -> String {
    tour::pddl_problem(problem, PROBLEM_NAME)
}
