//! The interfaces through which an online planner bounds a problem's values, apart from
//! any planner (as DESPOT keeps its lower and upper bound interfaces apart from its
//! solver): the default policy that gives lower bounds, the per-state upper bound, and the
//! simple ones every problem can use. A problem implements them with its own heuristics
//! (see [`super::models`]); [`super::despot::Despot`] takes one of each.

use super::model::GenerativeModel;

/// A state of one sampled scenario: what a node of an online planner's tree holds, one per
/// scenario that reached it.
#[derive(Debug, Clone, PartialEq)]
pub struct Particle<S> {
    /// The state.
    pub state: S,
    /// The scenario it follows (its random streams).
    pub scenario: u32,
}

/// The default policy that initializes lower bounds: one action for a whole set of
/// particles (a node of the tree shares a history, so the policy may depend on the set but
/// not on a single hidden state).
pub trait DefaultPolicy<M: GenerativeModel> {
    /// The action (an index into `model.actions()`) for the particles of one node.
    fn action(&self, model: &M, particles: &[Particle<M::State>]) -> usize;

    /// The action for the particles of a node `depth` steps below the search's root (the
    /// length of the history since the root, which DESPOT's default policies also see).
    /// The default is [`Self::action`], whatever the depth.
    fn action_at(&self, model: &M, particles: &[Particle<M::State>], _depth: usize) -> usize {
        self.action(model, particles)
    }

    /// Called by a search with the root's scenarios before its first trial, so that a
    /// policy may take what it needs from the root belief (as DESPOT's history-mode policy
    /// does, `DefaultPolicy::belief`): where a node holds too few scenarios to stand for
    /// its belief (one scenario per node once observations are noisy), a policy that read
    /// the hidden state from the node's particles would act as if it knew that state, and
    /// its value would not bound any policy that can be run. The default does nothing.
    fn start_search(&mut self, _model: &M, _root: &[Particle<M::State>]) {}

    /// A lower bound of the value of `state` where a rollout is cut short (the value of
    /// some policy continuing from it). The default 0 is right only for models whose
    /// rewards are never negative.
    fn tail_value(&self, _model: &M, _state: &M::State) -> f64 {
        0.0
    }

    /// The policy's expected discounted reward from a node's particles over at most
    /// `steps` steps, summed over the particles, when the problem can compute it from the
    /// states alone (in expectation over the dynamics, as DESPOT's particle lower bounds
    /// do); a search can then value new nodes with it instead of rollouts along the
    /// particles' random streams. The default, `None`, keeps the rollouts.
    fn expected_value(
        &self,
        _model: &M,
        _particles: &[Particle<M::State>],
        _steps: usize,
    ) -> Option<f64> {
        None
    }
}

/// A per-state upper bound of the optimal value (from that state, discounted).
pub trait UpperBound<M: GenerativeModel> {
    /// An upper bound of the value of `state`.
    fn value(&self, model: &M, state: &M::State) -> f64;
}

/// The default policy that always takes the same action.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FixedAction(pub usize);

impl<M: GenerativeModel> DefaultPolicy<M> for FixedAction {
    fn action(&self, _model: &M, _particles: &[Particle<M::State>]) -> usize {
        self.0
    }
}

/// The same upper bound for every state, for example `max reward / (1 - discount)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantUpper(pub f64);

impl<M: GenerativeModel> UpperBound<M> for ConstantUpper {
    fn value(&self, _model: &M, _state: &M::State) -> f64 {
        self.0
    }
}

/// An upper bound looked up per state index (for models whose states are indices), for
/// example the MDP values of a table model.
#[derive(Debug, Clone, PartialEq)]
pub struct StateValues(pub Vec<f64>);

impl<M: GenerativeModel<State = usize>> UpperBound<M> for StateValues {
    fn value(&self, _model: &M, state: &usize) -> f64 {
        self.0[*state]
    }
}
