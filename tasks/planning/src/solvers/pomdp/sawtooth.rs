//! The upper bound of the offline solver: corner values (from the fast informed bound)
//! plus belief points, interpolated with the sawtooth rule of Hauskrecht (2000) as HSVI2
//! and SARSOP do. Each point has an id, in the order of addition, so that a belief's cached
//! value ([`UpperCache`]) is brought up to date by looking only at the points added since
//! (while the corners stay as they were); points whose value the others already imply are
//! pruned, as ZMDP and SARSOP do.

use super::belief::DiscreteBelief;
use super::model::DiscreteModel;

/// A sawtooth upper bound over beliefs.
#[derive(Debug, Clone)]
pub struct SawtoothBound {
    corners: Vec<f64>,
    /// Counts the changes of `corners`.
    corner_version: u64,
    points: Vec<Point>,
    by_first_state: Vec<Vec<usize>>,
    dense: Vec<f64>,
    next_id: u64,
    /// The number of points after the last pruning.
    pruned_at: usize,
}

#[derive(Debug, Clone)]
struct Point {
    belief: DiscreteBelief,
    value: f64,
    /// `value - corners . belief`, at most 0 for a useful point.
    delta: f64,
    id: u64,
}

/// The upper bound at one belief as last computed: its value over the points with ids below
/// `seen` and the corners of `corner_version`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpperCache {
    /// The bound's value at the belief.
    pub value: f64,
    /// Points with ids below this have been looked at.
    pub seen: u64,
    /// The version of the corners the value was computed with.
    pub corner_version: u64,
}

/// A pruning removes the points whose value is not below what the other points give by at
/// least this much.
const PRUNE_EPSILON: f64 = 1e-10;

/// The fast informed bound `Q(s, a)` (Hauskrecht 2000), iterated to `tolerance`.
pub fn fast_informed_bound<M: DiscreteModel + ?Sized>(model: &M, tolerance: f64) -> Vec<Vec<f64>> {
    let (ns, na, no) = (
        model.num_states(),
        model.num_actions(),
        model.num_observations(),
    );
    let gamma = model.discount();
    let rmax = (0..ns)
        .flat_map(|s| (0..na).map(move |a| (s, a)))
        .map(|(s, a)| model.reward(s, a))
        .fold(f64::NEG_INFINITY, f64::max);
    let start = if gamma < 1.0 {
        rmax / (1.0 - gamma)
    } else {
        rmax * 1e6
    };
    let mut q = vec![vec![start; na]; ns];
    let mut per_obs = vec![vec![0.0; na]; no];
    let mut touched: Vec<usize> = Vec::new();
    for _ in 0..100_000 {
        let mut delta = 0.0f64;
        for s in 0..ns {
            for a in 0..na {
                touched.clear();
                for &(t, p) in model.transitions(s, a) {
                    for &(o, po) in model.observations(a, t) {
                        if !touched.contains(&o) {
                            touched.push(o);
                            per_obs[o].fill(0.0);
                        }
                        for (b, acc) in per_obs[o].iter_mut().enumerate() {
                            *acc += p * po * q[t][b];
                        }
                    }
                }
                let future: f64 = touched
                    .iter()
                    .map(|&o| per_obs[o].iter().copied().fold(f64::NEG_INFINITY, f64::max))
                    .sum();
                let nv = model.reward(s, a) + gamma * future;
                delta = delta.max((nv - q[s][a]).abs());
                q[s][a] = nv;
            }
        }
        if delta < tolerance {
            break;
        }
    }
    q
}

impl SawtoothBound {
    /// The bound whose corners are the fast informed bound of `model`.
    pub fn new<M: DiscreteModel + ?Sized>(model: &M) -> Self {
        let q = fast_informed_bound(model, 1e-9);
        let corners = q
            .iter()
            .map(|row| row.iter().copied().fold(f64::NEG_INFINITY, f64::max));
        Self::with_corners(corners.collect())
    }

    /// The bound with the given corner values and no belief points.
    pub fn with_corners(corners: Vec<f64>) -> Self {
        let ns = corners.len();
        SawtoothBound {
            corners,
            corner_version: 0,
            points: Vec::new(),
            by_first_state: vec![Vec::new(); ns],
            dense: vec![0.0; ns],
            next_id: 0,
            pruned_at: 0,
        }
    }

