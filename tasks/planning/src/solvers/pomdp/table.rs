//! The table model: an explicit POMDP stored as sparse tables. It implements both the
//! explicit and the generative interface, and is what the `.pomdp` reader produces.

use rand::Rng;

use super::model::{
    DiscreteModel, GenerativeModel, ObservationLikelihood, Step, sample_sparse, uniform01,
};

/// Tolerance within which a distribution must sum to 1.
pub const SUM_TOLERANCE: f64 = 1e-6;

/// The labels of states, actions or observations: a bare count or a list of names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Labels {
    /// `n` unnamed items, referred to by index.
    Count(usize),
    /// Named items, in index order.
    Names(Vec<String>),
}

impl Labels {
    /// Number of items.
    pub fn len(&self) -> usize {
        match self {
            Labels::Count(n) => *n,
            Labels::Names(names) => names.len(),
        }
    }

    /// Whether there are no items.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The name of item `i` (its index when unnamed).
    pub fn name(&self, i: usize) -> String {
        match self {
            Labels::Count(_) => i.to_string(),
            Labels::Names(names) => names[i].clone(),
        }
    }

    /// The index of the item called `name`, or given by its number.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        if let Labels::Names(names) = self
            && let Some(i) = names.iter().position(|n| n == name)
        {
            return Some(i);
        }
        name.parse::<usize>().ok().filter(|&i| i < self.len())
    }
}

/// An explicit model is inconsistent.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A transition row does not sum to 1.
    #[error("transition probabilities of action {action} from state {state} sum to {sum}, not 1")]
    TransitionSum {
        /// The action's name.
        action: String,
        /// The start state's name.
        state: String,
        /// The actual sum.
        sum: f64,
    },
    /// An observation row does not sum to 1.
    #[error(
        "observation probabilities of action {action} in end state {state} sum to {sum}, not 1"
    )]
    ObservationSum {
        /// The action's name.
        action: String,
        /// The end state's name.
        state: String,
        /// The actual sum.
        sum: f64,
    },
    /// The initial belief does not sum to 1.
    #[error("start probabilities sum to {sum}, not 1")]
    StartSum {
        /// The actual sum.
        sum: f64,
    },
    /// A probability is negative or not finite, or an index or size is wrong.
    #[error("invalid model: {0}")]
    Invalid(String),
}

/// A POMDP stored as sparse tables, indexed `[action * num_states + state]`.
#[derive(Debug, Clone, PartialEq)]
pub struct TableModel {
    states: Labels,
    actions: Labels,
    observations: Labels,
    discount: f64,
    transitions: Vec<Vec<(usize, f64)>>,
    observation_table: Vec<Vec<(usize, f64)>>,
    rewards: Vec<f64>,
    initial: Vec<f64>,
}

/// The parts of a [`TableModel`] before validation. Tables are indexed
/// `[action * num_states + state]`; rewards are expected immediate rewards.
#[derive(Debug, Clone, PartialEq)]
pub struct TableParts {
    /// State labels.
    pub states: Labels,
    /// Action labels.
    pub actions: Labels,
    /// Observation labels.
    pub observations: Labels,
    /// Discount factor.
    pub discount: f64,
    /// Sparse rows `(s', p)` for each `(a, s)`.
    pub transitions: Vec<Vec<(usize, f64)>>,
    /// Sparse rows `(o, p)` for each `(a, s')`.
    pub observations_table: Vec<Vec<(usize, f64)>>,
    /// Expected reward for each `(a, s)`.
    pub rewards: Vec<f64>,
    /// Initial belief, one probability per state.
    pub initial: Vec<f64>,
}

fn tidy(row: &[(usize, f64)], n: usize) -> Result<Vec<(usize, f64)>, ModelError> {
    let mut dense = vec![0.0; n];
    for &(i, p) in row {
        if i >= n {
            return Err(ModelError::Invalid(format!(
                "index {i} out of range 0..{n}"
            )));
        }
        if !p.is_finite() || p < 0.0 {
            return Err(ModelError::Invalid(format!(
                "probability {p} is not in [0, 1]"
            )));
        }
        dense[i] += p;
    }
    Ok(dense
        .into_iter()
        .enumerate()
        .filter(|&(_, p)| p > 0.0)
        .collect())
}

