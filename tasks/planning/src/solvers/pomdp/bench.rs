//! Benchmark runs of the online planner: a built-in problem with its default policy and
//! upper bound, a number of episodes each seeded from the run's seed by one rule, run on
//! several threads with the same results as on one.
//!
//! ```
//! use planning::solvers::pomdp::bench::{BenchConfig, Benchmark, run_benchmark};
//! use planning::solvers::pomdp::despot::{DespotConfig, SearchBudget};
//! use planning::solvers::pomdp::particles::FilterConfig;
//! use planning::solvers::pomdp::simulate::summarize;
//!
//! let config = BenchConfig {
//!     episodes: 2,
//!     max_steps: 10,
//!     seed: 1,
//!     threads: 2,
//!     despot: DespotConfig {
//!         scenarios: 50,
//!         budget: SearchBudget::Trials(10),
//!         ..DespotConfig::default()
//!     },
//!     filter: FilterConfig {
//!         num_particles: 200,
//!         ..FilterConfig::default()
//!     },
//! };
//! let episodes = run_benchmark(Benchmark::Tiger, &config, |_, _| {}).unwrap();
//! assert_eq!(summarize(&episodes).episodes, 2);
//! ```

use super::bounds::{DefaultPolicy, FixedAction, StateValues, UpperBound};
use super::despot::DespotConfig;
use super::mdp::mdp_values;
use super::model::ObservationLikelihood;
use super::models::{LaserTag, Tag, tiger};
use super::particles::{DepletionError, FilterConfig};
use super::simulate::{Episode, run_episode};

/// A built-in benchmark problem, with the heuristics the planner uses on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Benchmark {
    /// Tiger: the default policy listens, the upper bound is the MDP's values.
    Tiger,
    /// Tag: the chase heuristics, the default policy valued in expectation.
    Tag,
    /// LaserTag: the MDP upper bound, and rollouts of a default policy that heads for the
    /// root belief's most likely opponent cells.
    LaserTag,
}

/// The planner settings a benchmark runs with unless told otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchmarkSettings {
    /// DESPOT's regularization constant ([`DespotConfig::lambda`]).
    pub lambda: f64,
    /// Steps of a default-policy rollout at most ([`DespotConfig::rollout_depth`]).
    pub rollout_depth: usize,
}

impl Benchmark {
    /// The settings each problem is benchmarked with by default, chosen by the pilots
    /// recorded in `docs/results.md` (issue 30): Tiger plain DESPOT; Tag lambda 0.01 (the
    /// value DESPOT's own Tag runs with), its default policy valued in expectation;
    /// LaserTag lambda 0.3 with rollouts cut at 20 steps (its default policy rarely tags, so
    /// full-length rollouts cost much and add little).
    pub fn settings(self) -> BenchmarkSettings {
        match self {
            Benchmark::Tiger => BenchmarkSettings {
                lambda: 0.0,
                rollout_depth: usize::MAX,
            },
            Benchmark::Tag => BenchmarkSettings {
                lambda: 0.01,
                rollout_depth: usize::MAX,
            },
            Benchmark::LaserTag => BenchmarkSettings {
                lambda: 0.3,
                rollout_depth: 20,
            },
        }
    }
}

/// Settings of a benchmark run.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchConfig {
    /// Number of episodes.
    pub episodes: usize,
    /// Steps per episode at most.
    pub max_steps: usize,
    /// Seed of the run; episode `e` is seeded with [`episode_seed`]`(seed, e)`.
    pub seed: u64,
    /// Episodes run in parallel (the results do not depend on it).
    pub threads: usize,
    /// The planner's settings (its seed is derived from each episode's).
    pub despot: DespotConfig,
    /// The belief's particle filter.
    pub filter: FilterConfig,
}

/// An episode of a benchmark run failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("episode {episode}")]
pub struct BenchError {
    /// The episode's index in the run.
    pub episode: usize,
    /// What went wrong.
    #[source]
    pub source: DepletionError,
}

/// The seed of episode `episode` of a run seeded with `seed`: distinct for the first
/// million episodes of any run, and different runs' seeds rarely share episodes.
pub fn episode_seed(seed: u64, episode: usize) -> u64 {
    seed.wrapping_mul(1_000_003).wrapping_add(episode as u64)
}

/// Runs `config.episodes` episodes of `benchmark`, in episode order; `on_episode` sees each
/// episode as it ends (from the thread that ran it).
pub fn run_benchmark(
    benchmark: Benchmark,
    config: &BenchConfig,
    on_episode: impl Fn(usize, &Episode) + Sync,
) -> Result<Vec<Episode>, BenchError> {
    match benchmark {
        Benchmark::Tiger => {
            let model = tiger();
            let upper = StateValues(mdp_values(&model, 1e-9));
            run_episodes(&model, &FixedAction(0), &upper, config, on_episode)
        }
        Benchmark::Tag => {
            let model = Tag::new();
            let h = model.heuristics();
            run_episodes(&model, &h, &h, config, on_episode)
        }
        Benchmark::LaserTag => {
            let model = LaserTag::new();
            let h = model.heuristics();
            run_episodes(&model, &h, &h, config, on_episode)
        }
    }
}

/// Runs `config.episodes` episodes of `model` with the given heuristics, in episode order,
/// on `config.threads` threads (thread `t` runs episodes `t`, `t + threads`, ...); the
/// first failed episode in episode order is the error (a thread stops at its first).
pub fn run_episodes<M, P, U>(
    model: &M,
    policy: &P,
    upper: &U,
    config: &BenchConfig,
    on_episode: impl Fn(usize, &Episode) + Sync,
) -> Result<Vec<Episode>, BenchError>
where
    M: ObservationLikelihood + Sync,
    P: DefaultPolicy<M> + Clone + Sync,
    U: UpperBound<M> + Clone + Sync,
{
    let threads = config.threads.clamp(1, config.episodes.max(1));
    let on_episode = &on_episode;
    let run = |e: usize| -> Result<Episode, BenchError> {
        let episode = run_episode(
            model,
            config.despot.clone(),
            policy.clone(),
            upper.clone(),
            &config.filter,
            config.max_steps,
            episode_seed(config.seed, e),
        )
        .map_err(|source| BenchError { episode: e, source })?;
        on_episode(e, &episode);
        Ok(episode)
    };
    let run = &run;
    let mut results: Vec<(usize, Result<Episode, BenchError>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    // A thread stops at its first failure: the episodes after it would
                    // not be reported.
                    let mut done = Vec::new();
                    for e in (t..config.episodes).step_by(threads) {
                        let result = run(e);
                        let failed = result.is_err();
                        done.push((e, result));
                        if failed {
                            break;
                        }
                    }
                    done
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("an episode thread panicked"))
            .collect()
    });
    results.sort_by_key(|(e, _)| *e);
    results.into_iter().map(|(_, r)| r).collect()
}
