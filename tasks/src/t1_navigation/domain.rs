//! Task 1's models, shared by its three implementations: the known map as an occupancy
//! grid, the targets as tour waypoints, how the tour problem is generated (and written as
//! PDDL, as ROSPlan's problem interface does), and the path-following parameters.

use nalgebra::Point2;
use planning::skills::command::SpeedLimits;
use planning::skills::path_following::PursuitParams;
use planning::solvers::geometry::Segment;
use planning::solvers::grid::{GridError, OccupancyGrid};
use planning::solvers::tour::error::TourError;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::pddl;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use sim::{KnownMap, ModelParams};

/// Cell size of the planning grid, metres.
pub const RESOLUTION: f64 = 0.05;
/// Clearance kept from walls beyond the robot's radius and half the wall thickness, metres.
pub const MARGIN: f64 = 0.1;
/// How many rings of cells a point in an inflated cell is snapped over to a free one.
pub const SNAP_RINGS: usize = 6;
/// The name of the generated PDDL problem.
pub const PROBLEM_NAME: &str = "t1_navigation";

/// The known map's walls rasterized and inflated for a robot of `robot_radius`.
pub fn grid(map: &KnownMap, robot_radius: f64) -> Result<OccupancyGrid, GridError> {
    let walls: Vec<Segment> = map.walls.iter().map(|w| Segment::new(w.a, w.b)).collect();
    OccupancyGrid::from_geometry(
        Point2::origin(),
        Point2::new(map.width, map.height),
        RESOLUTION,
        &walls,
        &[],
        robot_radius + map.wall_thickness / 2.0 + MARGIN,
    )
}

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

/// Pure-pursuit parameters within the robot's exported speed limits.
pub fn pursuit(params: &ModelParams) -> PursuitParams {
    PursuitParams {
        limits: SpeedLimits {
            max_linear: params.robot.max_speed,
            max_angular: params.robot.max_turn_rate,
        },
        ..PursuitParams::default()
    }
}
