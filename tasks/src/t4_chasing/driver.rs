//! The comparison driver of task 4 (not a fourth implementation, and not measured for
//! reuse): the chase of `domain.rs` in a plain loop, with the move chosen by DESPOT with a
//! given number of trials, by DESPOT's default policy alone, or by the greedy chase rule
//! (drive to the belief's most likely cell, `planning::skills::chase`), so the report can
//! show what planning under uncertainty buys in catch time, and the pilots can weigh
//! DESPOT's settings against its planning cost. It senses, replans and drives as the
//! implementations do, control period for control period: a move ends when the robot
//! enters another cell, the reading changes or the move's path ends, the period in which it
//! ends commands nothing (the last command holds), and the next period updates the belief
//! on its own observation, plans and starts the next move. With DESPOT's [`super::domain::TRIALS`]
//! it takes the implementations' decisions. It runs on the scenario's seeded world and time
//! limit, counts the planning's CPU time, and scores the observation model against the
//! simulator.

use std::time::Duration;

use planning::skills::path_following::{FollowStatus, PathFollower};
use sim::{RobotInterface, Sim, Twist};

use planning::solvers::pomdp::bounds::{DefaultPolicy, Particle};

use super::domain::{
    self, Belief, CellMap, ChaseBounds, ChaseModel, ChasePlanner, ChaseState, Reading, Sensing,
};
use super::{Chasing, TIME_LIMIT};
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::interface::Claim;
use crate::scenario::{Scenario, SetupError};

/// How the driver chooses a move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Chooser {
    /// DESPOT with this many trials per plan.
    Despot(usize),
    /// The greedy chase rule: the move towards the belief's most likely cell.
    Greedy,
    /// DESPOT's default policy alone, on the whole belief.
    DefaultPolicy,
}

/// One driven episode.
#[derive(Debug, Clone, PartialEq)]
pub struct Drive {
    /// Caught, with no collision, within the time limit.
    pub success: bool,
    /// When the target was first within the catch distance (ground truth).
    pub time_to_catch: Option<f64>,
    /// When the target was first in the laser's sight (ground truth).
    pub time_to_first_sight: Option<f64>,
    /// The observation model's log-likelihood of each look's reading given the true robot
    /// and target cells, summed, and the number of looks it sums (the model checked
    /// against the simulator).
    pub reading_log_likelihood: (f64, usize),
    /// Collisions counted by the simulator.
    pub collisions: u32,
    /// Number of plans.
    pub plans: usize,
    /// CPU time the choices of moves took.
    pub planning: Duration,
}

/// The CPU time the calling thread has used (zero where the system does not tell it).
fn thread_cpu_time() -> Duration {
    nix::time::clock_gettime(nix::time::ClockId::CLOCK_THREAD_CPUTIME_ID)
        .map(Duration::from)
        .unwrap_or_default()
}

/// The move DESPOT's default policy takes on the whole of `belief`.
fn default_policy(model: &ChaseModel, belief: &Belief) -> usize {
    let particles: Vec<Particle<ChaseState>> = belief
        .particles()
        .particles()
        .iter()
        .map(|&state| Particle { state, scenario: 0 })
        .collect();
    ChaseBounds.action(model, &particles)
}

/// Drives the episode of `seed` with `chooser`.
pub fn drive(seed: u64, chooser: Chooser) -> Result<Drive, SetupError> {
    let mut scenario = Chasing::new(seed)?;
    let knowledge = scenario.knowledge();
    let params = &knowledge.params;
    let mut sim = Sim::new(scenario.world().clone(), scenario.config())?;
    scenario.observe(&sim);
    let cells = std::rc::Rc::new(CellMap::new(
        &knowledge.map,
        params.robot.radius,
        params.laser.range_max,
    ));
    let model = ChaseModel::new(cells.clone(), params);
    let mut sensing = Sensing::new(&knowledge.map, cells.clone(), params);
    let mut belief = Belief::new(&model, seed);
    let mut planner = match chooser {
        Chooser::Despot(trials) => Some(ChasePlanner::new(&model, seed, trials)),
        Chooser::Greedy | Chooser::DefaultPolicy => None,
    };
    let pursuit = pursuit(params);
    let mut current: Option<(u32, Option<Reading>, PathFollower)> = None;
    let (mut plans, mut planning, mut claimed) = (0, Duration::ZERO, false);
    let mut reading_log_likelihood = (0.0, 0);
    while sim.time() < TIME_LIMIT {
        let pose = sim.pose().pose.isometry();
        let Some(observation) = sensing.observe(&scan(sim.scan()), &pose) else {
            break;
        };
        if observation.caught {
            claimed = true;
            break;
        }
        let truth = sim.target_position().and_then(|t| cells.cell_of(&t));
        if let (Some(reading), Some(target)) = (observation.reading, truth) {
            reading_log_likelihood.0 += model
                .reading_likelihood(observation.robot, target, &reading)
                .ln();
            reading_log_likelihood.1 += 1;
        }
        if current.is_none() {
            if belief.update(&model, &observation, sim.time()).is_err() {
                break;
            }
            let started = thread_cpu_time();
            let k = match &mut planner {
                Some(p) => p.plan(&model, belief.particles()),
                None if chooser == Chooser::DefaultPolicy => default_policy(&model, &belief),
                None => domain::greedy_move(&cells, belief.particles()).unwrap_or(0),
            };
            planning += thread_cpu_time().saturating_sub(started);
            plans += 1;
            let path = domain::move_path(&cells, observation.robot, k);
            let Ok(follower) = PathFollower::new(path, pursuit) else {
                break;
            };
            current = Some((observation.robot, observation.reading, follower));
        }
        // As the implementations' move: it ends when the robot enters another cell, the
        // reading changes or its path ends, without a command of its own in that control
        // period (the last one holds), and the next period plans on its own observation.
        if let Some((from, reading, follower)) = &mut current {
            let ended = observation.robot != *from || observation.reading != *reading;
            match follower.step(&pose) {
                FollowStatus::Driving(cmd) if !ended => {
                    sim.command(Twist::new(cmd.linear, cmd.angular))
                }
                _ => current = None,
            }
        }
        for _ in 0..params.steps_per_control() {
            sim.step();
            scenario.observe(&sim);
        }
    }
    let judgement = scenario.judge(claimed.then_some(&Claim::Done));
    Ok(Drive {
        success: claimed && judgement.reason.is_none() && sim.collisions() == 0,
        time_to_catch: judgement.metrics["time_to_catch"].as_f64(),
        time_to_first_sight: judgement.metrics["time_to_first_sight"].as_f64(),
        reading_log_likelihood,
        collisions: sim.collisions(),
        plans,
        planning,
    })
}
