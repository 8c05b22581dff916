//! The offline solver: heuristic search value iteration in the spirit of HSVI2 and SARSOP.
//! It keeps a lower bound (alpha vectors, starting from the blind policies) and an upper
//! bound (sawtooth over belief points, starting from the fast informed bound), samples
//! beliefs reachable under the upper bound's greedy actions, choosing the observation with
//! the largest weighted excess gap, backs both bounds up along each sampled path, and
//! stops at a target gap at the initial belief. Its limits are counts (trials, depth), never
//! the wall clock, so the same model and settings always give the same solution; a run
//! that reaches the trial limit first is an error ([`NotConverged`]) with its bounds, never
//! a silent result.

use std::time::{Duration, Instant};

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
    max_depth: usize,
    pruned_at: usize,
}

type Successors = Vec<(usize, f64, DiscreteBelief)>;

/// Solves `model` from its initial belief to `config.precision`, or fails after
/// `config.max_trials` trials.
pub fn solve<M: DiscreteModel + ?Sized>(
    model: &M,
    config: &SolverConfig,
) -> Result<Solution, NotConverged> {
    let start = Instant::now();
    let mut solver = Solver {
        model,
        gamma: model.discount(),
        alphas: AlphaSet::blind(model),
        upper: SawtoothBound::new(model),
        max_depth: config.max_depth,
        pruned_at: model.num_actions(),
    };
    let root = DiscreteBelief::initial(model);
    let mut trials = 0;
    let (mut lower, mut upper) = solver.bounds(&root);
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
        solver.trial(&root, 0, eps);
        trials += 1;
        if solver.alphas.len() > 2 * solver.pruned_at.max(64) {
            let mut beliefs: Vec<DiscreteBelief> = solver.upper.beliefs().cloned().collect();
            beliefs.push(root.clone());
            solver.alphas.prune(&beliefs, 0);
            solver.pruned_at = solver.alphas.len();
        }
        (lower, upper) = solver.bounds(&root);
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
    fn bounds(&mut self, b: &DiscreteBelief) -> (f64, f64) {
        let lo = self.alphas.value(b);
        let up = self.upper.value(b).max(lo);
        (lo, up)
    }

    fn trial(&mut self, b: &DiscreteBelief, depth: usize, eps: f64) {
        let (lo, up) = self.bounds(b);
        let threshold = eps * self.gamma.powi(-(depth as i32));
        if up - lo <= threshold || depth >= self.max_depth {
            return;
        }
        let successors: Vec<Successors> = (0..self.model.num_actions())
            .map(|a| b.successors(self.model, a))
            .collect();
        let best_action = self.upper_backup(b, &successors);
        let next_threshold = threshold / self.gamma;
        let mut chosen: Option<(f64, &DiscreteBelief)> = None;
        for (_, p, next) in &successors[best_action] {
            let (l, u) = self.bounds(next);
            let excess = p * (u - l - next_threshold);
            if excess > 0.0 && chosen.is_none_or(|(e, _)| excess > e) {
                chosen = Some((excess, next));
            }
        }
        if let Some((_, next)) = chosen {
            self.trial(next, depth + 1, eps);
        }
        self.upper_backup(b, &successors);
        self.lower_backup(b, &successors);
    }

    /// Backs the upper bound up at `b`; returns the action of the best upper Q-value.
    fn upper_backup(&mut self, b: &DiscreteBelief, successors: &[Successors]) -> usize {
        let mut best = (0, f64::NEG_INFINITY);
        for (a, succ) in successors.iter().enumerate() {
            let future: f64 = succ
                .iter()
                .map(|(_, p, next)| p * self.upper.value(next))
                .sum();
            let q = b.expected_reward(self.model, a) + self.gamma * future;
            if q > best.1 {
                best = (a, q);
            }
        }
        self.upper.add(b.clone(), best.1);
        best.0
    }

    fn lower_backup(&mut self, b: &DiscreteBelief, successors: &[Successors]) {
        let ns = self.model.num_states();
        let no = self.model.num_observations();
        let mut best: Option<AlphaVector> = None;
        let mut best_value = self.alphas.value(b);
        for (a, succ) in successors.iter().enumerate() {
            let mut choice = vec![usize::MAX; no];
            let mut fallback = (0usize, f64::NEG_INFINITY);
            for (o, p, next) in succ {
                let (i, _) = self.alphas.best(next);
                choice[*o] = i;
                if *p > fallback.1 {
                    fallback = (i, *p);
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
            let v = b.dot(&values);
            if v > best_value + 1e-12 {
                best_value = v;
                best = Some(AlphaVector { action: a, values });
            }
        }
        if let Some(alpha) = best {
            self.alphas.push(alpha);
        }
    }
}
