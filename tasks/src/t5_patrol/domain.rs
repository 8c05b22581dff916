//! Task 5's models, shared by its three implementations: the two layers of the hybrid
//! paradigm, each taken from the task that has it, and the decisions the three record.
//!
//! - The deliberative layer is task 1's tour (`common::tour`): the tour problem generated
//!   once from the known map, the waypoints and the robot's pose estimate, planned once by
//!   Held-Karp into the visit order of least movement cost, and executed one `goto` per
//!   waypoint, each planning a grid path from where the robot stands ([`path_to`]) and
//!   following it by pure pursuit (`common::pursuit`). The grid keeps task 2's wider
//!   clearance (`common::grid::crowded`): obstacles push the robot towards walls.
//! - The reactive layer is task 2's evasion (`common::hazard`): an object the map does not
//!   explain within the trigger distance, from any side, or a blind laser, interrupts the
//!   navigation, and the robot evades it until it is beyond the release distance.
//! - After an evasion the tour resumes at the interrupted waypoint (the order stays): its
//!   `goto` starts again, and its path is planned again from the robot's new place.
//!
//! The decision trace: the tour planned (`common::tour::tour_planned`), every start of a
//! `goto` (`common::tour::goto`, again after each evasion), and every evasion's start and
//! end ([`evasion_started`], [`evasion_ended`]).

use nalgebra::Point2;
use planning::skills::path_following::{PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use sim::KnownMap;

use crate::common::grid::SNAP_RINGS;
use crate::common::hazard::EVADE;
use crate::common::tour;
use crate::interface::Decision;

/// The kind of the map's objects the robot must visit.
pub const WAYPOINT_KIND: &str = "waypoint";
/// The name of the generated PDDL problem.
pub const PROBLEM_NAME: &str = "t5_patrol";

/// The map's waypoints, in the map's order.
pub fn waypoints(map: &KnownMap) -> Vec<Waypoint> {
    tour::waypoints(map, WAYPOINT_KIND)
}

/// The problem as a PDDL problem file (the domain is `planning`'s `goto_waypoint` domain).
pub fn pddl_problem(problem: &TourProblem) -> String {
    tour::pddl_problem(problem, PROBLEM_NAME)
}

/// The path from `here` to `waypoint` on `grid`, ready to follow with `pursuit`, or why
/// there is none.
pub fn path_to(
    grid: &OccupancyGrid,
    here: Point2<f64>,
    waypoint: &Waypoint,
    pursuit: PursuitParams,
) -> Result<PathFollower, String> {
    plan_path(grid, here, waypoint.position, SNAP_RINGS)
        .map_err(|e| e.to_string())
        .and_then(|path| PathFollower::new(path, pursuit).map_err(|e| e.to_string()))
        .map_err(|reason| format!("no path to {}: {reason}", waypoint.name))
}

/// The decision that an evasion starts (the reactive rule takes over the robot).
pub fn evasion_started() -> Decision {
    Decision::Rule {
        rule: EVADE.to_owned(),
        fired: true,
    }
}

/// The decision that an evasion ends (the rule releases the robot to the tour).
pub fn evasion_ended() -> Decision {
    Decision::Rule {
        rule: EVADE.to_owned(),
        fired: false,
    }
}
