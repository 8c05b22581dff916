//! The online planner: DESPOT (Somani et al. 2013; Ye et al. 2017) over a generative model.
//! Each step samples scenarios (a start state plus a random stream per depth) from the
//! particle belief, grows a sparse belief tree by trials guided by the upper bound and the
//! weighted excess uncertainty, initializes new nodes with a default policy's value (lower
//! bound: a rollout along the scenarios' streams, or the policy's expected value where the
//! problem computes one) and a per-state upper bound, and returns the root action with the
//! best lower bound.
//! With a fixed number of trials instead of a time budget the result depends only on the
//! seed.

use std::collections::HashMap;
use std::collections::hash_map::DefaultHasher;
use std::convert::Infallible;
use std::hash::BuildHasherDefault;
use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand::rand_core::TryRng;
use rand_chacha::ChaCha8Rng;

use super::bounds::{DefaultPolicy, Particle, UpperBound};
use super::model::GenerativeModel;
use super::particles::ParticleBelief;

/// How much search each step gets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchBudget {
    /// Trials until this much wall-clock time has passed (at least one trial).
    Time(Duration),
    /// Trials until the planning thread has used this much CPU time (at least one trial):
    /// the same search effort as [`SearchBudget::Time`] on an idle core, but not shortened
    /// when other processes share the core, so benchmarks on a busy machine stay fair.
    ThreadTime(Duration),
    /// Exactly this many trials (deterministic for a fixed seed).
    Trials(usize),
}

/// Settings of DESPOT.
#[derive(Debug, Clone, PartialEq)]
pub struct DespotConfig {
    /// Number of sampled scenarios K.
    pub scenarios: usize,
    /// Depth of the tree D.
    pub max_depth: usize,
    /// Search effort per step.
    pub budget: SearchBudget,
    /// Target gap fraction xi of the weighted excess uncertainty.
    pub xi: f64,
    /// Seed of the planner's random numbers.
    pub seed: u64,
    /// Steps of a default-policy rollout at most; the rest is valued by
    /// [`DefaultPolicy::tail_value`]. This and the next setting concern rollouts, which
    /// run only for a policy without [`DefaultPolicy::expected_value`].
    pub rollout_depth: usize,
    /// A new node's default-policy value is estimated from at most this many of its
    /// particles (the first ones, in scenario order), scaled to all of them.
    pub rollout_particles: usize,
    /// Regularization constant lambda (AR-DESPOT, Ye et al. 2017): a belief node's bounds
    /// take the better of its default policy and its best action minus lambda (in
    /// discounted reward averaged over scenarios, so scaled to the node's depth), which
    /// both the search and the root's choice follow, so that small scenario sets are not
    /// overfitted; 0 is plain DESPOT.
    pub lambda: f64,
}

impl Default for DespotConfig {
    fn default() -> Self {
        DespotConfig {
            scenarios: 500,
            max_depth: 90,
            budget: SearchBudget::Time(Duration::from_millis(1000)),
            xi: 0.95,
            seed: 0,
            rollout_depth: usize::MAX,
            rollout_particles: usize::MAX,
            lambda: 0.0,
        }
    }
}

/// What one planning step found.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOutcome<A> {
    /// The chosen action.
    pub action: A,
    /// Its index in the model's action list.
    pub action_index: usize,
    /// Lower bound of the root (average over scenarios).
    pub lower: f64,
    /// Upper bound of the root (average over scenarios).
    pub upper: f64,
    /// Number of trials run.
    pub trials: usize,
    /// Number of belief nodes in the tree.
    pub nodes: usize,
    /// Lower and upper bound of each root action (average over scenarios).
    pub action_bounds: Vec<(f64, f64)>,
}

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

struct VNode<S> {
    particles: Vec<Particle<S>>,
    depth: usize,
    weight: f64,
    lower: f64,
    upper: f64,
    default_lower: f64,
    /// The default policy's first action from this node and the rollout values of the
    /// nodes it leads to (in observation first-seen order), when they are exactly what
    /// those nodes' own rollouts would give.
    default_children: Option<(usize, Vec<f64>)>,
    children: Vec<usize>,
    parent: Option<usize>,
}