    /// Number of belief points (corners excluded).
    pub fn num_points(&self) -> usize {
        self.points.len()
    }

    /// The corner values.
    pub fn corners(&self) -> &[f64] {
        &self.corners
    }

    /// The upper bound at `belief`.
    pub fn value(&mut self, belief: &DiscreteBelief) -> f64 {
        self.cache(belief).value
    }

    /// The cache of `belief` computed over every point.
    pub fn cache(&mut self, belief: &DiscreteBelief) -> UpperCache {
        let base = belief.dot(&self.corners);
        let best = self.lowest_delta(belief, 0);
        UpperCache {
            value: base + best,
            seen: self.next_id,
            corner_version: self.corner_version,
        }
    }

    /// Brings `cache`, of `belief`, up to date: with the points added since it was last
    /// computed, or with every point when the corners changed since. The value never
    /// rises: both the cached and the new value are upper bounds (pruned points were valid
    /// ones), and so is the lower of the two.
    pub fn refresh(&mut self, belief: &DiscreteBelief, cache: &mut UpperCache) {
        if cache.corner_version != self.corner_version {
            let old = cache.value;
            *cache = self.cache(belief);
            cache.value = cache.value.min(old);
        } else if cache.seen != self.next_id {
            let base = belief.dot(&self.corners);
            let best = self.lowest_delta(belief, cache.seen);
            cache.value = cache.value.min(base + best);
            cache.seen = self.next_id;
        }
    }

    /// The lowest interpolated correction `delta * ratio` (at most 0) the points with ids
    /// from `since` on give at `belief`.
    fn lowest_delta(&mut self, belief: &DiscreteBelief, since: u64) -> f64 {
        let entries = belief.entries();
        for &(s, p) in entries {
            self.dense[s] = p;
        }
        let mut best = 0.0f64;
        let dense = &self.dense;
        let consider = |point: &Point, best: &mut f64| {
            if point.delta >= *best {
                return;
            }
            let mut ratio = f64::INFINITY;
            for &(t, q) in point.belief.entries() {
                let r = dense[t] / q;
                if r < ratio {
                    ratio = r;
                    // The ratio only falls, and the correction with it rises to 0.
                    if point.delta * ratio >= *best {
                        return;
                    }
                }
            }
            *best = best.min(point.delta * ratio);
        };
        let points = &self.points;
        for &(s, _) in entries {
            // A bucket lists its points in the order of their ids.
            let bucket = &self.by_first_state[s];
            let start = bucket.partition_point(|&i| points[i].id < since);
            for &i in &bucket[start..] {
                consider(&points[i], &mut best);
            }
        }
        for &(s, _) in entries {
            self.dense[s] = 0.0;
        }
        best
    }

    /// Records that the value at `belief` is at most `value`, which the caller found below
    /// the bound's value there, and returns the cache of `belief` afterwards.
    pub fn insert(&mut self, belief: DiscreteBelief, value: f64) -> UpperCache {
        if let [(s, _)] = belief.entries() {
            self.corners[*s] = value;
            self.corner_version += 1;
            for p in &mut self.points {
                p.delta = p.value - p.belief.dot(&self.corners);
            }
        } else {
            let delta = value - belief.dot(&self.corners);
            let first = belief.entries()[0].0;
            self.by_first_state[first].push(self.points.len());
            self.points.push(Point {
                belief,
                value,
                delta,
                id: self.next_id,
            });
            self.next_id += 1;
        }
        UpperCache {
            value,
            seen: self.next_id,
            corner_version: self.corner_version,
        }
    }