impl TableModel {
    /// Validates the parts (every distribution sums to 1 within [`SUM_TOLERANCE`]) and builds
    /// the model, merging duplicate entries and dropping zeros.
    pub fn new(parts: TableParts) -> Result<Self, ModelError> {
        let (ns, na, no) = (
            parts.states.len(),
            parts.actions.len(),
            parts.observations.len(),
        );
        if ns == 0 || na == 0 || no == 0 {
            return Err(ModelError::Invalid(
                "states, actions and observations must be non-empty".into(),
            ));
        }
        if !(0.0..=1.0).contains(&parts.discount) {
            return Err(ModelError::Invalid(format!(
                "discount {} is not in [0, 1]",
                parts.discount
            )));
        }
        let len_ok = parts.transitions.len() == na * ns
            && parts.observations_table.len() == na * ns
            && parts.rewards.len() == na * ns
            && parts.initial.len() == ns;
        if !len_ok {
            return Err(ModelError::Invalid(
                "table sizes do not match the labels".into(),
            ));
        }
        let mut transitions = Vec::with_capacity(na * ns);
        let mut observation_table = Vec::with_capacity(na * ns);
        for a in 0..na {
            for s in 0..ns {
                let row = tidy(&parts.transitions[a * ns + s], ns)?;
                let sum: f64 = row.iter().map(|&(_, p)| p).sum();
                if (sum - 1.0).abs() > SUM_TOLERANCE {
                    return Err(ModelError::TransitionSum {
                        action: parts.actions.name(a),
                        state: parts.states.name(s),
                        sum,
                    });
                }
                transitions.push(row);
            }
            for s in 0..ns {
                let row = tidy(&parts.observations_table[a * ns + s], no)?;
                let sum: f64 = row.iter().map(|&(_, p)| p).sum();
                if (sum - 1.0).abs() > SUM_TOLERANCE {
                    return Err(ModelError::ObservationSum {
                        action: parts.actions.name(a),
                        state: parts.states.name(s),
                        sum,
                    });
                }
                observation_table.push(row);
            }
        }
        let sum: f64 = parts.initial.iter().sum();
        if parts.initial.iter().any(|p| !p.is_finite() || *p < 0.0)
            || (sum - 1.0).abs() > SUM_TOLERANCE
        {
            return Err(ModelError::StartSum { sum });
        }
        if parts.rewards.iter().any(|r| !r.is_finite()) {
            return Err(ModelError::Invalid("a reward is not finite".into()));
        }
        Ok(TableModel {
            states: parts.states,
            actions: parts.actions,
            observations: parts.observations,
            discount: parts.discount,
            transitions,
            observation_table,
            rewards: parts.rewards,
            initial: parts.initial,
        })
    }

    /// The state labels.
    pub fn state_labels(&self) -> &Labels {
        &self.states
    }

    /// The action labels.
    pub fn action_labels(&self) -> &Labels {
        &self.actions
    }

    /// The observation labels.
    pub fn observation_labels(&self) -> &Labels {
        &self.observations
    }

    /// The probability `T(s, a, s')`.
    pub fn transition(&self, state: usize, action: usize, next: usize) -> f64 {
        lookup(&self.transitions[action * self.states.len() + state], next)
    }

    /// The probability `O(a, s', o)`.
    pub fn observation(&self, action: usize, next: usize, observation: usize) -> f64 {
        lookup(
            &self.observation_table[action * self.states.len() + next],
            observation,
        )
    }
}

fn lookup(row: &[(usize, f64)], i: usize) -> f64 {
    row.iter().find(|&&(j, _)| j == i).map_or(0.0, |&(_, p)| p)
}

impl DiscreteModel for TableModel {
    fn num_states(&self) -> usize {
        self.states.len()
    }
    fn num_actions(&self) -> usize {
        self.actions.len()
    }
    fn num_observations(&self) -> usize {
        self.observations.len()
    }
    fn discount(&self) -> f64 {
        self.discount
    }
    fn transitions(&self, state: usize, action: usize) -> &[(usize, f64)] {
        &self.transitions[action * self.states.len() + state]
    }
    fn observations(&self, action: usize, next_state: usize) -> &[(usize, f64)] {
        &self.observation_table[action * self.states.len() + next_state]
    }
    fn reward(&self, state: usize, action: usize) -> f64 {
        self.rewards[action * self.states.len() + state]
    }
    fn initial_belief(&self) -> &[f64] {
        &self.initial
    }
    fn action_name(&self, action: usize) -> String {
        self.actions.name(action)
    }
    fn observation_name(&self, observation: usize) -> String {
        self.observations.name(observation)
    }
}

impl GenerativeModel for TableModel {
    type State = usize;
    type Action = usize;
    type Observation = usize;

    fn discount(&self) -> f64 {
        self.discount
    }
    fn actions(&self) -> Vec<usize> {
        (0..self.actions.len()).collect()
    }
    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> usize {
        let u = uniform01(rng);
        let mut acc = 0.0;
        for (s, &p) in self.initial.iter().enumerate() {
            acc += p;
            if u < acc {
                return s;
            }
        }
        self.initial.iter().rposition(|&p| p > 0.0).unwrap_or(0)
    }
    fn step<R: Rng + ?Sized>(
        &self,
        state: &usize,
        action: &usize,
        rng: &mut R,
    ) -> Step<usize, usize> {
        let ns = self.states.len();
        let next = sample_sparse(&self.transitions[action * ns + state], rng);
        let observation = sample_sparse(&self.observation_table[action * ns + next], rng);
        Step {
            next,
            observation,
            reward: self.rewards[action * ns + state],
        }
    }
}

impl ObservationLikelihood for TableModel {
    fn observation_likelihood(&self, action: &usize, next: &usize, observation: &usize) -> f64 {
        self.observation(*action, *next, *observation)
    }
}
