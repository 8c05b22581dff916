//! The offline solver: heuristic search value iteration in the spirit of HSVI2 and SARSOP.
//! It keeps a lower bound (alpha vectors, starting from the blind policies) and an upper
//! bound (sawtooth over belief points, starting from the fast informed bound), samples
//! beliefs reachable under the upper bound's greedy actions, choosing the observation with
//! the largest weighted excess gap, backs both bounds up along each sampled path, and
//! stops at a target gap at the initial belief. Its limits are counts (trials, depth), never
//! the wall clock, so the same model and settings always give the same solution; a run
//! that reaches the trial limit first is an error ([`NotConverged`]) with its bounds, never
//! a silent result.
//!
//! What keeps a trial from paying for the whole size of the bounds, as in SARSOP: the
//! sampled beliefs live in a belief tree (`belief_tree`) that keeps each one's successors
//! and bounds, which a visit updates with only the vectors and points added since the last
//! one; a new vector removes those it dominates pointwise, and the vectors best at none of
//! the beliefs the trials went through are pruned whenever their number doubles; the upper
//! bound prunes the points the others imply ([`SawtoothBound::prune`]). A belief met for the
//! first time still evaluates both bounds over every vector and point.

mod belief_tree;

use std::collections::BTreeSet;
use std::time::{Duration, Instant};

use self::belief_tree::{BeliefTree, Branch, Outcome};
use super::alpha::{AlphaSet, AlphaVector};
use super::belief::DiscreteBelief;
use super::model::DiscreteModel;
use super::sawtooth::SawtoothBound;

/// Settings of the offline solver.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverConfig {
    /// Stop when upper minus lower at the initial belief is at most this.
    pub precision: f64,
    /// Give up after this many sampling trials (each at most `max_depth` backups deep).
    pub max_trials: usize,
    /// Longest sampled path.
    pub max_depth: usize,
    /// Each trial aims at shrinking the initial gap to this fraction of its current value
    /// (never below `precision`): smaller values sample deeper.
    pub trial_gap_fraction: f64,
}

impl Default for SolverConfig {
    fn default() -> Self {
        SolverConfig {
            precision: 1e-3,
            max_trials: 100_000,
            max_depth: 200,
            trial_gap_fraction: 0.5,
        }
    }
}

/// What the offline solver returns.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The lower bound; its greedy policy is the solver's policy.
    pub alphas: AlphaSet,
    /// Lower bound at the initial belief (the value of the returned policy).
    pub lower: f64,
    /// Upper bound at the initial belief.
    pub upper: f64,
    /// Number of sampling trials.
    pub trials: usize,
    /// Number of belief points in the upper bound.
    pub upper_points: usize,
    /// Time spent (reported only; it never decides when the solver stops).
    pub elapsed: Duration,
}

/// The solver reached its trial limit before the gap at the initial belief closed to the
/// target precision.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the offline solver did not converge in {trials} trials: the gap at the initial belief is \
     {gap} (lower {lower}, upper {upper}), above the precision {precision}",
    gap = upper - lower
)]
pub struct NotConverged {
    /// Trials run (the limit).
    pub trials: usize,
    /// Lower bound at the initial belief.
    pub lower: f64,
    /// Upper bound at the initial belief.
    pub upper: f64,
    /// The precision asked for.
    pub precision: f64,
}

struct Solver<'m, M: DiscreteModel + ?Sized> {
    model: &'m M,
    gamma: f64,
    alphas: AlphaSet,
    upper: SawtoothBound,
    tree: BeliefTree,
    max_depth: usize,
    pruned_at: usize,
}

/// Where a run stands after a trial, as [`solve_observed`] reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Trials run so far.
    pub trials: usize,
    /// Lower bound at the initial belief.
    pub lower: f64,
    /// Upper bound at the initial belief.
    pub upper: f64,
    /// Number of alpha vectors.
    pub alpha_vectors: usize,
    /// Number of belief points in the upper bound.
    pub upper_points: usize,
    /// Number of beliefs in the search's belief tree.
    pub beliefs: usize,
}

/// Solves `model` from its initial belief to `config.precision`, or fails after
/// `config.max_trials` trials.
pub fn solve<M: DiscreteModel + ?Sized>(
    model: &M,
    config: &SolverConfig,
) -> Result<Solution, NotConverged> {
    solve_observed(model, config, |_| {})
}

