//! Discrete beliefs: sparse probability vectors over the states of a [`DiscreteModel`], with
//! the exact Bayes update.

use super::model::DiscreteModel;

/// A belief over the states of a discrete model, stored sparsely as `(state, probability)`
/// pairs sorted by state, probabilities positive and summing to 1.
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteBelief {
    entries: Vec<(usize, f64)>,
}

impl DiscreteBelief {
    /// The belief given by a dense probability vector (zeros dropped, renormalized).
    /// `None` when every probability is zero.
    pub fn from_dense(probabilities: &[f64]) -> Option<Self> {
        let entries = probabilities
            .iter()
            .enumerate()
            .filter(|&(_, &p)| p > 0.0)
            .map(|(s, &p)| (s, p))
            .collect();
        Self::normalized(entries)
    }

    fn normalized(mut entries: Vec<(usize, f64)>) -> Option<Self> {
        let total: f64 = entries.iter().map(|&(_, p)| p).sum();
        if total <= 0.0 || !total.is_finite() {
            return None;
        }
        for e in &mut entries {
            e.1 /= total;
        }
        Some(DiscreteBelief { entries })
    }

    /// The initial belief of `model`.
    pub fn initial<M: DiscreteModel + ?Sized>(model: &M) -> Self {
        Self::from_dense(model.initial_belief()).expect("a validated model has a start belief")
    }

    /// The `(state, probability)` pairs, sorted by state.
    pub fn entries(&self) -> &[(usize, f64)] {
        &self.entries
    }

    /// The probability of `state`.
    pub fn probability(&self, state: usize) -> f64 {
        self.entries
            .binary_search_by_key(&state, |&(s, _)| s)
            .map_or(0.0, |i| self.entries[i].1)
    }

    /// The dense vector of length `num_states`.
    pub fn to_dense(&self, num_states: usize) -> Vec<f64> {
        let mut v = vec![0.0; num_states];
        for &(s, p) in &self.entries {
            v[s] = p;
        }
        v
    }

    /// `sum_s b(s) v(s)`.
    pub fn dot(&self, values: &[f64]) -> f64 {
        self.entries.iter().map(|&(s, p)| p * values[s]).sum()
    }

    /// The largest absolute difference of a probability between two beliefs.
    pub fn max_difference(&self, other: &DiscreteBelief) -> f64 {
        let (mut i, mut j, mut d) = (0, 0, 0.0f64);
        let (a, b) = (&self.entries, &other.entries);
        while i < a.len() || j < b.len() {
            match (a.get(i), b.get(j)) {
                (Some(&(s, p)), Some(&(t, q))) if s == t => {
                    d = d.max((p - q).abs());
                    i += 1;
                    j += 1;
                }
                (Some(&(s, p)), Some(&(t, _))) if s < t => {
                    d = d.max(p);
                    i += 1;
                }
                (Some(&(_, p)), None) => {
                    d = d.max(p);
                    i += 1;
                }
                (_, Some(&(_, q))) => {
                    d = d.max(q);
                    j += 1;
                }
                (None, None) => break,
            }
        }
        d
    }

    /// Expected immediate reward of `action`.
    pub fn expected_reward<M: DiscreteModel + ?Sized>(&self, model: &M, action: usize) -> f64 {
        self.entries
            .iter()
            .map(|&(s, p)| p * model.reward(s, action))
            .sum()
    }

    /// The predicted distribution over next states after `action`, dense.
    pub fn predict<M: DiscreteModel + ?Sized>(&self, model: &M, action: usize) -> Vec<f64> {
        let mut next = vec![0.0; model.num_states()];
        for &(s, p) in &self.entries {
            for &(t, q) in model.transitions(s, action) {
                next[t] += p * q;
            }
        }
        next
    }

    /// For each observation with positive probability after `action`, its probability and
    /// the updated belief, ordered by observation.
    pub fn successors<M: DiscreteModel + ?Sized>(
        &self,
        model: &M,
        action: usize,
    ) -> Vec<(usize, f64, DiscreteBelief)> {
        let predicted = self.predict(model, action);
        let mut per_obs: Vec<Vec<(usize, f64)>> = vec![Vec::new(); model.num_observations()];
        for (t, &p) in predicted.iter().enumerate() {
            if p > 0.0 {
                for &(o, q) in model.observations(action, t) {
                    per_obs[o].push((t, p * q));
                }
            }
        }
        per_obs
            .into_iter()
            .enumerate()
            .filter_map(|(o, entries)| {
                let total: f64 = entries.iter().map(|&(_, p)| p).sum();
                Self::normalized(entries).map(|b| (o, total, b))
            })
            .collect()
    }

    /// The Bayes update after `action` and `observation`, with the observation's
    /// probability; `None` when the observation is impossible.
    pub fn update<M: DiscreteModel + ?Sized>(
        &self,
        model: &M,
        action: usize,
        observation: usize,
    ) -> Option<(f64, DiscreteBelief)> {
        let predicted = self.predict(model, action);
        let entries: Vec<(usize, f64)> = predicted
            .iter()
            .enumerate()
            .filter(|&(_, &p)| p > 0.0)
            .filter_map(|(t, &p)| {
                let q = model
                    .observations(action, t)
                    .iter()
                    .find(|&&(o, _)| o == observation)
                    .map_or(0.0, |&(_, q)| q);
                (q > 0.0).then_some((t, p * q))
            })
            .collect();
        let total: f64 = entries.iter().map(|&(_, p)| p).sum();
        Self::normalized(entries).map(|b| (total, b))
    }
}
