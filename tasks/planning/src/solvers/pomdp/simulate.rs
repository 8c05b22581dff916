//! Episode simulation for the online planner's benchmarks: run DESPOT with a particle
//! belief against the true model, seeded per episode, and summarize the discounted returns.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::bounds::{DefaultPolicy, UpperBound};
use super::despot::{Despot, DespotConfig};
use super::model::{GenerativeModel, ObservationLikelihood};
use super::particles::{DepletionError, FilterConfig, ParticleBelief};

/// The result of one episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// Discounted sum of rewards.
    pub discounted_reward: f64,
    /// Undiscounted sum of rewards.
    pub total_reward: f64,
    /// Steps taken.
    pub steps: usize,
    /// Whether a terminal state was reached.
    pub terminated: bool,
    /// Search trials summed over the steps.
    pub trials: usize,
}

/// Mean and standard error of a set of episodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Mean discounted reward.
    pub mean: f64,
    /// Standard error of the mean.
    pub stderr: f64,
    /// Number of episodes.
    pub episodes: usize,
    /// Mean number of steps.
    pub mean_steps: f64,
    /// Mean number of search trials per step.
    pub trials_per_step: f64,
}

/// Summarizes episodes.
pub fn summarize(episodes: &[Episode]) -> Summary {
    let n = episodes.len();
    let mean = episodes.iter().map(|e| e.discounted_reward).sum::<f64>() / n.max(1) as f64;
    let var = if n > 1 {
        episodes
            .iter()
            .map(|e| (e.discounted_reward - mean).powi(2))
            .sum::<f64>()
            / (n - 1) as f64
    } else {
        0.0
    };
    Summary {
        mean,
        stderr: (var / n.max(1) as f64).sqrt(),
        episodes: n,
        mean_steps: episodes.iter().map(|e| e.steps as f64).sum::<f64>() / n.max(1) as f64,
        trials_per_step: episodes.iter().map(|e| e.trials as f64).sum::<f64>()
            / episodes
                .iter()
                .map(|e| e.steps as f64)
                .sum::<f64>()
                .max(1.0),
    }
}

/// Runs one episode of at most `max_steps` steps: the world and the planner are seeded
/// from `seed`.
pub fn run_episode<M, P, U>(
    model: &M,
    despot: DespotConfig,
    policy: P,
    upper: U,
    filter: &FilterConfig,
    max_steps: usize,
    seed: u64,
) -> Result<Episode, DepletionError>
where
    M: ObservationLikelihood,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    let mut world_rng = ChaCha8Rng::seed_from_u64(seed);
    let mut belief_rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5EED_BE11_EF00_0001);
    let mut planner = Despot::new(
        model,
        DespotConfig {
            seed: seed ^ 0xD5_907,
            ..despot
        },
        policy,
        upper,
    );
    let mut state = model.sample_initial(&mut world_rng);
    let mut belief = ParticleBelief::initial(model, filter.num_particles, &mut belief_rng);
    let gamma = GenerativeModel::discount(model);
    let mut episode = Episode {
        discounted_reward: 0.0,
        total_reward: 0.0,
        steps: 0,
        terminated: false,
        trials: 0,
    };
    let mut discount = 1.0;
    while episode.steps < max_steps {
        let plan = planner.plan(model, &belief);
        episode.trials += plan.trials;
        let step = model.step(&state, &plan.action, &mut world_rng);
        episode.discounted_reward += discount * step.reward;
        episode.total_reward += step.reward;
        episode.steps += 1;
        discount *= gamma;
        state = step.next;
        if model.is_terminal(&state) {
            episode.terminated = true;
            break;
        }
        belief = belief.update(
            model,
            &plan.action,
            &step.observation,
            filter,
            &mut belief_rng,
        )?;
    }
    Ok(episode)
}
