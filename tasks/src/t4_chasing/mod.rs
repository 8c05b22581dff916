//! Task 4, target chasing (the online probabilistic paradigm): the scenario. World `t4`, the
//! office floor with the simulator's evasive target (it flees when it sees the robot within
//! its sight range, otherwise wanders; its parameters are exported with the model
//! parameters). The robot knows the map, never where the target is; it must catch it.
//!
//! - Seeded variation, from the scenario's own random stream ([`sim::streams::SCENARIO`]):
//!   the target's start, a point anywhere on the floor that keeps [`CLEARANCE`] from every
//!   wall and that cannot be seen from the robot's start (a wall stands between them).
//! - Knowledge: the walls, areas and passages, and the model parameters (the target's
//!   policy among them); never the target's position.
//! - Success: the robot's true centre comes within the target's catch distance
//!   (`target.catch_distance` of the parameters, centre to centre) and the implementation
//!   claims it is done, with no collision, within [`TIME_LIMIT`]. A claim without a catch
//!   fails.
//! - Metrics: the time the target was first in the laser's sight (line of sight within its
//!   range, ground truth), the time of the catch, and the driven path length.
//!
//! The implementations share `domain.rs`, the chase POMDP on a grid abstraction of the map
//! with a particle belief, planned online by DESPOT.

pub mod classical_bt;
pub mod domain;
pub mod driver;
pub mod greedy;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use planning::solvers::grid::OccupancyGrid;
use rand::RngExt;
use serde_json::json;
use sim::{Sim, SimConfig, World, streams};

use crate::interface::Claim;
use crate::scenario::{Judgement, Scenario, SetupError};

/// Least distance of the target's start from any wall (beyond the wall's half thickness),
/// metres: the clearance the target keeps ahead of itself when it moves.
pub const CLEARANCE: f64 = 0.6;
/// The episode's time limit, simulated seconds: several times the longest catch of the
/// pilots of the chase (the comparison driver on seeds 0..50; their figures are in
/// `docs/results.md`, issues 17 and 30).
pub const TIME_LIMIT: f64 = 300.0;
/// Cell size of the grid that checks the target's clearance, metres.
const CLEARANCE_RESOLUTION: f64 = 0.1;
/// Draws before the placement gives up (never reached on the built-in world).
const MAX_DRAWS: usize = 10_000;

/// The task-4 episode of one seed: the world with the target's seeded start, and what the
/// scenario observes for the judgement.
#[derive(Debug)]
pub struct Chasing {
    world: World,
    seed: u64,
    start: Point2<f64>,
    catch_distance: f64,
    laser_range: f64,
    first_sight: Option<f64>,
    caught: Option<f64>,
    path_length: f64,
    last: Option<Point2<f64>>,
}

impl Chasing {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Chasing, SetupError> {
        let mut world = World::builtin("t4")?;
        let walls = crate::common::walls::segments(&world.walls);
        let clear = OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(world.width, world.height),
            CLEARANCE_RESOLUTION,
            &walls,
            &[],
            CLEARANCE + world.wall_thickness / 2.0,
        )?;
        let config = SimConfig::with_seed(seed);
        let robot = world.robot_start.position;
        let sight = Sim::new(world.clone(), config.clone())?;
        let mut rng = streams::stream(seed, streams::SCENARIO);
        let start = (0..MAX_DRAWS)
            .map(|_| {
                Point2::new(
                    rng.random_range(0.0..world.width),
                    rng.random_range(0.0..world.height),
                )
            })
            .find(|p| {
                clear.cell_of(p).is_some_and(|c| clear.is_free(c))
                    && !sight.line_of_sight(robot, *p)
            })
            .ok_or(SetupError::Placement)?;
        world.set_target_start(start)?;
        Ok(Chasing {
            world,
            seed,
            start,
            catch_distance: config.params.target.catch_distance,
            laser_range: config.params.laser.range_max,
            first_sight: None,
            caught: None,
            path_length: 0.0,
            last: None,
        })
    }

    /// Where the seed put the target's start (ground truth, for tests and plots).
    pub fn target_start(&self) -> Point2<f64> {
        self.start
    }
}

impl Scenario for Chasing {
    fn world(&self) -> &World {
        &self.world
    }

    fn seed(&self) -> u64 {
        self.seed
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
        let Some(target) = sim.target_position() else {
            return;
        };
        let d = nalgebra::distance(&p, &target);
        if self.first_sight.is_none() && d <= self.laser_range && sim.line_of_sight(p, target) {
            self.first_sight = Some(sim.time());
        }
        if self.caught.is_none() && d <= self.catch_distance {
            self.caught = Some(sim.time());
        }
    }

    fn judge(&self, claim: Option<&Claim>) -> Judgement {
        let reason = match claim {
            None | Some(Claim::Done) => self
                .caught
                .is_none()
                .then(|| "the target was not caught".to_owned()),
            Some(other) => Some(format!("claimed {other:?} instead of being done")),
        };
        Judgement {
            reason,
            metrics: json!({
                "target_start": [self.start.x, self.start.y],
                "time_to_first_sight": self.first_sight,
                "time_to_catch": self.caught,
                "path_length": self.path_length,
            }),
        }
    }
}
