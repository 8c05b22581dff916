//! Task 1, target navigation (the hierarchical paradigm): the scenario. World `t1`, a
//! static office floor the robot knows completely, with five targets the seed places; the
//! robot must visit them all. The implementations generate the tour problem from the
//! sensed map and targets, plan the visit order of least movement cost, plan grid paths
//! and follow them.
//!
//! - Seeded placement: the five targets (`target_a` .. `target_e`) are drawn from the
//!   scenario's own random stream ([`sim::streams::SCENARIO`]) at positions that keep
//!   [`CLEARANCE`] from every wall, lie [`SEPARATION`] apart from each other and from the
//!   robot's start, and are reachable from the start for the robot (on a grid inflated by
//!   its radius and [`ROAD_MARGIN`]).
//! - Knowledge: the whole map with the targets' positions.
//! - Success: every target visited (the robot's true position within [`TOLERANCE`] of it)
//!   in the order the implementation claims, no collision, within [`TIME_LIMIT`]. The tour
//!   is open: it starts at the robot and ends at the last target.
//! - Metrics: the claimed visit order, the driven path length and the optimal open tour's
//!   length, both from ground truth (the tour over the true start and the true targets on
//!   the scenario's own grid of [`ROAD_RESOLUTION`]).

pub mod classical_bt;
pub mod domain;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use planning::solvers::distances::distance_field;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;
use rand::RngExt;
use serde_json::json;
use sim::{Sim, SimConfig, World, WorldObject, streams};

use crate::interface::Claim;
use crate::scenario::{Judgement, Scenario, SetupError};

/// The targets' names, in the order they are drawn.
pub const TARGETS: [&str; 5] = ["target_a", "target_b", "target_c", "target_d", "target_e"];
/// A target counts as visited when the robot's true centre comes this close, metres.
pub const TOLERANCE: f64 = 0.35;
/// Least distance of a target from any wall (beyond the wall's half thickness), metres.
pub const CLEARANCE: f64 = 0.6;
/// Least distance between two targets, and between a target and the robot's start, metres.
pub const SEPARATION: f64 = 1.5;
/// The episode's time limit, simulated seconds. The longest tour over seeds 0..200 is
/// about 75 m, driven in about 200 s.
pub const TIME_LIMIT: f64 = 600.0;
/// Cell size of the grid that checks the targets' clearance, metres.
const CLEARANCE_RESOLUTION: f64 = 0.1;
/// Cell size of the grid on which the scenario checks reachability and plans the optimal
/// tour, metres.
pub const ROAD_RESOLUTION: f64 = 0.05;
/// Clearance from walls beyond the robot's radius on that grid, metres.
pub const ROAD_MARGIN: f64 = 0.1;
/// Draws per target before the placement gives up (never reached on the built-in world).
const MAX_DRAWS: usize = 10_000;

/// The task-1 episode of one seed: the world with its placed targets, what the robot
/// knows, and the record of visits for the judgement.
#[derive(Debug)]
pub struct Navigation {
    world: World,
    seed: u64,
    optimal_tour: f64,
    /// For each target (in [`TARGETS`] order), the times the robot came within tolerance
    /// after having been outside it.
    visits: Vec<Vec<f64>>,
    inside: Vec<bool>,
    path_length: f64,
    last: Option<Point2<f64>>,
}

