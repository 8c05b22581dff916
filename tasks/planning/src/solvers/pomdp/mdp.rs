//! Values of the fully observable MDP underlying a discrete model: an upper bound of the
//! POMDP's value in every state, used by the online planner's bounds.

use super::model::DiscreteModel;

/// The optimal MDP value of every state, by value iteration to `tolerance`.
pub fn mdp_values<M: DiscreteModel + ?Sized>(model: &M, tolerance: f64) -> Vec<f64> {
    let (ns, na) = (model.num_states(), model.num_actions());
    let gamma = model.discount();
    let mut v = vec![0.0; ns];
    for _ in 0..100_000 {
        let mut delta = 0.0f64;
        for s in 0..ns {
            let best = (0..na)
                .map(|a| {
                    let future: f64 = model.transitions(s, a).iter().map(|&(t, p)| p * v[t]).sum();
                    model.reward(s, a) + gamma * future
                })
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
