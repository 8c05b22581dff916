//! The upper bound of the offline solver: corner values (from the fast informed bound)
//! plus belief points, interpolated with the sawtooth rule of Hauskrecht (2000) as HSVI2
//! and SARSOP do.

use super::belief::DiscreteBelief;
use super::model::DiscreteModel;

/// A sawtooth upper bound over beliefs.
#[derive(Debug, Clone)]
pub struct SawtoothBound {
    corners: Vec<f64>,
    points: Vec<Point>,
    by_first_state: Vec<Vec<usize>>,
    dense: Vec<f64>,
}

#[derive(Debug, Clone)]
struct Point {
    belief: DiscreteBelief,
    value: f64,
    /// `value - corners . belief`, at most 0 for a useful point.
    delta: f64,
}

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
            points: Vec::new(),
            by_first_state: vec![Vec::new(); ns],
            dense: vec![0.0; ns],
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
        let entries = belief.entries();
        let base = belief.dot(&self.corners);
        for &(s, p) in entries {
            self.dense[s] = p;
        }
        let mut best = 0.0f64;
        for &(s, _) in entries {
            for &i in &self.by_first_state[s] {
                let point = &self.points[i];
                if point.delta >= best {
                    continue;
                }
                let mut ratio = f64::INFINITY;
                for &(t, q) in point.belief.entries() {
                    let r = self.dense[t] / q;
                    if r < ratio {
                        ratio = r;
                        if ratio == 0.0 {
                            break;
                        }
                    }
                }
                best = best.min(point.delta * ratio);
            }
        }
        for &(s, _) in entries {
            self.dense[s] = 0.0;
        }
        base + best
    }

    /// Records that the value at `belief` is at most `value`. Returns whether the bound
    /// became tighter there.
    pub fn add(&mut self, belief: DiscreteBelief, value: f64) -> bool {
        let current = self.value(&belief);
        if value >= current - 1e-12 {
            return false;
        }
        if let [(s, _)] = belief.entries() {
            self.corners[*s] = value;
            for p in &mut self.points {
                p.delta = p.value - p.belief.dot(&self.corners);
            }
            return true;
        }
        let delta = value - belief.dot(&self.corners);
        let first = belief.entries()[0].0;
        self.by_first_state[first].push(self.points.len());
        self.points.push(Point {
            belief,
            value,
            delta,
        });
        true
    }

    /// The belief points, for pruning the lower bound.
    pub fn beliefs(&self) -> impl Iterator<Item = &DiscreteBelief> {
        self.points.iter().map(|p| &p.belief)
    }
}
