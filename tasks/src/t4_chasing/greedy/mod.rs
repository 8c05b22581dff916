//! Task 4's planner swap: the chase with the greedy chase rule in place of DESPOT, inside
//! the same nodes and structures. Each implementation is its task-4 counterpart with the
//! planner replaced by [`GreedyPlanner`], which plans from the same particle belief as
//! `domain::ChasePlanner` does and answers a move the same way; everything else (the model,
//! the belief, sensing, driving a move) is task 4's `domain.rs`.

pub mod classical_bt;
pub mod structural_bt;
pub mod topic_service;

use planning::skills::chase::{most_likely_cell, step_towards};
use planning::solvers::pomdp::particles::ParticleBelief;

use super::domain::{ChaseModel, ChaseState};

/// The greedy chase rule (`planning::skills::chase`): the open move whose cell is nearest to
/// the cell holding the most particles, by the cell map's path distances.
#[derive(Debug, Clone)]
pub struct GreedyPlanner {
    counts: Vec<u32>,
}

impl GreedyPlanner {
    /// The rule on `model`'s cells.
    pub fn new(model: &ChaseModel) -> GreedyPlanner {
        GreedyPlanner {
            counts: vec![0; model.cells().len()],
        }
    }

    /// The move (`0..8`, counter-clockwise from east) to take from `belief` (the particles
    /// of a `domain::Belief`, all on the robot's cell): towards its most likely cell, or
    /// move 0 when the robot has no open move.
    pub fn plan(&mut self, model: &ChaseModel, belief: &ParticleBelief<ChaseState>) -> usize {
        let cells = model.cells();
        let particles = belief.particles();
        let robot = particles[0].robot;
        let targets = particles.iter().map(|p| p.target as usize);
        most_likely_cell(targets, cells.len(), &mut self.counts)
            .and_then(|goal| {
                step_towards(
                    cells.open_moves(robot).map(|(k, c)| (k, c as usize)),
                    goal,
                    |a, b| u32::from(cells.distance(a as u32, b as u32)),
                )
            })
            .unwrap_or(0)
    }
}
