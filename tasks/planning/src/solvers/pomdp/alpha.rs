//! The lower bound of the offline solver: a set of alpha vectors, each the value of a
//! conditional plan that starts with its action. The value of a belief is the best dot
//! product; the policy takes the action of the best vector.

use super::belief::DiscreteBelief;
use super::model::DiscreteModel;

/// One alpha vector: the values per state of a plan that starts with `action`.
#[derive(Debug, Clone, PartialEq)]
pub struct AlphaVector {
    /// The first action of the plan.
    pub action: usize,
    /// Value per state.
    pub values: Vec<f64>,
}

/// A set of alpha vectors: a piecewise-linear convex lower bound of the optimal value.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AlphaSet {
    vectors: Vec<AlphaVector>,
}

impl AlphaSet {
    /// The bound of the blind policies: one vector per action, the exact value of repeating
    /// that action forever (a valid lower bound).
    pub fn blind<M: DiscreteModel + ?Sized>(model: &M) -> Self {
        let ns = model.num_states();
        let gamma = model.discount();
        let vectors = (0..model.num_actions())
            .map(|a| {
                let min_r = (0..ns)
                    .map(|s| model.reward(s, a))
                    .fold(f64::INFINITY, f64::min);
                let mut v = vec![min_r / (1.0 - gamma).max(1e-9); ns];
                if gamma >= 1.0 {
                    v.fill(min_r);
                }
                for _ in 0..10_000 {
                    let mut delta = 0.0f64;
                    for s in 0..ns {
                        let next: f64 =
                            model.transitions(s, a).iter().map(|&(t, p)| p * v[t]).sum();
                        let nv = model.reward(s, a) + gamma * next;
                        delta = delta.max((nv - v[s]).abs());
                        v[s] = nv;
                    }
                    if delta < 1e-10 {
                        break;
                    }
                }
                AlphaVector {
                    action: a,
                    values: v,
                }
            })
            .collect();
        AlphaSet { vectors }
    }

    /// The set holding exactly `vectors`.
    pub fn from_vectors(vectors: Vec<AlphaVector>) -> Self {
        AlphaSet { vectors }
    }

    /// The vectors.
    pub fn vectors(&self) -> &[AlphaVector] {
        &self.vectors
    }

    /// Number of vectors.
    pub fn len(&self) -> usize {
        self.vectors.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.vectors.is_empty()
    }

    /// The index and value of the best vector at the (possibly unnormalized) sparse belief.
    pub fn best_sparse(&self, belief: &[(usize, f64)]) -> (usize, f64) {
        let mut best = (0, f64::NEG_INFINITY);
        for (i, alpha) in self.vectors.iter().enumerate() {
            let v: f64 = belief.iter().map(|&(s, p)| p * alpha.values[s]).sum();
            if v > best.1 {
                best = (i, v);
            }
        }
        best
    }

    /// The index and value of the best vector at `belief`.
    pub fn best(&self, belief: &DiscreteBelief) -> (usize, f64) {
        self.best_sparse(belief.entries())
    }

    /// The lower bound at `belief`.
    pub fn value(&self, belief: &DiscreteBelief) -> f64 {
        self.best(belief).1
    }

    /// The policy's action at `belief`.
    pub fn action(&self, belief: &DiscreteBelief) -> usize {
        self.vectors[self.best(belief).0].action
    }

    /// Adds a vector.
    pub fn push(&mut self, alpha: AlphaVector) {
        self.vectors.push(alpha);
    }

    /// Keeps only the vectors that are best at one of `beliefs` or were among the last
    /// `keep_recent` added (passive pruning, as in HSVI2 and SARSOP).
    pub fn prune(&mut self, beliefs: &[DiscreteBelief], keep_recent: usize) {
        let n = self.vectors.len();
        let mut used = vec![false; n];
        for b in beliefs {
            used[self.best(b).0] = true;
        }
        for u in used.iter_mut().skip(n.saturating_sub(keep_recent)) {
            *u = true;
        }
        let mut i = 0;
        self.vectors.retain(|_| {
            i += 1;
            used[i - 1]
        });
    }
}
