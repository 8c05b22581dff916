//! Problem interfaces, kept apart from the solvers: an explicit model over indexed states,
//! actions and observations, and a generative model over the problem's own types.

use std::fmt::Debug;
use std::hash::Hash;

use rand::Rng;

/// A POMDP given explicitly: states, actions and observations are the indices `0..n`, the
/// transition and observation functions are sparse distributions and the reward is the
/// expected immediate reward of an action in a state.
pub trait DiscreteModel {
    /// Number of states.
    fn num_states(&self) -> usize;
    /// Number of actions.
    fn num_actions(&self) -> usize;
    /// Number of observations.
    fn num_observations(&self) -> usize;
    /// Discount factor in `[0, 1)`.
    fn discount(&self) -> f64;
    /// The successors `(s', T(s, a, s'))` of state `s` under action `a`, probabilities > 0.
    fn transitions(&self, state: usize, action: usize) -> &[(usize, f64)];
    /// The observations `(o, O(a, s', o))` after action `a` ends in state `s'`.
    fn observations(&self, action: usize, next_state: usize) -> &[(usize, f64)];
    /// Expected immediate reward of `action` in `state`.
    fn reward(&self, state: usize, action: usize) -> f64;
    /// The initial belief, one probability per state.
    fn initial_belief(&self) -> &[f64];
    /// A human-readable name of an action (its index unless the model names it).
    fn action_name(&self, action: usize) -> String {
        action.to_string()
    }
    /// A human-readable name of an observation (its index unless the model names it).
    fn observation_name(&self, observation: usize) -> String {
        observation.to_string()
    }
}

/// The outcome of one simulated step of a [`GenerativeModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct Step<S, O> {
    /// The sampled next state.
    pub next: S,
    /// The sampled observation.
    pub observation: O,
    /// The reward of the step.
    pub reward: f64,
}

/// A POMDP given as a simulator over its own state, action and observation types. States may
/// be continuous; all randomness comes from the caller's generator.
pub trait GenerativeModel {
    /// A world state.
    type State: Clone + Debug;
    /// An action.
    type Action: Clone + Debug + PartialEq;
    /// An observation; equal observations are merged in search trees.
    type Observation: Clone + Debug + Eq + Hash;
    /// Discount factor in `[0, 1)`.
    fn discount(&self) -> f64;
    /// The actions available in every state, in a fixed order.
    fn actions(&self) -> Vec<Self::Action>;
    /// Samples a state from the initial belief.
    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> Self::State;
    /// Samples the next state, observation and reward of `action` in `state`.
    fn step<R: Rng + ?Sized>(
        &self,
        state: &Self::State,
        action: &Self::Action,
        rng: &mut R,
    ) -> Step<Self::State, Self::Observation>;
    /// The next state and reward of [`Self::step`] for the same random numbers, for a
    /// caller that needs no observation (a rollout of a single scenario, which no
    /// observation can split). A model overrides it only to skip sampling the observation;
    /// it must return what `step` returns, and `rng` may be left elsewhere than `step`
    /// leaves it.
    fn step_unobserved<R: Rng + ?Sized>(
        &self,
        state: &Self::State,
        action: &Self::Action,
        rng: &mut R,
    ) -> (Self::State, f64) {
        let step = self.step(state, action, rng);
        (step.next, step.reward)
    }
    /// Whether `state` ends the episode (no further rewards).
    fn is_terminal(&self, _state: &Self::State) -> bool {
        false
    }
}

/// A generative model that can also weigh an observation: the probability (or density) of
/// observing `observation` when `action` has led to `next`. Particle filters need it.
pub trait ObservationLikelihood: GenerativeModel {
    /// `P(observation | action, next)`.
    fn observation_likelihood(
        &self,
        action: &Self::Action,
        next: &Self::State,
        observation: &Self::Observation,
    ) -> f64;
}

/// Samples an index from a sparse distribution given as `(index, probability)` pairs.
pub(crate) fn sample_sparse<R: Rng + ?Sized>(dist: &[(usize, f64)], rng: &mut R) -> usize {
    let u = uniform01(rng);
    let mut acc = 0.0;
    for &(i, p) in dist {
        acc += p;
        if u < acc {
            return i;
        }
    }
    dist.last().map_or(0, |&(i, _)| i)
}

/// A uniform number in `[0, 1)` from 53 random bits.
pub(crate) fn uniform01<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}
