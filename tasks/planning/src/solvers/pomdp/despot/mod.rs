//! The online planner: DESPOT (Somani et al. 2013; Ye et al. 2017) over a generative model.
//! Each step samples scenarios (a start state plus a random stream per depth) from the
//! particle belief, grows a sparse belief tree by trials guided by the upper bound and the
//! weighted excess uncertainty, initializes new nodes with a default policy's value (lower
//! bound: a rollout along the scenarios' streams, or the policy's expected value where the
//! problem computes one) and a per-state upper bound, and returns the root action with the
//! best lower bound.
//! With a fixed number of trials instead of a time budget the result depends only on the
//! seed.
//!
//! [`Despot::new`] takes the model, the settings, a default policy and an upper bound
//! (the interfaces of [`super::bounds`]); [`Despot::plan`] then plans one step from a
//! particle belief. Inside, `search` runs one step's trials over the `tree` of belief and
//! action nodes, and `streams` gives each scenario its random numbers.

mod search;
mod streams;
mod tree;

use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::bounds::{DefaultPolicy, Particle, UpperBound};
use super::model::GenerativeModel;
use super::particles::ParticleBelief;
use search::Search;
use streams::scenario_seed;
use tree::Tree;

/// How much search each step gets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchBudget {
    /// Trials until this much wall-clock time has passed (at least one trial).
    Time(Duration),
    /// Trials until the planning thread has used this much CPU time (at least one trial):
    /// the same search effort as [`SearchBudget::Time`] on an idle core, but not shortened
    /// when other processes share the core, so benchmarks on a busy machine stay fair.
    ThreadTime(Duration),
    /// Exactly this many trials (deterministic for a fixed seed).
    Trials(usize),
}

/// Settings of DESPOT.
#[derive(Debug, Clone, PartialEq)]
pub struct DespotConfig {
    /// Number of sampled scenarios K.
    pub scenarios: usize,
    /// Depth of the tree D.
    pub max_depth: usize,
    /// Search effort per step.
    pub budget: SearchBudget,
    /// Target gap fraction xi of the weighted excess uncertainty.
    pub xi: f64,
    /// Seed of the planner's random numbers.
    pub seed: u64,
    /// Steps of a default-policy rollout at most; the rest is valued by
    /// [`DefaultPolicy::tail_value`]. This and the next setting concern rollouts, which
    /// run only for a policy without [`DefaultPolicy::expected_value`].
    pub rollout_depth: usize,
    /// A new node's default-policy value is estimated from at most this many of its
    /// particles (the first ones, in scenario order), scaled to all of them.
    pub rollout_particles: usize,
    /// Regularization constant lambda (AR-DESPOT, Ye et al. 2017): a belief node's bounds
    /// take the better of its default policy and its best action minus lambda (in
    /// discounted reward averaged over scenarios, so scaled to the node's depth), which
    /// both the search and the root's choice follow, so that small scenario sets are not
    /// overfitted; 0 is plain DESPOT.
    pub lambda: f64,
}

impl Default for DespotConfig {
    fn default() -> Self {
        DespotConfig {
            scenarios: 500,
            max_depth: 90,
            budget: SearchBudget::Time(Duration::from_millis(1000)),
            xi: 0.95,
            seed: 0,
            rollout_depth: usize::MAX,
            rollout_particles: usize::MAX,
            lambda: 0.0,
        }
    }
}

/// What one planning step found.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOutcome<A> {
    /// The chosen action.
    pub action: A,
    /// Its index in the model's action list.
    pub action_index: usize,
    /// Lower bound of the root (average over scenarios).
    pub lower: f64,
    /// Upper bound of the root (average over scenarios).
    pub upper: f64,
    /// Number of trials run.
    pub trials: usize,
    /// Number of belief nodes in the tree.
    pub nodes: usize,
    /// Lower and upper bound of each root action (average over scenarios).
    pub action_bounds: Vec<(f64, f64)>,
}

/// The DESPOT planner for model `M` with default policy `P` and upper bound `U`.
#[derive(Debug)]
pub struct Despot<M: GenerativeModel, P, U> {
    config: DespotConfig,
    policy: P,
    upper: U,
    actions: Vec<M::Action>,
    rng: ChaCha8Rng,
}

/// The CPU time the calling thread has used, if the system tells it (then budgets in CPU
/// time fall back to wall-clock time).
fn thread_cpu_time() -> Option<Duration> {
    nix::time::clock_gettime(nix::time::ClockId::CLOCK_THREAD_CPUTIME_ID)
        .ok()
        .map(Duration::from)
}

impl<M, P, U> Despot<M, P, U>
where
    M: GenerativeModel,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    /// A planner for `model`.
    pub fn new(model: &M, config: DespotConfig, policy: P, upper: U) -> Self {
        let rng = ChaCha8Rng::seed_from_u64(config.seed);
        Despot {
            actions: model.actions(),
            config,
            policy,
            upper,
            rng,
        }
    }

    /// The default policy (as the last search left it).
    pub fn default_policy(&self) -> &P {
        &self.policy
    }

    /// Plans one step from `belief`.
    pub fn plan(&mut self, model: &M, belief: &ParticleBelief<M::State>) -> PlanOutcome<M::Action> {
        let start = Instant::now();
        let start_cpu = thread_cpu_time();
        let k = self.config.scenarios.max(1);
        let seed = rand::Rng::next_u64(&mut self.rng);
        let particles: Vec<Particle<M::State>> = (0..k)
            .map(|i| Particle {
                state: belief.sample(&mut self.rng).clone(),
                scenario: i as u32,
            })
            .collect();
        self.policy.start_search(model, &particles);
        let mut search = Search {
            model,
            policy: &self.policy,
            bound: &self.upper,
            actions: &self.actions,
            gamma: model.discount(),
            max_depth: self.config.max_depth,
            rollout_depth: self.config.rollout_depth,
            rollout_particles: self.config.rollout_particles,
            unit: 1.0 / k as f64,
            scenario_seeds: (0..k).map(|i| scenario_seed(seed, i)).collect(),
            tree: Tree::new(model.discount(), self.config.lambda),
        };
        search.add_vnode(particles, 0, None, None);
        let mut trials = 0;
        loop {
            let done = match self.config.budget {
                SearchBudget::Time(t) => trials > 0 && start.elapsed() >= t,
                SearchBudget::ThreadTime(t) => match (start_cpu, thread_cpu_time()) {
                    (Some(a), Some(b)) => trials > 0 && b.saturating_sub(a) >= t,
                    _ => trials > 0 && start.elapsed() >= t,
                },
                SearchBudget::Trials(n) => trials >= n.max(1),
            };
            if done {
                break;
            }
            search.trial(self.config.xi);
            trials += 1;
            let root = search.tree.root();
            if root.upper - root.lower <= 1e-9 {
                break;
            }
        }
        let tree = &search.tree;
        let root = tree.root();
        let best = tree.best_root_action();
        PlanOutcome {
            action: self.actions[best].clone(),
            action_index: best,
            lower: root.lower,
            upper: root.upper,
            trials,
            nodes: tree.vnodes.len(),
            action_bounds: root
                .children
                .iter()
                .map(|&q| (tree.qnodes[q].lower, tree.qnodes[q].upper))
                .collect(),
        }
    }
}