struct QNode<O> {
    parent: usize,
    reward: f64,
    children: Vec<(O, usize)>,
    lower: f64,
    upper: f64,
}

/// The DESPOT planner for model `M` with default policy `P` and upper bound `U`.
#[derive(Debug)]
pub struct Despot<M: GenerativeModel, P, U> {
    config: DespotConfig,
    policy: P,
    upper: U,
    actions: Vec<M::Action>,
    rng: ChaCha8Rng,
}

struct Search<'a, M: GenerativeModel, P, U> {
    model: &'a M,
    policy: &'a P,
    bound: &'a U,
    actions: &'a [M::Action],
    gamma: f64,
    max_depth: usize,
    rollout_depth: usize,
    rollout_particles: usize,
    unit: f64,
    lambda: f64,
    /// [`scenario_seed`] of each scenario.
    scenario_seeds: Vec<u64>,
    vnodes: Vec<VNode<M::State>>,
    qnodes: Vec<QNode<M::Observation>>,
}

/// The CPU time the calling thread has used, if the system tells it (then budgets in CPU
/// time fall back to wall-clock time).
fn thread_cpu_time() -> Option<Duration> {
    nix::time::clock_gettime(nix::time::ClockId::CLOCK_THREAD_CPUTIME_ID)
        .ok()
        .map(Duration::from)
}

fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random stream of one scenario at one depth (SplitMix64): the same whatever the
/// branch, and cheap to create for every particle step.
#[derive(Debug, Clone)]
struct ScenarioStream(u64);

impl TryRng for ScenarioStream {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        Ok(mix(self.0))
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let bytes = self.try_next_u64()?.to_le_bytes();
            chunk.copy_from_slice(&bytes[..chunk.len()]);
        }
        Ok(())
    }
}

/// The seed of one scenario's streams.
fn scenario_seed(seed: u64, scenario: usize) -> u64 {
    mix(seed ^ scenario as u64)
}

/// The stream of the scenario whose seed is `scenario_seed` at `depth`.
fn stream(scenario_seed: u64, depth: usize) -> ScenarioStream {
    ScenarioStream(mix(scenario_seed ^ depth as u64))
}

impl<M, P, U> Despot<M, P, U>
where
    M: GenerativeModel,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    /// A planner for `model`.
    pub fn new(model: &M, config: DespotConfig, policy: P, upper: U) -> Self {
        let rng = ChaCha8Rng::seed_from_u64(config.seed);
        Despot {
            actions: model.actions(),
            config,
            policy,
            upper,
            rng,
        }
    }

    /// Plans one step from `belief`.
    pub fn plan(&mut self, model: &M, belief: &ParticleBelief<M::State>) -> PlanOutcome<M::Action> {
        let start = Instant::now();
        let start_cpu = thread_cpu_time();
        let k = self.config.scenarios.max(1);
        let seed = rand::Rng::next_u64(&mut self.rng);
        let particles: Vec<Particle<M::State>> = (0..k)
            .map(|i| Particle {
                state: belief.sample(&mut self.rng).clone(),
                scenario: i as u32,
            })
            .collect();
        let mut search = Search {
            model,
            policy: &self.policy,
            bound: &self.upper,
            actions: &self.actions,
            gamma: model.discount(),
            max_depth: self.config.max_depth,
            rollout_depth: self.config.rollout_depth,
            rollout_particles: self.config.rollout_particles,
            unit: 1.0 / k as f64,
            lambda: self.config.lambda,
            scenario_seeds: (0..k).map(|i| scenario_seed(seed, i)).collect(),
            vnodes: Vec::new(),
            qnodes: Vec::new(),
        };
        search.add_vnode(particles, 0, None, None);
        let mut trials = 0;
        loop {
            let done = match self.config.budget {
                SearchBudget::Time(t) => trials > 0 && start.elapsed() >= t,
                SearchBudget::ThreadTime(t) => match (start_cpu, thread_cpu_time()) {
                    (Some(a), Some(b)) => trials > 0 && b.saturating_sub(a) >= t,
                    _ => trials > 0 && start.elapsed() >= t,
                },
                SearchBudget::Trials(n) => trials >= n.max(1),
            };
            if done {
                break;
            }
            search.trial(self.config.xi);
            trials += 1;
            let root = &search.vnodes[0];
            if root.upper - root.lower <= 1e-9 {
                break;
            }
        }
        let root = &search.vnodes[0];
        let best = root
            .children
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (a, &q)| {
                let l = search.qnodes[q].lower;
                if l > best.1 { (a, l) } else { best }
            })
            .0;
        PlanOutcome {
            action: self.actions[best].clone(),
            action_index: best,
            lower: root.lower,
            upper: root.upper,
            trials,
            nodes: search.vnodes.len(),
            action_bounds: root
                .children
                .iter()
                .map(|&q| (search.qnodes[q].lower, search.qnodes[q].upper))
                .collect(),
        }
    }
}

