//! One DESPOT search: trials from the root guided by the upper bound and the weighted
//! excess uncertainty, expansions that step every particle of a node with every action
//! along its scenario's stream and group the results by observation, and new nodes valued
//! by the default policy (its expected value where the problem computes one, else a
//! rollout) and the per-state upper bound.

use std::collections::HashMap;
use std::collections::hash_map::DefaultHasher;
use std::hash::BuildHasherDefault;

use super::streams::stream;
use super::tree::{QNode, Tree, VNode};
use crate::solvers::pomdp::bounds::{DefaultPolicy, Particle, UpperBound};
use crate::solvers::pomdp::model::GenerativeModel;

type ObsMap<O> = HashMap<O, usize, BuildHasherDefault<DefaultHasher>>;

/// Up to this many observation groups are searched linearly, beyond it by hash.
const LINEAR_GROUPS: usize = 8;

/// Particles grouped by the observation they produced.
type Groups<O, S> = Vec<(O, Vec<Particle<S>>)>;

/// The group id of a particle that reached a terminal state.
const ENDED: u32 = u32::MAX;

/// Splits `particles` by their group `ids` (from `groups` groups): group 0 stays in
/// `particles`, the others are returned in order, each in the particles' order, and the
/// [`ENDED`] ones are dropped.
fn split_groups<S: Clone>(
    particles: &mut Vec<Particle<S>>,
    ids: &[u32],
    groups: usize,
) -> Vec<Vec<Particle<S>>> {
    let mut others: Vec<Vec<Particle<S>>> = (1..groups).map(|_| Vec::new()).collect();
    for (p, &id) in particles.iter().zip(ids) {
        if id != ENDED && id > 0 {
            others[id as usize - 1].push(p.clone());
        }
    }
    let mut first = ids.iter();
    particles.retain(|_| first.next() == Some(&0));
    others
}

/// The distinct observations of one step in first-seen order, each one's index its group.
struct ObservationGroups<O> {
    observations: Vec<O>,
    index: ObsMap<O>,
}

impl<O> Default for ObservationGroups<O> {
    fn default() -> Self {
        ObservationGroups {
            observations: Vec::new(),
            index: ObsMap::default(),
        }
    }
}

impl<O: Eq + std::hash::Hash + Clone> ObservationGroups<O> {
    /// The group of `o`, a new one (numbered next) if it was not seen yet.
    #[inline]
    fn group(&mut self, o: O) -> usize {
        let found = if self.observations.len() <= LINEAR_GROUPS {
            self.observations.iter().position(|x| *x == o)
        } else {
            if self.index.is_empty() {
                let known = self.observations.iter().cloned().enumerate();
                self.index.extend(known.map(|(g, x)| (x, g)));
            }
            self.index.get(&o).copied()
        };
        found.unwrap_or_else(|| {
            if self.observations.len() > LINEAR_GROUPS {
                self.index.insert(o.clone(), self.observations.len());
            }
            self.observations.push(o);
            self.observations.len() - 1
        })
    }
}

/// One planning step's search: the problem, its bounds, the scenarios and the tree.
pub(super) struct Search<'a, M: GenerativeModel, P, U> {
    pub(super) model: &'a M,
    pub(super) policy: &'a P,
    pub(super) bound: &'a U,
    pub(super) actions: &'a [M::Action],
    pub(super) gamma: f64,
    pub(super) max_depth: usize,
    pub(super) rollout_depth: usize,
    pub(super) rollout_particles: usize,
    pub(super) unit: f64,
    /// [`scenario_seed`] of each scenario.
    pub(super) scenario_seeds: Vec<u64>,
    pub(super) tree: Tree<M::State, M::Observation>,
}

