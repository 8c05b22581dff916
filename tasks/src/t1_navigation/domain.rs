//! Task 1's models, shared by its three implementations: the targets as tour waypoints,
//! how the tour problem is generated on the known map's grid (`common::grid`) and written as
//! PDDL, as ROSPlan's problem interface does, and the decisions the three record.

use nalgebra::Point2;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::error::TourError;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::pddl;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::KnownMap;

use crate::common::grid::SNAP_RINGS;
use crate::interface::Decision;

/// The name of the generated PDDL problem.
pub const PROBLEM_NAME: &str = "t1_navigation";

/// The map's targets as named waypoints, in the map's order.
pub fn targets(map: &KnownMap) -> Vec<Waypoint> {
    map.objects
        .iter()
        .filter(|o| o.kind == "target")
        .map(|o| Waypoint::new(o.name.clone(), o.position))
        .collect()
}

/// The tour problem of a robot at `robot` that must visit `targets`: grid path lengths
/// between the robot and every target.
pub fn problem(
    grid: &OccupancyGrid,
    robot: Point2<f64>,
    targets: &[Waypoint],
) -> Result<TourProblem, TourError> {
    generate_problem(grid, robot, targets, SNAP_RINGS)
}

/// The problem as a PDDL problem file (the domain is `planning`'s `goto_waypoint` domain).
pub fn pddl_problem(problem: &TourProblem) -> String {
    pddl::problem(problem, PROBLEM_NAME)
}

/// The decision of a planned tour of `size` targets.
pub fn tour_planned(size: usize) -> Decision {
    Decision::Plan {
        planner: "tour".to_owned(),
        size,
    }
}

/// The decision to drive to the target `name` (the tour's `goto` operator).
pub fn goto(name: &str) -> Decision {
    Decision::Dispatch {
        operator: "goto".to_owned(),
        args: json!({ "target": name }),
    }
}