/// [`solve`], calling `observe` after every trial.
pub fn solve_observed<M: DiscreteModel + ?Sized>(
    model: &M,
    config: &SolverConfig,
    mut observe: impl FnMut(&Progress),
) -> Result<Solution, NotConverged> {
    let start = Instant::now();
    let mut solver = Solver {
        model,
        gamma: model.discount(),
        alphas: AlphaSet::blind(model),
        upper: SawtoothBound::new(model),
        tree: BeliefTree::default(),
        max_depth: config.max_depth,
        pruned_at: model.num_actions(),
    };
    let root = solver.node_of(DiscreteBelief::initial(model));
    let mut trials = 0;
    let (mut lower, mut upper) = solver.root_bounds(root);
    while upper - lower > config.precision {
        if trials >= config.max_trials {
            return Err(NotConverged {
                trials,
                lower,
                upper,
                precision: config.precision,
            });
        }
        let eps = (config.trial_gap_fraction * (upper - lower)).max(config.precision);
        solver.trial(root, 0, eps);
        trials += 1;
        if solver.alphas.len() > 2 * solver.pruned_at.max(64) {
            solver.prune_alphas();
        }
        solver.upper.prune();
        (lower, upper) = solver.root_bounds(root);
        observe(&Progress {
            trials,
            lower,
            upper,
            alpha_vectors: solver.alphas.len(),
            upper_points: solver.upper.num_points(),
            beliefs: solver.tree.nodes().len(),
        });
    }
    Ok(Solution {
        lower,
        upper,
        trials,
        upper_points: solver.upper.num_points(),
        elapsed: start.elapsed(),
        alphas: solver.alphas,
    })
}