impl<M, P, U> Search<'_, M, P, U>
where
    M: GenerativeModel,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    /// Adds a belief node for `particles` at `depth`, valued by the default policy (or
    /// `known_lower`, its value already computed by the parent's rollout) and the upper
    /// bound.
    pub(super) fn add_vnode(
        &mut self,
        particles: Vec<Particle<M::State>>,
        depth: usize,
        parent: Option<usize>,
        known_lower: Option<f64>,
    ) -> usize {
        let weight = particles.len() as f64 * self.unit;
        let mut default_children = None;
        let (lower, upper) = if depth >= self.max_depth {
            (0.0, 0.0)
        } else {
            let m = self.rollout_particles.max(1);
            let expected = || {
                let steps = self.max_depth - depth;
                self.policy
                    .expected_value(self.model, &particles, steps)
                    .map(|v| v * self.unit)
            };
            let lower = if let Some(known) = known_lower {
                known
            } else if let Some(value) = expected() {
                value
            } else if particles.len() > m {
                self.rollout(&particles[..m], depth, self.rollout_depth) * particles.len() as f64
                    / m as f64
            } else if self.rollout_depth > self.max_depth {
                // Uncut rollouts from the children equal the parts of this one.
                let mut record = (0, Vec::new());
                let value = self.rollout_in(
                    &mut particles.clone(),
                    &mut Vec::new(),
                    depth,
                    self.rollout_depth,
                    Some(&mut record),
                );
                default_children = Some(record);
                value
            } else {
                self.rollout(&particles, depth, self.rollout_depth)
            };
            let upper: f64 = particles
                .iter()
                .map(|p| self.bound.value(self.model, &p.state))
                .sum::<f64>()
                * self.unit;
            (lower, upper.max(lower))
        };
        self.tree.vnodes.push(VNode {
            particles,
            depth,
            weight,
            lower,
            upper,
            default_lower: lower,
            default_children,
            children: Vec::new(),
            parent,
        });
        self.tree.vnodes.len() - 1
    }

    /// Steps every particle with action `a` at `depth`: the weighted reward and the
    /// surviving particles grouped by observation, in first-seen order.
    fn step_all(
        &self,
        particles: &[Particle<M::State>],
        a: usize,
        depth: usize,
    ) -> (f64, Groups<M::Observation, M::State>) {
        let mut first = particles.to_vec();
        let mut ids = Vec::new();
        let (reward, seen) = self.step_in_place(&mut first, a, depth, &mut ids);
        let others = split_groups(&mut first, &ids, seen.observations.len());
        let groups = (!first.is_empty())
            .then_some(first)
            .into_iter()
            .chain(others);
        (reward, seen.observations.into_iter().zip(groups).collect())
    }

    /// Steps every particle of `particles` with action `a` at `depth` where it stands:
    /// the weighted reward and the distinct observations, with each particle's group in
    /// `ids` ([`ENDED`] for one that reached a terminal state).
    fn step_in_place(
        &self,
        particles: &mut [Particle<M::State>],
        a: usize,
        depth: usize,
        ids: &mut Vec<u32>,
    ) -> (f64, ObservationGroups<M::Observation>) {
        let mut reward = 0.0;
        let mut seen = ObservationGroups::default();
        ids.clear();
        for p in particles.iter_mut() {
            let mut rng = stream(self.scenario_seeds[p.scenario as usize], depth);
            let step = self.model.step(&p.state, &self.actions[a], &mut rng);
            reward += step.reward;
            let id = if self.model.is_terminal(&step.next) {
                ENDED
            } else {
                seen.group(step.observation) as u32
            };
            ids.push(id);
            p.state = step.next;
        }
        (reward * self.unit, seen)
    }

    /// The default policy's value of a node's particles (weighted sum, from `depth`).
    fn rollout(&self, particles: &[Particle<M::State>], depth: usize, steps: usize) -> f64 {
        self.rollout_in(&mut particles.to_vec(), &mut Vec::new(), depth, steps, None)
    }

    /// [`Search::rollout`] stepping `particles` in place: they stay together while they
    /// share observations and are split into one set per observation when they do not.
    /// `ids` is scratch space for the particles' groups; `record`, if given, receives the
    /// first action and the value of each set it leads to.
    fn rollout_in(
        &self,
        particles: &mut Vec<Particle<M::State>>,
        ids: &mut Vec<u32>,
        depth: usize,
        steps: usize,
        record: Option<&mut (usize, Vec<f64>)>,
    ) -> f64 {
        if particles.is_empty() || depth >= self.max_depth {
            return 0.0;
        }
        if steps == 0 {
            let tail: f64 = particles
                .iter()
                .map(|p| self.policy.tail_value(self.model, &p.state))
                .sum();
            return tail * self.unit;
        }
        if let ([particle], None) = (particles.as_slice(), &record) {
            return self.rollout_one(particle.clone(), depth, steps);
        }
        let a = self.policy.action_at(self.model, particles, depth);
        let (reward, seen) = self.step_in_place(particles, a, depth, ids);
        // The first group stays in place, the others move out.
        let mut others = split_groups(particles, ids, seen.observations.len());
        let mut values = Vec::with_capacity(others.len() + 1);
        if !particles.is_empty() {
            values.push(self.rollout_in(particles, ids, depth + 1, steps - 1, None));
        }
        for g in &mut others {
            values.push(self.rollout_in(g, ids, depth + 1, steps - 1, None));
        }
        let future = values.iter().fold(0.0, |sum, v| sum + v);
        if let Some(r) = record {
            *r = (a, values);
        }
        reward + self.gamma * future
    }

    /// [`Search::rollout_in`] of a single particle, which no observation can split: the
    /// same value, summed in the same order, from steps that sample no observation.
    fn rollout_one(&self, mut particle: Particle<M::State>, depth: usize, steps: usize) -> f64 {
        let mut rewards = Vec::with_capacity(steps.min(self.max_depth - depth));
        let mut end = 0.0;
        for d in depth..self.max_depth {
            if rewards.len() == steps {
                end = self.policy.tail_value(self.model, &particle.state) * self.unit;
                break;
            }
            let a = self
                .policy
                .action_at(self.model, std::slice::from_ref(&particle), d);
            let mut rng = stream(self.scenario_seeds[particle.scenario as usize], d);
            let (next, reward) =
                self.model
                    .step_unobserved(&particle.state, &self.actions[a], &mut rng);
            rewards.push(reward * self.unit);
            if self.model.is_terminal(&next) {
                break;
            }
            particle.state = next;
        }
        rewards
            .iter()
            .rev()
            .fold(end, |future, reward| reward + self.gamma * future)
    }

    fn expand(&mut self, v: usize) {
        let depth = self.tree.vnodes[v].depth;
        let particles = std::mem::take(&mut self.tree.vnodes[v].particles);
        let known = self.tree.vnodes[v].default_children.take();
        let mut children = Vec::with_capacity(self.actions.len());
        for a in 0..self.actions.len() {
            let (reward, groups) = self.step_all(&particles, a, depth);
            let lowers = known
                .as_ref()
                .filter(|(default, values)| *default == a && values.len() == groups.len())
                .map(|(_, values)| values);
            let q = self.tree.qnodes.len();
            self.tree.qnodes.push(QNode {
                parent: v,
                reward,
                children: Vec::new(),
                lower: 0.0,
                upper: 0.0,
            });
            let mut kids = Vec::with_capacity(groups.len());
            for (i, (o, g)) in groups.into_iter().enumerate() {
                let lower = lowers.map(|l| l[i]);
                kids.push((o, self.add_vnode(g, depth + 1, Some(q), lower)));
            }
            self.tree.qnodes[q].children = kids;
            self.tree.update_qnode(q);
            children.push(q);
        }
        self.tree.vnodes[v].particles = particles;
        self.tree.vnodes[v].children = children;
        self.tree.update_vnode(v);
    }

    /// One trial: down from the root along the best upper bound and the largest weighted
    /// excess uncertainty, expanding the nodes it reaches that have no children yet, then
    /// the bounds back up along its path.
    pub(super) fn trial(&mut self, xi: f64) {
        let mut v = 0;
        loop {
            if self.tree.vnodes[v].depth >= self.max_depth {
                break;
            }
            if self.tree.vnodes[v].children.is_empty() {
                self.expand(v);
            }
            let root_gap = self.tree.vnodes[0].upper - self.tree.vnodes[0].lower;
            let best_q = self.tree.vnodes[v].children.iter().copied().fold(
                None,
                |best: Option<usize>, q| match best {
                    Some(b) if self.tree.qnodes[b].upper >= self.tree.qnodes[q].upper => Some(b),
                    _ => Some(q),
                },
            );
            let Some(q) = best_q else { break };
            let mut next: Option<(usize, f64)> = None;
            for &(_, c) in &self.tree.qnodes[q].children {
                let node = &self.tree.vnodes[c];
                let weu = self.gamma.powi(node.depth as i32) * (node.upper - node.lower)
                    - xi * node.weight * root_gap;
                if weu > 0.0 && next.is_none_or(|(_, w)| weu > w) {
                    next = Some((c, weu));
                }
            }
            match next {
                Some((c, _)) => v = c,
                None => break,
            }
        }
        self.tree.backup(v);
    }
}
