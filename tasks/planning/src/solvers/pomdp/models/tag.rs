//! The Tag benchmark (Pineau et al. 2003) as defined in the DESPOT code base: a 29-cell
//! map, an evasive opponent, the robot's own cell observed exactly; as a generative model
//! and as the 870-state explicit formulation SARSOP solves.

use rand::Rng;

use super::grid_chase::{
    ACTION_NAMES, ChaseGrid, ChaseHeuristics, ChaseState, TAG, chase_step, chase_transitions,
};
use crate::solvers::pomdp::bounds::{DefaultPolicy, Particle, UpperBound};
use crate::solvers::pomdp::model::{GenerativeModel, ObservationLikelihood, Step, uniform01};
use crate::solvers::pomdp::table::{Labels, TableModel, TableParts};

/// Discount of Tag.
pub const TAG_DISCOUNT: f64 = 0.95;

/// Tag: 5 rows x 10 columns, rows 0-2 free only at columns 5-7, rows 3-4 free.
#[derive(Debug, Clone, PartialEq)]
pub struct Tag {
    grid: ChaseGrid,
}

impl Default for Tag {
    fn default() -> Self {
        Self::new()
    }
}

impl Tag {
    /// The Tag map.
    pub fn new() -> Self {
        Tag {
            grid: ChaseGrid::new(5, 10, |r, c| r >= 3 || (5..=7).contains(&c)),
        }
    }

    /// The grid.
    pub fn grid(&self) -> &ChaseGrid {
        &self.grid
    }

    /// The observation that robot and opponent share a cell (robot cells are `0..29`).
    pub fn same_cell_observation(&self) -> usize {
        self.grid.num_cells()
    }

    fn observe(&self, state: &ChaseState) -> usize {
        if state.tagged || state.robot == state.opponent {
            self.same_cell_observation()
        } else {
            state.robot
        }
    }

    /// The index of a state in [`Tag::to_table`]: `robot * 30 + opponent`, with opponent
    /// 29 for the tagged state.
    pub fn state_index(&self, state: &ChaseState) -> usize {
        let n = self.grid.num_cells();
        state.robot * (n + 1) + if state.tagged { n } else { state.opponent }
    }

    /// The explicit 870-state formulation: 29 robot cells x (29 opponent cells + tagged),
    /// 5 actions, 30 observations; the tagged states are absorbing with reward 0; the start
    /// belief gives 1/841 to each untagged state.
    pub fn to_table(&self) -> TableModel {
        let n = self.grid.num_cells();
        let ns = n * (n + 1);
        let name = |c: usize| {
            let (r, col) = self.grid.coords(c);
            format!("r{r}c{col}")
        };
        let mut state_names = Vec::with_capacity(ns);
        for r in 0..n {
            for o in 0..=n {
                let opp = if o == n {
                    "tagged".to_string()
                } else {
                    name(o)
                };
                state_names.push(format!("{}_{opp}", name(r)));
            }
        }
        let mut observation_names: Vec<String> = (0..n).map(name).collect();
        observation_names.push("same".into());
        let mut transitions = Vec::with_capacity(5 * ns);
        let mut observations_table = Vec::with_capacity(5 * ns);
        let mut rewards = Vec::with_capacity(5 * ns);
        for a in 0..5 {
            for s in 0..ns {
                let (r, o) = (s / (n + 1), s % (n + 1));
                if o == n {
                    transitions.push(vec![(s, 1.0)]);
                    rewards.push(0.0);
                } else {
                    let (reward, next) = chase_transitions(&self.grid, r, o, a);
                    transitions.push(
                        next.into_iter()
                            .map(|(t, p)| match t {
                                None => (r * (n + 1) + n, p),
                                Some((rb, op)) => (rb * (n + 1) + op, p),
                            })
                            .collect(),
                    );
                    rewards.push(reward);
                }
                let (r, o) = (s / (n + 1), s % (n + 1));
                let state = ChaseState {
                    robot: r,
                    opponent: o.min(n - 1),
                    tagged: o == n,
                };
                observations_table.push(vec![(self.observe(&state), 1.0)]);
            }
        }
        let initial = (0..ns).map(|s| {
            if s % (n + 1) == n {
                0.0
            } else {
                1.0 / (n * n) as f64
            }
        });
        TableModel::new(TableParts {
            states: Labels::Names(state_names),
            actions: Labels::Names(ACTION_NAMES.iter().map(|s| s.to_string()).collect()),
            observations: Labels::Names(observation_names),
            discount: TAG_DISCOUNT,
            transitions,
            observations_table,
            rewards,
            initial: initial.collect(),
        })
        .expect("the Tag tables are distributions")
    }

    /// The online planner's default policy and upper bound for Tag.
    pub fn heuristics(&self) -> TagHeuristics {
        TagHeuristics(ChaseHeuristics::new(&self.grid, TAG_DISCOUNT))
    }
}

impl GenerativeModel for Tag {
    type State = ChaseState;
    type Action = usize;
    type Observation = usize;

    fn discount(&self) -> f64 {
        TAG_DISCOUNT
    }
    fn actions(&self) -> Vec<usize> {
        (0..=TAG).collect()
    }
    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> ChaseState {
        let n = self.grid.num_cells();
        let pick = |rng: &mut R| ((uniform01(rng) * n as f64) as usize).min(n - 1);
        let robot = pick(rng);
        let opponent = pick(rng);
        ChaseState {
            robot,
            opponent,
            tagged: false,
        }
    }
    #[inline(always)]
    fn step<R: Rng + ?Sized>(
        &self,
        state: &ChaseState,
        action: &usize,
        rng: &mut R,
    ) -> Step<ChaseState, usize> {
        let (next, reward) = chase_step(&self.grid, state, *action, uniform01(rng));
        Step {
            observation: self.observe(&next),
            next,
            reward,
        }
    }
    fn is_terminal(&self, state: &ChaseState) -> bool {
        state.tagged
    }
}

impl ObservationLikelihood for Tag {
    fn observation_likelihood(
        &self,
        _action: &usize,
        next: &ChaseState,
        observation: &usize,
    ) -> f64 {
        f64::from(u8::from(self.observe(next) == *observation))
    }
}

/// Tag's default policy (the chase of the nearest likely opponent cell, valued in
/// expectation) and upper bound (MDP values).
#[derive(Debug, Clone, PartialEq)]
pub struct TagHeuristics(ChaseHeuristics);

impl DefaultPolicy<Tag> for TagHeuristics {
    fn action(&self, _model: &Tag, particles: &[Particle<ChaseState>]) -> usize {
        self.0.policy_action(particles.iter().map(|p| &p.state))
    }

    fn tail_value(&self, _model: &Tag, _state: &ChaseState) -> f64 {
        self.0.tail_value()
    }

    fn expected_value(
        &self,
        _model: &Tag,
        particles: &[Particle<ChaseState>],
        steps: usize,
    ) -> Option<f64> {
        Some(
            self.0
                .observed_chase_value(particles.iter().map(|p| &p.state), steps),
        )
    }
}

impl UpperBound<Tag> for TagHeuristics {
    fn value(&self, _model: &Tag, state: &ChaseState) -> f64 {
        self.0.upper_value(state)
    }
}