impl<M: DiscreteModel + ?Sized> Solver<'_, M> {
    /// The node of `belief`, added with its bounds when the tree has none.
    fn node_of(&mut self, belief: DiscreteBelief) -> usize {
        match self.tree.find(&belief) {
            Some(id) => id,
            None => {
                let lower = self.alphas.cache(&belief);
                let upper = self.upper.cache(&belief);
                self.tree.add(belief, lower, upper)
            }
        }
    }

    /// The bounds at node `id`, brought up to date.
    fn bounds(&mut self, id: usize) -> (f64, f64) {
        let node = self.tree.node_mut(id);
        self.alphas.refresh(&node.belief, &mut node.lower);
        self.upper.refresh(&node.belief, &mut node.upper);
        (node.lower.value, node.upper.value.max(node.lower.value))
    }

    /// The bounds at the root, the lower one over the vectors the solution returns.
    fn root_bounds(&mut self, root: usize) -> (f64, f64) {
        let (_, up) = self.bounds(root);
        let lo = self.alphas.value(&self.tree.node(root).belief);
        (lo, up.max(lo))
    }

    /// Keeps the vectors best at some belief a trial went through (as last computed
    /// there). A belief the trials only reached as a successor computes its best vector
    /// anew when its cached one is gone ([`Solver::best_vector`]).
    fn prune_alphas(&mut self) {
        let used: BTreeSet<u64> = self
            .tree
            .nodes()
            .iter()
            .filter(|n| n.branches.is_some())
            .map(|n| n.lower.best)
            .collect();
        self.alphas.retain_ids(&used);
        self.pruned_at = self.alphas.len();
    }

    /// Adds the successors of node `id` under every action, once.
    fn expand(&mut self, id: usize) {
        if self.tree.node(id).branches.is_some() {
            return;
        }
        let belief = self.tree.node(id).belief.clone();
        let mut branches = Vec::with_capacity(self.model.num_actions());
        for a in 0..self.model.num_actions() {
            let mut outcomes = Vec::new();
            for (o, p, next) in belief.successors(self.model, a) {
                outcomes.push(Outcome {
                    observation: o,
                    probability: p,
                    node: self.node_of(next),
                });
            }
            branches.push(Branch {
                reward: belief.expected_reward(self.model, a),
                outcomes,
            });
        }
        self.tree.node_mut(id).branches = Some(branches);
    }

    fn trial(&mut self, id: usize, depth: usize, eps: f64) {
        let (lo, up) = self.bounds(id);
        let threshold = eps * self.gamma.powi(-(depth as i32));
        if up - lo <= threshold || depth >= self.max_depth {
            return;
        }
        self.expand(id);
        let best_action = self.upper_backup(id);
        let next_threshold = threshold / self.gamma;
        let mut chosen: Option<(f64, usize)> = None;
        for k in 0..self.tree.branches(id)[best_action].outcomes.len() {
            let outcome = self.tree.outcome(id, best_action, k);
            let (l, u) = self.bounds(outcome.node);
            let excess = outcome.probability * (u - l - next_threshold);
            if excess > 0.0 && chosen.is_none_or(|(e, _)| excess > e) {
                chosen = Some((excess, outcome.node));
            }
        }
        if let Some((_, next)) = chosen {
            self.trial(next, depth + 1, eps);
        }
        self.upper_backup(id);
        self.lower_backup(id);
    }

    /// Backs the upper bound up at the expanded node `id`; returns the action of the best
    /// upper Q-value.
    fn upper_backup(&mut self, id: usize) -> usize {
        let mut best = (0, f64::NEG_INFINITY);
        for a in 0..self.model.num_actions() {
            let mut future = 0.0;
            for k in 0..self.tree.branches(id)[a].outcomes.len() {
                let outcome = self.tree.outcome(id, a, k);
                let node = self.tree.node_mut(outcome.node);
                self.upper.refresh(&node.belief, &mut node.upper);
                future += outcome.probability * node.upper.value;
            }
            let q = self.tree.branches(id)[a].reward + self.gamma * future;
            if q > best.1 {
                best = (a, q);
            }
        }
        let node = self.tree.node_mut(id);
        self.upper.refresh(&node.belief, &mut node.upper);
        if best.1 < node.upper.value - 1e-12 {
            node.upper = self.upper.insert(node.belief.clone(), best.1);
        }
        best.0
    }

    /// The index of the vector best at node `id`, its cache brought up to date (and
    /// computed anew when its best vector was pruned).
    fn best_vector(&mut self, id: usize) -> usize {
        let node = self.tree.node_mut(id);
        self.alphas.refresh(&node.belief, &mut node.lower);
        match self.alphas.index_of(node.lower.best) {
            Some(i) => i,
            None => {
                node.lower = self.alphas.cache(&node.belief);
                self.alphas
                    .index_of(node.lower.best)
                    .expect("a fresh cache names a vector of the set")
            }
        }
    }

    /// Backs the lower bound up at the expanded node `id`.
    fn lower_backup(&mut self, id: usize) {
        let ns = self.model.num_states();
        let no = self.model.num_observations();
        let mut best: Option<AlphaVector> = None;
        self.best_vector(id);
        let mut best_value = self.tree.node(id).lower.value;
        for a in 0..self.model.num_actions() {
            let mut choice = vec![usize::MAX; no];
            let mut fallback = (0usize, f64::NEG_INFINITY);
            for k in 0..self.tree.branches(id)[a].outcomes.len() {
                let outcome = self.tree.outcome(id, a, k);
                let i = self.best_vector(outcome.node);
                choice[outcome.observation] = i;
                if outcome.probability > fallback.1 {
                    fallback = (i, outcome.probability);
                }
            }
            for c in &mut choice {
                if *c == usize::MAX {
                    *c = fallback.0;
                }
            }
            let vectors = self.alphas.vectors();
            let values: Vec<f64> = (0..ns)
                .map(|s| {
                    let future: f64 = self
                        .model
                        .transitions(s, a)
                        .iter()
                        .map(|&(t, p)| {
                            p * self
                                .model
                                .observations(a, t)
                                .iter()
                                .map(|&(o, q)| q * vectors[choice[o]].values[t])
                                .sum::<f64>()
                        })
                        .sum();
                    self.model.reward(s, a) + self.gamma * future
                })
                .collect();
            let v = self.tree.node(id).belief.dot(&values);
            if v > best_value + 1e-12 {
                best_value = v;
                best = Some(AlphaVector { action: a, values });
            }
        }
        if let Some(alpha) = best {
            self.alphas.push(alpha);
            let node = self.tree.node_mut(id);
            self.alphas.refresh(&node.belief, &mut node.lower);
        }
    }
}
