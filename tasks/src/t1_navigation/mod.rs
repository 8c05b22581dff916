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
//!   its radius and `common::placement::ROAD_MARGIN`).
//! - Knowledge: the whole map with the targets' positions.
//! - Success: every target visited (the robot's true position within [`TOLERANCE`] of it)
//!   in the order the implementation claims, no collision, within [`TIME_LIMIT`]. The tour
//!   is open: it starts at the robot and ends at the last target.
//! - Metrics: the claimed visit order, the driven path length and the optimal open tour's
//!   length, both from ground truth (the tour over the true start and the true targets on
//!   the scenario's own grid of `common::placement::ROAD_RESOLUTION`).

pub mod classical_bt;
pub mod domain;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use planning::solvers::tour::problem::Waypoint;
use serde_json::json;
use sim::{Sim, SimConfig, World, WorldObject, streams};

use crate::common::placement::{Floor, draw};
use crate::common::visits::Visits;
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

/// The task-1 episode of one seed: the world with its placed targets, what the robot
/// knows, and the record of visits for the judgement.
#[derive(Debug)]
pub struct Navigation {
    world: World,
    seed: u64,
    optimal_tour: f64,
    /// The visits to the targets (in [`TARGETS`] order).
    visits: Visits,
    path_length: f64,
    last: Option<Point2<f64>>,
}

impl Navigation {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Navigation, SetupError> {
        let mut world = World::builtin("t1")?;
        let radius = SimConfig::with_seed(seed).params.robot.radius;
        let floor = Floor::new(&world, CLEARANCE, radius)?;
        let start = world.robot_start.position;
        let mut rng = streams::stream(seed, streams::SCENARIO);
        let mut placed: Vec<Point2<f64>> = Vec::new();
        let corner = Point2::new(world.width, world.height);
        for name in TARGETS {
            let position = draw(&mut rng, Point2::origin(), corner, |p| {
                floor.fits(p)
                    && std::iter::once(&start)
                        .chain(&placed)
                        .all(|q| nalgebra::distance(p, q) >= SEPARATION)
            })?;
            world.place_object(name, "target", position)?;
            placed.push(position);
        }
        let targets: Vec<Waypoint> = TARGETS
            .iter()
            .zip(&placed)
            .map(|(name, p)| Waypoint::new(*name, *p))
            .collect();
        let optimal_tour = floor.optimal_tour(&targets)?;
        Ok(Navigation {
            world,
            seed,
            optimal_tour,
            visits: Visits::new(TARGETS.map(str::to_owned).to_vec(), placed, TOLERANCE),
            path_length: 0.0,
            last: None,
        })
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
        self.visits.observe(sim.time(), &p);
    }

    fn judge(&self, claim: Option<&Claim>) -> Judgement {
        let order = match claim {
            Some(Claim::VisitOrder(order)) => order.clone(),
            _ => Vec::new(),
        };
        let reason = self.visits.judge(claim);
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