    /// Prunes the points once their number has grown by a tenth (and at least 10) since
    /// the last pruning: in order, a point goes when the points left without it give a
    /// value at its belief at most [`PRUNE_EPSILON`] above its own (ZMDP's and SARSOP's
    /// rule). The bound stays valid, and caches computed before stay valid bounds. Returns
    /// whether it pruned.
    pub fn prune(&mut self) -> bool {
        let due = (self.pruned_at + 10).max(self.pruned_at + self.pruned_at / 10);
        if self.points.len() <= due {
            return false;
        }
        for i in 0..self.points.len() {
            let own = self.points[i].delta;
            self.points[i].delta = 0.0;
            let belief = self.points[i].belief.clone();
            let others = self.lowest_delta(&belief, 0);
            if own < others - PRUNE_EPSILON {
                self.points[i].delta = own;
            }
        }
        self.points.retain(|p| p.delta < 0.0);
        for bucket in &mut self.by_first_state {
            bucket.clear();
        }
        for (i, p) in self.points.iter().enumerate() {
            self.by_first_state[p.belief.entries()[0].0].push(i);
        }
        self.pruned_at = self.points.len();
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn belief(dense: &[f64]) -> DiscreteBelief {
        DiscreteBelief::from_dense(dense).unwrap()
    }

    /// Beliefs over three states on a grid of tenths.
    fn grid() -> Vec<DiscreteBelief> {
        let mut out = Vec::new();
        for i in 0..=10 {
            for j in 0..=10 - i {
                let (a, b) = (i as f64 / 10.0, j as f64 / 10.0);
                out.push(belief(&[a, b, 1.0 - a - b]));
            }
        }
        out
    }

    fn bound_with_points() -> SawtoothBound {
        let mut bound = SawtoothBound::with_corners(vec![10.0, 8.0, 6.0]);
        for (k, b) in grid().into_iter().enumerate() {
            let current = bound.value(&b);
            let value = current - 0.5 - (k % 7) as f64 * 0.3;
            if b.entries().len() > 1 {
                bound.insert(b, value);
            }
        }
        bound
    }

    #[test]
    fn a_refreshed_cache_equals_the_value_over_every_point() {
        let mut bound = SawtoothBound::with_corners(vec![10.0, 8.0, 6.0]);
        let probe = belief(&[0.3, 0.3, 0.4]);
        let mut cache = bound.cache(&probe);
        for (k, b) in grid().into_iter().enumerate() {
            let value = bound.value(&b) - 0.25 * (k % 3) as f64 - 0.1;
            bound.insert(b, value);
            if k % 5 == 0 {
                bound.refresh(&probe, &mut cache);
                assert_eq!(cache.value, bound.value(&probe), "after point {k}");
            }
        }
        bound.refresh(&probe, &mut cache);
        assert_eq!(cache, bound.cache(&probe));
    }

    #[test]
    fn pruning_drops_implied_points_and_only_loosens_the_bound() {
        let mut bound = bound_with_points();
        let before: Vec<f64> = grid().iter().map(|b| bound.value(b)).collect();
        let n = bound.num_points();
        // A point the others imply: the value they give at its belief.
        let b = belief(&[0.25, 0.35, 0.4]);
        let implied = bound.value(&b);
        bound.insert(b.clone(), implied);
        assert!(bound.prune());
        assert!(bound.num_points() <= n, "{} > {n}", bound.num_points());
        assert!(bound.points.iter().all(|p| p.belief != b));
        for (g, v) in grid().iter().zip(&before) {
            assert!(bound.value(g) >= v - 1e-12, "{g:?}");
        }
        // At its own belief every point left is tighter than the others.
        for i in 0..bound.points.len() {
            let mut without = bound.clone();
            without.points.remove(i);
            without.by_first_state.iter_mut().for_each(Vec::clear);
            for (j, p) in without.points.iter().enumerate() {
                without.by_first_state[p.belief.entries()[0].0].push(j);
            }
            let p = &bound.points[i];
            assert!(p.value < without.value(&p.belief), "point {i}");
        }
        assert!(!bound.prune(), "not due again before the set grows");
    }

    #[test]
    fn a_corner_update_recomputes_caches() {
        let mut bound = bound_with_points();
        let probe = belief(&[0.2, 0.5, 0.3]);
        let mut cache = bound.cache(&probe);
        bound.insert(belief(&[0.0, 1.0, 0.0]), 2.0);
        bound.refresh(&probe, &mut cache);
        assert_eq!(cache, bound.cache(&probe));
        assert_eq!(bound.corners()[1], 2.0);
    }
}
