//! Task 2, target searching (the reactive paradigm): the scenario. World `t2`, the office
//! floor with four moving obstacles (two walkers on their corridor lanes, one loop in each
//! of two rooms) and one target the robot does not know; the robot must find it with its
//! camera and reach it without touching anything.
//!
//! - Seeded variation, from the scenario's own random stream ([`sim::streams::SCENARIO`]):
//!   every obstacle's starting phase along its closed path, and the target's position: a
//!   room drawn uniformly, then a point in it that keeps [`CLEARANCE`] from every wall and
//!   [`PATH_CLEARANCE`] from every obstacle's path and that cannot be seen from the robot's
//!   start (a wall stands between them).
//! - Knowledge: the walls, areas and passages; never the target or the obstacles.
//! - Success: the robot's true centre comes within [`REACH_DISTANCE`] of the target, with
//!   no collision (any contact with a wall or an obstacle, whoever moved), within
//!   [`TIME_LIMIT`].
//! - Metrics: the time of the first sighting (the target first lies within the camera's
//!   field of view and range with no wall between, ground truth: the detector's own
//!   reports include false positives labelled as the target), the time of reaching it,
//!   and the closest approach to any moving obstacle (the least gap between the robot's
//!   disc and an obstacle's, ground truth).
//!
//! The world lets a robot that reacts in time avoid every obstacle (see `worlds/t2.toml`).
//! Its pilot (`tests/tests/t2_searching.rs`: flee along the free corridor away from any
//! laser return nearer than 0.8 m, wherever it is; approach the target when the camera
//! recognizes it; otherwise a seeded wander, all from `planning::skills`) drove this
//! scenario on seeds 0..50 for 600 s each with no collision: the world forces none. The
//! same pilot reached the target on none of those seeds, though: reacting at 0.8 m to
//! every return it does not pass the 1.2 m doors, and reacting at 0.5 m it meets 53
//! collision events on 30 seeds. The implementations react only to returns the known map
//! does not explain (so door jambs never alarm them), evade moving obstacles without
//! stopping, and search by driving through the doors to the places the camera has not yet
//! seen; the doors stay 1.2 m wide.
//!
//! [`TIME_LIMIT`] comes from a pilot of the classical-bt implementation on seeds 0..150
//! (`harness run --task t2 --approach classical-bt --seed N` for each seed): all 150
//! episodes reached the target with no collision, the longest after 333 s simulated, the
//! median after 78 s, nine in ten within 188 s. The limit of 600 s is 1.8 times the longest,
//! so it does not decide an episode's outcome (the figures of all three implementations are
//! in `docs/results.md`, issue 15).
//!
//! The three implementations share `domain.rs`: evade (an unexplained object within 0.8 m
//! from any side, or a blind laser), approach (the target confirmed by the camera), search
//! (the seeded covering wander), in that order of priority.

pub mod classical_bt;
pub mod domain;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use planning::solvers::grid::OccupancyGrid;
use rand::RngExt;
use serde_json::json;
use sim::{Sim, SimConfig, World, normalize_angle, streams};

use crate::common::placement::{CLEARANCE_RESOLUTION, draw, obstacle_paths, seed_obstacle_phases};
use crate::interface::Claim;
use crate::scenario::{Judgement, Scenario, SetupError};

/// The target's name and kind (the label the camera's detector reports).
pub const TARGET: &str = "target";
/// The target counts as reached when the robot's true centre comes this close, metres.
pub const REACH_DISTANCE: f64 = 0.6;
/// Least distance of the target from any wall (beyond the wall's half thickness), metres.
pub const CLEARANCE: f64 = 0.6;
/// Least distance of the target from any obstacle's path, metres: an obstacle passing
/// the target leaves the robot room to stand at the reach distance.
pub const PATH_CLEARANCE: f64 = 1.2;
/// The episode's time limit, simulated seconds (from a pilot, see the module's docs).
pub const TIME_LIMIT: f64 = 600.0;

/// The task-2 episode of one seed: the world with its seeded obstacle phases and target,
/// and what the scenario observes for the metrics.
#[derive(Debug)]
pub struct Searching {
    world: World,
    seed: u64,
    target: Point2<f64>,
    robot_radius: f64,
    first_sighting: Option<f64>,
    reached: Option<f64>,
    closest_approach: f64,
}

impl Searching {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Searching, SetupError> {
        let mut world = World::builtin("t2")?;
        let mut rng = streams::stream(seed, streams::SCENARIO);
        seed_obstacle_phases(&mut world, &mut rng)?;
        let walls = crate::common::walls::segments(&world.walls);
        let clear = OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(world.width, world.height),
            CLEARANCE_RESOLUTION,
            &walls,
            &[],
            CLEARANCE + world.wall_thickness / 2.0,
        )?;
        let paths = obstacle_paths(&world);
        let rooms: Vec<_> = world
            .areas
            .iter()
            .filter(|a| a.kind == "room")
            .cloned()
            .collect();
        let config = SimConfig::with_seed(seed);
        let robot_radius = config.params.robot.radius;
        let start = world.robot_start.position;
        let sight = Sim::new(world.clone(), config)?;
        let room = &rooms[rng.random_range(0..rooms.len())];
        let target = draw(&mut rng, room.min, room.max, |p| {
            clear.cell_of(p).is_some_and(|c| clear.is_free(c))
                && paths.iter().all(|s| s.distance_to(p) >= PATH_CLEARANCE)
                && !sight.line_of_sight(start, *p)
        })?;
        world.place_object(TARGET, TARGET, target)?;
        Ok(Searching {
            world,
            seed,
            target,
            robot_radius,
            first_sighting: None,
            reached: None,
            closest_approach: f64::INFINITY,
        })
    }

    /// Where the seed put the target (ground truth, for tests and plots).
    pub fn target(&self) -> Point2<f64> {
        self.target
    }

    /// Whether the target lies in the camera's field of view and range, with no wall
    /// between (ground truth).
    fn in_view(&self, sim: &Sim) -> bool {
        let pose = sim.true_pose();
        let to = self.target - pose.position;
        let camera = &sim.params().camera;
        to.norm() <= camera.range
            && normalize_angle(to.y.atan2(to.x) - pose.heading).abs() <= camera.field_of_view / 2.0
            && sim.line_of_sight(pose.position, self.target)
    }

    /// The name of the room holding the target.
    pub fn target_room(&self) -> Option<&str> {
        self.world.area_at(&self.target).map(|a| a.name.as_str())
    }
}

impl Scenario for Searching {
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
        if self.first_sighting.is_none() && self.in_view(sim) {
            self.first_sighting = Some(sim.time());
        }
        if self.reached.is_none() && nalgebra::distance(&p, &self.target) <= REACH_DISTANCE {
            self.reached = Some(sim.time());
        }
        for (o, spec) in sim.obstacle_positions().iter().zip(&self.world.obstacles) {
            let gap = nalgebra::distance(&p, o) - spec.radius - self.robot_radius;
            self.closest_approach = self.closest_approach.min(gap);
        }
    }

    fn judge(&self, claim: Option<&Claim>) -> Judgement {
        let reason = match claim {
            None | Some(Claim::Done) => self
                .reached
                .is_none()
                .then(|| "the target was not reached".to_owned()),
            Some(other) => Some(format!("claimed {other:?} instead of being done")),
        };
        Judgement {
            reason,
            metrics: json!({
                "target_room": self.target_room(),
                "time_to_first_sighting": self.first_sighting,
                "time_to_reach": self.reached,
                "closest_approach": self.closest_approach,
            }),
        }
    }
}
