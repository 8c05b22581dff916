//! What the runner needs of a task's scenario: the seeded world and simulator setup, the
//! knowledge an implementation receives, the time limit, a ground-truth observer called
//! after every physics step, and the judgement of the claimed outcome.

use sim::{Sim, SimConfig, SimError, World, WorldObject};

use crate::interface::{Claim, Knowledge};

/// A scenario could not set up its episode.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    /// The simulator rejected the world or a placement.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The scenario's ground-truth grid could not be built.
    #[error(transparent)]
    Grid(#[from] planning::solvers::grid::GridError),
    /// The scenario's reference tour could not be planned.
    #[error(transparent)]
    Tour(#[from] planning::solvers::tour::error::TourError),
    /// No placement satisfies the scenario's constraints.
    #[error("the scenario found no valid placement of its targets")]
    Placement,
}

/// The scenario's verdict on an episode (collisions, the time limit and implementation
/// failures are judged by the runner).
#[derive(Debug, Clone, PartialEq)]
pub struct Judgement {
    /// Why the task's goal was not achieved, or `None` when it was.
    pub reason: Option<String>,
    /// The task's own figures, a JSON object.
    pub metrics: serde_json::Value,
}

/// One seeded episode of a task.
pub trait Scenario {
    /// The world, with the seed's placements.
    fn world(&self) -> &World;
    /// The episode's seed.
    fn seed(&self) -> u64;
    /// Whether an implementation may know where `object` is (walls and areas are always
    /// known; by default no object is).
    fn reveals(&self, object: &WorldObject) -> bool {
        let _ = object;
        false
    }
    /// The simulator's configuration (seed, parameters; no faults).
    fn config(&self) -> SimConfig {
        SimConfig::with_seed(self.seed())
    }
    /// What an implementation may know: the map with the objects the scenario reveals,
    /// the model parameters and the seed.
    fn knowledge(&self) -> Knowledge {
        Knowledge {
            map: self.world().known_map(|o| self.reveals(o)),
            params: self.config().params,
            seed: self.seed(),
        }
    }
    /// The time limit, simulated seconds.
    fn time_limit(&self) -> f64;
    /// Looks at the ground truth after every physics step.
    fn observe(&mut self, sim: &Sim);
    /// Judges the episode from what was observed and what the implementation claimed
    /// (`None` when it did not finish).
    fn judge(&self, claim: Option<&Claim>) -> Judgement;
}
