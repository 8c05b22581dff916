//! Task 5, patrol with interruptions (the hybrid paradigm): the scenario. World `t2`, the
//! office floor with its four moving obstacles (two walkers on their corridor lanes, one
//! loop in each of two rooms), and four to six waypoints the robot knows, each in another
//! area of the floor; the robot must visit them all, in the order of the optimal tour it
//! plans once from the known map, and evade the obstacles it meets on the way.
//!
//! - Seeded variation, from the scenario's own random stream ([`sim::streams::SCENARIO`]):
//!   every obstacle's starting phase along its closed path (as in task 2), the number of
//!   waypoints (four to six), the areas that hold them (as many of the floor's six areas,
//!   its five rooms and the corridor, drawn without repetition), and in each area a point
//!   that keeps [`CLEARANCE`] from every wall and [`PATH_CLEARANCE`] from every obstacle's
//!   path, lies [`SEPARATION`] from the robot's start and the other waypoints, and is
//!   reachable from the start for the robot (as task 1 places its targets).
//! - Knowledge: the walls, areas and passages, and the waypoints; never the obstacles.
//! - Success: every waypoint visited (the robot's true centre within task 1's
//!   [`TOLERANCE`] of it) in the order the implementation claims, no collision (any
//!   contact with a wall or an obstacle, whoever moved), within [`TIME_LIMIT`].
//! - Metrics: the claimed visit order, the driven path length, the optimal open tour's
//!   length over the true start and waypoints (on the scenario's own grid, as in task 1),
//!   and the closest approach to any moving obstacle (as in task 2).
//!
//! The three implementations share `domain.rs`: the tour of task 1 (problem generation on
//! the known map, Held-Karp, one `goto` per waypoint driving a grid path by pure pursuit)
//! as the deliberative layer, planned once, and task 2's evasion (an unexplained object
//! within 0.8 m from any side, or a blind laser) as the reactive layer, which interrupts
//! the navigation; after an evasion the tour resumes at the interrupted waypoint, whose
//! path is planned again from where the robot stands.
//!
//! [`TIME_LIMIT`] comes from a pilot of the three implementations on seeds 0..50
//! (docs/results.md, issue 29, "t5"): the longest episode took 188 s simulated, the median
//! 132 s; the limit of 400 s is about twice the longest, so it does not decide an episode's
//! outcome.

pub mod classical_bt;
pub mod domain;
pub mod structural_bt;
pub mod topic_service;

use nalgebra::Point2;
use planning::solvers::geometry::Segment;
use planning::solvers::tour::problem::Waypoint;
use rand::RngExt;
use serde_json::json;
use sim::{Sim, SimConfig, World, WorldObject, streams};

use crate::common::placement::{Floor, draw, obstacle_paths, seed_obstacle_phases};
use crate::common::visits::Visits;
use crate::interface::Claim;
use crate::scenario::{Judgement, Scenario, SetupError};

pub use crate::t1_navigation::TOLERANCE;

/// The waypoints' names, in the order they are drawn (the first four to six of them).
pub const WAYPOINTS: [&str; 6] = [
    "waypoint_a",
    "waypoint_b",
    "waypoint_c",
    "waypoint_d",
    "waypoint_e",
    "waypoint_f",
];
/// The fewest and the most waypoints an episode has.
pub const WAYPOINT_COUNT: std::ops::RangeInclusive<usize> = 4..=6;
/// Least distance of a waypoint from any wall (beyond the wall's half thickness), metres.
pub const CLEARANCE: f64 = 0.6;
/// Least distance of a waypoint from any obstacle's path, metres: on the corridor's centre
/// line, between the walkers' lanes, or off the room loops.
pub const PATH_CLEARANCE: f64 = 1.0;
/// Least distance between two waypoints, and between a waypoint and the robot's start,
/// metres.
pub const SEPARATION: f64 = 1.5;
/// The episode's time limit, simulated seconds (from a pilot, see the module's docs).
pub const TIME_LIMIT: f64 = 400.0;

/// The task-5 episode of one seed: the world with its seeded obstacle phases and
/// waypoints, and what the scenario observes for the judgement and the metrics.
#[derive(Debug)]
pub struct Patrol {
    world: World,
    seed: u64,
    optimal_tour: f64,
    robot_radius: f64,
    visits: Visits,
    path_length: f64,
    last: Option<Point2<f64>>,
    closest_approach: f64,
}

impl Patrol {
    /// The episode of `seed`.
    pub fn new(seed: u64) -> Result<Patrol, SetupError> {
        let mut world = World::builtin("t2")?;
        let mut rng = streams::stream(seed, streams::SCENARIO);
        seed_obstacle_phases(&mut world, &mut rng)?;
        let robot_radius = SimConfig::with_seed(seed).params.robot.radius;
        let floor = Floor::new(&world, CLEARANCE, robot_radius)?;
        let paths: Vec<Segment> = obstacle_paths(&world);
        let start = world.robot_start.position;
        let count = rng.random_range(WAYPOINT_COUNT);
        let mut areas = world.areas.clone();
        for i in 0..count {
            let j = rng.random_range(i..areas.len());
            areas.swap(i, j);
        }
        let mut placed: Vec<Point2<f64>> = Vec::new();
        for (name, area) in WAYPOINTS.iter().zip(&areas[..count]) {
            let position = draw(&mut rng, area.min, area.max, |p| {
                floor.fits(p)
                    && paths.iter().all(|s| s.distance_to(p) >= PATH_CLEARANCE)
                    && std::iter::once(&start)
                        .chain(&placed)
                        .all(|q| nalgebra::distance(p, q) >= SEPARATION)
            })?;
            world.place_object(name, domain::WAYPOINT_KIND, position)?;
            placed.push(position);
        }
        let names: Vec<String> = WAYPOINTS[..count].iter().map(|n| n.to_string()).collect();
        let waypoints: Vec<Waypoint> = names
            .iter()
            .zip(&placed)
            .map(|(name, p)| Waypoint::new(name.clone(), *p))
            .collect();
        let optimal_tour = floor.optimal_tour(&waypoints)?;
        Ok(Patrol {
            world,
            seed,
            optimal_tour,
            robot_radius,
            visits: Visits::new(names, placed, TOLERANCE),
            path_length: 0.0,
            last: None,
            closest_approach: f64::INFINITY,
        })
    }
}

impl Scenario for Patrol {
    fn world(&self) -> &World {
        &self.world
    }

    fn seed(&self) -> u64 {
        self.seed
    }

    fn reveals(&self, object: &WorldObject) -> bool {
        object.kind == domain::WAYPOINT_KIND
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
        for (o, spec) in sim.obstacle_positions().iter().zip(&self.world.obstacles) {
            let gap = nalgebra::distance(&p, o) - spec.radius - self.robot_radius;
            self.closest_approach = self.closest_approach.min(gap);
        }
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
                "closest_approach": self.closest_approach,
            }),
        }
    }
}