impl Navigation {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Navigation, SetupError> {
        let mut world = World::builtin("t1")?;
        let walls = crate::common::walls::segments(&world.walls);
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
        let clear = grid(CLEARANCE_RESOLUTION, CLEARANCE)?;
        let radius = SimConfig::with_seed(seed).params.robot.radius;
        let roads = grid(ROAD_RESOLUTION, radius + ROAD_MARGIN)?;
        let start = world.robot_start.position;
        let start_cell = roads
            .cell_of(&start)
            .and_then(|c| roads.nearest_free(c, 10))
            .ok_or(SetupError::Placement)?;
        let reach = distance_field(&roads, start_cell);
        let mut rng = streams::stream(seed, streams::SCENARIO);
        let mut placed: Vec<Point2<f64>> = Vec::new();
        for name in TARGETS {
            let position = (0..MAX_DRAWS)
                .map(|_| {
                    Point2::new(
                        rng.random_range(0.0..world.width),
                        rng.random_range(0.0..world.height),
                    )
                })
                .find(|p| {
                    clear.cell_of(p).is_some_and(|c| clear.is_free(c))
                        && roads
                            .cell_of(p)
                            .is_some_and(|c| reach.distance(c).is_finite())
                        && std::iter::once(&start)
                            .chain(&placed)
                            .all(|q| nalgebra::distance(p, q) >= SEPARATION)
                })
                .ok_or(SetupError::Placement)?;
            world.place_object(name, "target", position)?;
            placed.push(position);
        }
        let targets: Vec<Waypoint> = TARGETS
            .iter()
            .zip(&placed)
            .map(|(name, p)| Waypoint::new(*name, *p))
            .collect();
        let optimal_tour = plan_tour(&generate_problem(&roads, start, &targets, 10)?)?.cost;
        Ok(Navigation {
            world,
            seed,
            optimal_tour,
            visits: vec![Vec::new(); TARGETS.len()],
            inside: vec![false; TARGETS.len()],
            path_length: 0.0,
            last: None,
        })
    }

    fn target(&self, name: &str) -> Option<usize> {
        TARGETS.iter().position(|t| *t == name)
    }

    /// Why the claimed order is not what the robot drove, if it is not: every target must
    /// be claimed once, and each must have been visited after the one claimed before it.
    fn check_order(&self, order: &[String]) -> Option<String> {
        let mut sorted: Vec<&str> = order.iter().map(String::as_str).collect();
        sorted.sort_unstable();
        if sorted != TARGETS {
            return Some(format!(
                "the claimed order {order:?} is not a tour of all targets"
            ));
        }
        let mut since = 0.0;
        for name in order {
            let i = self.target(name)?;
            match self.visits[i].iter().find(|&&t| t >= since) {
                Some(&t) => since = t,
                None => {
                    return Some(format!(
                        "{name} was not visited where the claimed order has it"
                    ));
                }
            }
        }
        None
    }
}

impl Scenario for Navigation {
    fn world(&self) -> &World {
        &self.world
    }

    fn seed(&self) -> u64 {
        self.seed
    }

    fn reveals(&self, object: &WorldObject) -> bool {
        object.kind == "target"
    }

    fn time_limit(&self) -> f64 {
        TIME_LIMIT
    }

    fn observe(&mut self, sim: &Sim) {
        let p = sim.true_pose().position;
        if let Some(last) = self.last {
            self.path_length += nalgebra::distance(&last, &p);
        }
        self.last = Some(p);
        for (i, name) in TARGETS.iter().enumerate() {
            let near = self
                .world
                .object(name)
                .is_some_and(|o| nalgebra::distance(&o.position, &p) <= TOLERANCE);
            if near && !self.inside[i] {
                self.visits[i].push(sim.time());
            }
            self.inside[i] = near;
        }
    }

    fn judge(&self, claim: Option<&Claim>) -> Judgement {
        let order = match claim {
            Some(Claim::VisitOrder(order)) => order.clone(),
            _ => Vec::new(),
        };
        let unvisited: Vec<&str> = TARGETS
            .iter()
            .zip(&self.visits)
            .filter(|(_, v)| v.is_empty())
            .map(|(name, _)| *name)
            .collect();
        let reason = match claim {
            None => None,
            Some(Claim::VisitOrder(order)) => self.check_order(order),
            Some(other) => Some(format!("claimed {other:?} instead of a visit order")),
        }
        .or_else(|| {
            (!unvisited.is_empty()).then(|| format!("not visited: {}", unvisited.join(", ")))
        });
        Judgement {
            reason,
            metrics: json!({
                "visit_order": order,
                "path_length": self.path_length,
                "optimal_tour_length": self.optimal_tour,
            }),
        }
    }
}
