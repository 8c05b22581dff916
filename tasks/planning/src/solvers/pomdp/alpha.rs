//! The lower bound of the offline solver: a set of alpha vectors, each the value of a
//! conditional plan that starts with its action. The value of a belief is the best dot
//! product; the policy takes the action of the best vector. Each vector has an id, in the
//! order of addition, so that a belief's cached best vector ([`LowerCache`]) is brought up
//! to date by looking only at the vectors added since.

use std::collections::BTreeSet;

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
    /// The id of each vector, increasing along `vectors`.
    ids: Vec<u64>,
    next_id: u64,
}

/// The lower bound at one belief as last computed: the best vector among those with an id
/// below `seen`, and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowerCache {
    /// The best vector's value at the belief.
    pub value: f64,
    /// The best vector's id.
    pub best: u64,
    /// Vectors with ids below this have been looked at.
    pub seen: u64,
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
        Self::from_vectors(vectors)
    }

    /// The set holding exactly `vectors`.
    pub fn from_vectors(vectors: Vec<AlphaVector>) -> Self {
        let n = vectors.len() as u64;
        AlphaSet {
            vectors,
            ids: (0..n).collect(),
            next_id: n,
        }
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

    /// The id of the vector at `index`.
    pub fn id(&self, index: usize) -> u64 {
        self.ids[index]
    }

    /// The index of the vector with `id`, `None` once it was removed.
    pub fn index_of(&self, id: u64) -> Option<usize> {
        self.ids.binary_search(&id).ok()
    }

    /// Adds a vector and returns its id. The vectors it dominates pointwise (at most its
    /// value in every state) are removed: no belief needs them any more.
    pub fn push(&mut self, alpha: AlphaVector) -> u64 {
        let keep: Vec<bool> = self
            .vectors
            .iter()
            .map(|old| old.values.iter().zip(&alpha.values).any(|(o, n)| o > n))
            .collect();
        self.retain(&keep);
        let id = self.next_id;
        self.next_id += 1;
        self.vectors.push(alpha);
        self.ids.push(id);
        id
    }

    fn retain(&mut self, keep: &[bool]) {
        if keep.contains(&false) {
            let mut k = keep.iter();
            self.vectors
                .retain(|_| *k.next().expect("one flag per vector"));
            let mut k = keep.iter();
            self.ids.retain(|_| *k.next().expect("one flag per vector"));
        }
    }

    /// The cache of `belief` computed over every vector.
    pub fn cache(&self, belief: &DiscreteBelief) -> LowerCache {
        let (i, value) = self.best(belief);
        LowerCache {
            value,
            best: self.ids[i],
            seen: self.next_id,
        }
    }

    /// Brings `cache`, of `belief`, up to date with the vectors added since it was last
    /// computed. A later vector of equal value takes the place of the cached one (which
    /// may have been removed as dominated by it).
    pub fn refresh(&self, belief: &DiscreteBelief, cache: &mut LowerCache) {
        if cache.seen == self.next_id {
            return;
        }
        let start = self.ids.partition_point(|&id| id < cache.seen);
        for (alpha, &id) in self.vectors[start..].iter().zip(&self.ids[start..]) {
            let v = belief.dot(&alpha.values);
            if v >= cache.value {
                *cache = LowerCache {
                    value: v,
                    best: id,
                    seen: cache.seen,
                };
            }
        }
        cache.seen = self.next_id;
    }

    /// Keeps only the vectors whose ids are in `used` (passive pruning, as in HSVI2 and
    /// SARSOP: the caller names the vectors best at the beliefs it sampled).
    pub fn retain_ids(&mut self, used: &BTreeSet<u64>) {
        let keep: Vec<bool> = self.ids.iter().map(|id| used.contains(id)).collect();
        self.retain(&keep);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vector(action: usize, values: &[f64]) -> AlphaVector {
        AlphaVector {
            action,
            values: values.to_vec(),
        }
    }

    #[test]
    fn a_new_vector_removes_those_it_dominates_pointwise() {
        let mut set = AlphaSet::from_vectors(vec![
            vector(0, &[1.0, 0.0]),
            vector(1, &[0.0, 1.0]),
            vector(2, &[0.4, 0.4]),
        ]);
        let id = set.push(vector(3, &[0.5, 0.5]));
        assert_eq!(id, 3);
        let actions: Vec<usize> = set.vectors().iter().map(|a| a.action).collect();
        assert_eq!(actions, [0, 1, 3]);
        assert_eq!(set.index_of(2), None);
        assert_eq!(set.index_of(3), Some(2));
        // Equal in one state and above in the other still dominates.
        set.push(vector(4, &[1.0, 0.1]));
        let actions: Vec<usize> = set.vectors().iter().map(|a| a.action).collect();
        assert_eq!(actions, [1, 3, 4]);
    }

    #[test]
    fn a_refreshed_cache_names_the_best_vector_of_the_set() {
        let b = DiscreteBelief::from_dense(&[0.5, 0.5]).unwrap();
        let mut set = AlphaSet::from_vectors(vec![vector(0, &[1.0, 0.0])]);
        let mut cache = set.cache(&b);
        set.push(vector(1, &[0.0, 0.9]));
        set.push(vector(2, &[0.8, 0.8]));
        set.refresh(&b, &mut cache);
        assert_eq!(cache, set.cache(&b));
        assert_eq!(set.vectors()[set.index_of(cache.best).unwrap()].action, 2);
        // The cached vector dominated by a later one of the same value gives way to it.
        set.push(vector(3, &[0.8, 0.8]));
        set.refresh(&b, &mut cache);
        assert_eq!(cache.best, 3);
        assert!(set.index_of(cache.best).is_some());
        let used = [cache.best].into_iter().collect();
        set.retain_ids(&used);
        assert_eq!(set.len(), 1);
    }
}
