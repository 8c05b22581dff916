//! Scenario side (environment, measured in no task): the seeded placements the scenarios
//! share. Task 1's and task 5's floor, on which a place must keep clear of the walls and
//! be reachable for the robot from its start, and the optimal tour over such places; task
//! 2's and task 5's moving obstacles, started at seeded phases of their paths; and the
//! draw of a point in a rectangle that satisfies a placement's constraints.

use nalgebra::Point2;
use planning::solvers::distances::reachable;
use planning::solvers::geometry::Segment;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;
use rand::RngExt;
use sim::{ObstacleMotion, World};

use super::walls::segments;
use crate::scenario::SetupError;

/// Cell size of the grid that checks a place's clearance from the walls, metres.
pub const CLEARANCE_RESOLUTION: f64 = 0.1;
/// Cell size of the grid on which a scenario checks reachability and plans the optimal
/// tour, metres.
pub const ROAD_RESOLUTION: f64 = 0.05;
/// Clearance from walls beyond the robot's radius on that grid, metres.
pub const ROAD_MARGIN: f64 = 0.1;
/// Draws per place before a placement gives up (never reached on the built-in worlds).
const MAX_DRAWS: usize = 10_000;
/// How many rings of cells the robot's start and the optimal tour's places are snapped
/// over to a free cell of the road grid.
const SNAP_RINGS: usize = 10;

/// A world's floor as a placement sees it: where a place keeps a clearance from every
/// wall, and where the robot can drive from its start.
#[derive(Debug)]
pub struct Floor {
    clear: OccupancyGrid,
    roads: OccupancyGrid,
    /// The cells of `roads` the robot reaches from its start, per linear index.
    reach: Vec<bool>,
    start: Point2<f64>,
}

impl Floor {
    /// The floor of `world` for places `clearance` from every wall (beyond the wall's half
    /// thickness) and a robot of `robot_radius`, starting at the world's robot start.
    pub fn new(world: &World, clearance: f64, robot_radius: f64) -> Result<Floor, SetupError> {
        let walls = segments(&world.walls);
        let grid = |resolution, inflation: f64| {
            OccupancyGrid::from_geometry(
                Point2::origin(),
                Point2::new(world.width, world.height),
                resolution,
                &walls,
                &[],
                inflation + world.wall_thickness / 2.0,
            )
        };
        let clear = grid(CLEARANCE_RESOLUTION, clearance)?;
        let roads = grid(ROAD_RESOLUTION, robot_radius + ROAD_MARGIN)?;
        let start = world.robot_start.position;
        let start_cell = roads
            .cell_of(&start)
            .and_then(|c| roads.nearest_free(c, SNAP_RINGS))
            .ok_or(SetupError::Placement)?;
        let reach = reachable(&roads, start_cell);
        Ok(Floor {
            clear,
            roads,
            reach,
            start,
        })
    }

    /// Whether `p` keeps the clearance from every wall and the robot can reach it.
    pub fn fits(&self, p: &Point2<f64>) -> bool {
        self.clear.cell_of(p).is_some_and(|c| self.clear.is_free(c))
            && self
                .roads
                .cell_of(p)
                .is_some_and(|c| self.reach[self.roads.index(c)])
    }

    /// The length of the optimal open tour from the robot's start over `places` on the road
    /// grid, metres.
    pub fn optimal_tour(&self, places: &[Waypoint]) -> Result<f64, SetupError> {
        let problem = generate_problem(&self.roads, self.start, places, SNAP_RINGS)?;
        Ok(plan_tour(&problem)?.cost)
    }
}

/// The first of at most [`MAX_DRAWS`] points drawn uniformly in the rectangle from `min` to
/// `max` that satisfies `fits`.
pub fn draw(
    rng: &mut impl RngExt,
    min: Point2<f64>,
    max: Point2<f64>,
    fits: impl FnMut(&Point2<f64>) -> bool,
) -> Result<Point2<f64>, SetupError> {
    (0..MAX_DRAWS)
        .map(|_| {
            Point2::new(
                rng.random_range(min.x..max.x),
                rng.random_range(min.y..max.y),
            )
        })
        .find(fits)
        .ok_or(SetupError::Placement)
}

/// Starts every moving obstacle of `world` at a phase of its path drawn from `rng`, in the
/// world's order.
pub fn seed_obstacle_phases(world: &mut World, rng: &mut impl RngExt) -> Result<(), SetupError> {
    let names: Vec<String> = world.obstacles.iter().map(|o| o.name.clone()).collect();
    for name in &names {
        world.set_obstacle_phase(name, rng.random_range(0.0..1.0))?;
    }
    Ok(())
}

/// The segments of every closed path the obstacles of `world` patrol.
pub fn obstacle_paths(world: &World) -> Vec<Segment> {
    world
        .obstacles
        .iter()
        .filter_map(|o| match &o.motion {
            ObstacleMotion::Patrol(points) => Some(points),
            ObstacleMotion::Bounce { .. } => None,
        })
        .flat_map(|points| {
            (0..points.len()).map(|i| Segment::new(points[i], points[(i + 1) % points.len()]))
        })
        .collect()
}
