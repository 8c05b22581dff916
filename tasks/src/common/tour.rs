//! The deliberative layer tasks 1 and 5 share: named waypoints of the known map as tour
//! waypoints, the tour problem generated on the known map's grid and written as PDDL, as
//! ROSPlan's problem interface does, and the decisions of a planned tour and its goals.

use nalgebra::Point2;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::error::TourError;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::pddl;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::KnownMap;

use super::grid::SNAP_RINGS;
use crate::interface::Decision;

/// The map's objects of `kind` as named waypoints, in the map's order.
pub fn waypoints(map: &KnownMap, kind: &str) -> Vec<Waypoint> {
    map.objects
        .iter()
        .filter(|o| o.kind == kind)
        .map(|o| Waypoint::new(o.name.clone(), o.position))
        .collect()
}

/// The tour problem of a robot at `robot` that must visit `waypoints`: grid path lengths
/// between the robot and every waypoint.
pub fn problem(
    grid: &OccupancyGrid,
    robot: Point2<f64>,
    waypoints: &[Waypoint],
) -> Result<TourProblem, TourError> {
    generate_problem(grid, robot, waypoints, SNAP_RINGS)
}

/// The problem as the PDDL problem file `name` (the domain is `planning`'s `goto_waypoint`
/// domain).
pub fn pddl_problem(problem: &TourProblem, name: &str) -> String {
    pddl::problem(problem, name)
}

/// The decision of a planned tour of `size` waypoints.
pub fn tour_planned(size: usize) -> Decision {
    Decision::Plan {
        planner: "tour".to_owned(),
        size,
    }
}

/// The decision to drive to the waypoint `name` (the tour's `goto` operator).
pub fn goto(name: &str) -> Decision {
    Decision::Dispatch {
        operator: "goto".to_owned(),
        args: json!({ "target": name }),
    }
}