impl<M, P, U> Search<'_, M, P, U>
where
    M: GenerativeModel,
    P: DefaultPolicy<M>,
    U: UpperBound<M>,
{
    fn add_vnode(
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
        self.vnodes.push(VNode {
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
        self.vnodes.len() - 1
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
        let a = self.policy.action(self.model, particles);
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

    fn expand(&mut self, v: usize) {
        let depth = self.vnodes[v].depth;
        let particles = std::mem::take(&mut self.vnodes[v].particles);
        let known = self.vnodes[v].default_children.take();
        let mut children = Vec::with_capacity(self.actions.len());
        for a in 0..self.actions.len() {
            let (reward, groups) = self.step_all(&particles, a, depth);
            let lowers = known
                .as_ref()
                .filter(|(default, values)| *default == a && values.len() == groups.len())
                .map(|(_, values)| values);
            let q = self.qnodes.len();
            self.qnodes.push(QNode {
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
            self.qnodes[q].children = kids;
            self.update_qnode(q);
            children.push(q);
        }
        self.vnodes[v].particles = particles;
        self.vnodes[v].children = children;
        self.update_vnode(v);
    }

    fn update_qnode(&mut self, q: usize) {
        let (mut lower, mut upper) = (0.0, 0.0);
        for &(_, c) in &self.qnodes[q].children {
            lower += self.vnodes[c].lower;
            upper += self.vnodes[c].upper;
        }
        let node = &mut self.qnodes[q];
        node.lower = node.reward + self.gamma * lower;
        node.upper = node.reward + self.gamma * upper;
    }

    fn update_vnode(&mut self, v: usize) {
        if self.vnodes[v].children.is_empty() {
            return;
        }
        let penalty = if self.lambda > 0.0 {
            self.lambda / self.gamma.powi(self.vnodes[v].depth as i32)
        } else {
            0.0
        };
        let mut lower = self.vnodes[v].default_lower;
        let mut upper = f64::NEG_INFINITY;
        for &q in &self.vnodes[v].children {
            lower = lower.max(self.qnodes[q].lower - penalty);
            upper = upper.max(self.qnodes[q].upper - penalty);
        }
        let node = &mut self.vnodes[v];
        node.lower = lower;
        node.upper = upper.max(lower);
    }

    fn trial(&mut self, xi: f64) {
        let mut v = 0;
        loop {
            if self.vnodes[v].depth >= self.max_depth {
                break;
            }
            if self.vnodes[v].children.is_empty() {
                self.expand(v);
            }
            let root_gap = self.vnodes[0].upper - self.vnodes[0].lower;
            let best_q =
                self.vnodes[v]
                    .children
                    .iter()
                    .copied()
                    .fold(None, |best: Option<usize>, q| match best {
                        Some(b) if self.qnodes[b].upper >= self.qnodes[q].upper => Some(b),
                        _ => Some(q),
                    });
            let Some(q) = best_q else { break };
            let mut next: Option<(usize, f64)> = None;
            for &(_, c) in &self.qnodes[q].children {
                let node = &self.vnodes[c];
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
        let mut current = Some(v);
        while let Some(node) = current {
            self.update_vnode(node);
            current = self.vnodes[node].parent.map(|q| {
                self.update_qnode(q);
                self.qnodes[q].parent
            });
        }
    }
}
