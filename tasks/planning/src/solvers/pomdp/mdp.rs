//! Value iteration for fully observable MDPs, and the MDP values of a discrete POMDP model:
//! an upper bound of the POMDP's value in every state, which the online planner's bounds
//! use (as [`super::bounds::StateValues`], and inside the chase heuristics).

use super::model::DiscreteModel;

/// The optimal values of an MDP with states `0..states` and actions `0..actions`, where
/// `q(values, s, a)` is the value of action `a` in state `s` given the current `values`
/// (its reward plus the discounted expected value of the next state).
///
/// Gauss-Seidel value iteration: each sweep visits the states in order and replaces a
/// state's value at once by its best action's, so later states of the sweep see it; the
/// sweeps stop when none changes a value by `tolerance` or more, or after `max_sweeps`.
pub fn value_iteration(
    states: usize,
    actions: usize,
    tolerance: f64,
    max_sweeps: usize,
    q: impl Fn(&[f64], usize, usize) -> f64,
) -> Vec<f64> {
    let mut v = vec![0.0; states];
    for _ in 0..max_sweeps {
        let mut delta = 0.0f64;
        for s in 0..states {
            let best = (0..actions)
                .map(|a| q(&v, s, a))
                .fold(f64::NEG_INFINITY, f64::max);
            delta = delta.max((best - v[s]).abs());
            v[s] = best;
        }
        if delta < tolerance {
            break;
        }
    }
    v
}

/// The optimal MDP value of every state of `model`, by [`value_iteration`] to `tolerance`
/// (at most 100000 sweeps).
pub fn mdp_values<M: DiscreteModel + ?Sized>(model: &M, tolerance: f64) -> Vec<f64> {
    let gamma = model.discount();
    value_iteration(
        model.num_states(),
        model.num_actions(),
        tolerance,
        100_000,
        |v, s, a| {
            let future: f64 = model.transitions(s, a).iter().map(|&(t, p)| p * v[t]).sum();
            model.reward(s, a) + gamma * future
        },
    )
}
