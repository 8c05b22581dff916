//! Task 3 planned online (offline to online probabilistic): the same exploration POMDP
//! ([`ExplorationModel`]) planned one operator at a time by DESPOT
//! (`planning::solvers::pomdp::despot`, the planner task 4 uses), replanning after each
//! operator from the exact belief updated with the operator's observation, instead of
//! executing the offline policy graph. Each implementation is its task-3 counterpart with
//! the [`OnlinePlan`] in place of the `ContingentPlan`; executing an operator (its stages,
//! the drive, the look, the declaration) is task 3's `domain.rs`.
//!
//! DESPOT runs with a fixed number of trials and a fixed seed, so a plan depends only on
//! the observations before it, and the three implementations plan alike. Its default
//! policy declares the area the belief's scenarios hold the target in more often (exact
//! in expectation: a declaration ends the run), its upper bound is the model's MDP value
//! per state.

pub mod classical_bt;
pub mod structural_bt;
pub mod topic_service;

use planning::solvers::pomdp::belief::DiscreteBelief;
use planning::solvers::pomdp::bounds::{DefaultPolicy, Particle, StateValues};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::mdp::mdp_values;
use planning::solvers::pomdp::model::DiscreteModel;
use planning::solvers::pomdp::particles::ParticleBelief;
use planning::solvers::pomdp::table::TableModel;
use sim::{CameraParams, KnownMap};

use super::domain::{
    AREAS, DomainError, ExplorationModel, OBSERVATIONS, Operator, Stage, Vantage, area_index,
};
use crate::interface::{Decision, EventLog};

/// DESPOT's trials per plan.
pub const TRIALS: usize = 200;
/// DESPOT's sampled scenarios per plan.
pub const SCENARIOS: usize = 100;
/// DESPOT's tree depth (operators ahead).
pub const DEPTH: usize = 12;
/// The particles the exact belief is handed to DESPOT as (in proportion, rounded).
pub const PARTICLES: usize = 1000;
/// The seed of DESPOT's random numbers.
pub const SEED: u64 = 3;

/// The default policy: declare the area most particles hold the target in (ties to the
/// first area). A declaration ends the run, so its expected value is its reward.
#[derive(Debug, Clone, Copy)]
struct DeclareLikelier {
    declare: [usize; 2],
}

impl DeclareLikelier {
    fn new() -> DeclareLikelier {
        let index = |area: &str| {
            let operator = Operator::Declare(area.to_owned());
            Operator::all()
                .iter()
                .position(|o| *o == operator)
                .expect("every area has a declaration")
        };
        DeclareLikelier {
            declare: [index(AREAS[0]), index(AREAS[1])],
        }
    }
}

/// The area holding the target in `state` (a `(location, area)` pair, or the declared
/// state, which holds none).
fn target_area(model: &TableModel, state: usize) -> Option<usize> {
    let declared = model.num_states() - 1;
    (state < declared).then_some(state % AREAS.len())
}

impl DefaultPolicy<TableModel> for DeclareLikelier {
    fn action(&self, model: &TableModel, particles: &[Particle<usize>]) -> usize {
        let mut counts = [0usize; 2];
        for p in particles {
            if let Some(area) = target_area(model, p.state) {
                counts[area] += 1;
            }
        }
        self.declare[usize::from(counts[1] > counts[0])]
    }

    fn expected_value(
        &self,
        model: &TableModel,
        particles: &[Particle<usize>],
        _steps: usize,
    ) -> Option<f64> {
        let action = self.action(model, particles);
        Some(
            particles
                .iter()
                .map(|p| model.reward(p.state, action))
                .sum(),
        )
    }
}

/// One planned operator and where the robot stands when it starts.
#[derive(Debug, Clone)]
struct Step {
    operator: Operator,
    location: Option<&'static str>,
}

/// The online plan all three implementations execute: the model, the belief, DESPOT, and
/// the operators planned so far, one per node (node `i` is the `i`-th operator; the next
/// one exists once [`OnlinePlan::next`] planned it from the observation).
#[derive(Debug)]
pub struct OnlinePlan {
    model: ExplorationModel,
    despot: Despot<TableModel, DeclareLikelier, StateValues>,
    belief: DiscreteBelief,
    steps: Vec<Step>,
}

impl OnlinePlan {
    /// Builds the model on `map` from `camera` and plans its first operator.
    pub fn solve(map: &KnownMap, camera: &CameraParams) -> Result<OnlinePlan, DomainError> {
        Ok(OnlinePlan::of(ExplorationModel::build(map, camera)?))
    }

    /// Plans the first operator of `model` from its initial belief.
    pub fn of(model: ExplorationModel) -> OnlinePlan {
        let config = DespotConfig {
            scenarios: SCENARIOS,
            max_depth: DEPTH,
            budget: SearchBudget::Trials(TRIALS),
            seed: SEED,
            ..DespotConfig::default()
        };
        let upper = StateValues(mdp_values(&model.table, 1e-9));
        let despot = Despot::new(&model.table, config, DeclareLikelier::new(), upper);
        let belief = DiscreteBelief::initial(&model.table);
        let mut plan = OnlinePlan {
            model,
            despot,
            belief,
            steps: Vec::new(),
        };
        plan.plan(None);
        plan
    }

    /// The first node.
    pub fn start(&self) -> usize {
        0
    }

    /// Plans the next operator from the belief; the robot stands at `location`.
    fn plan(&mut self, location: Option<&'static str>) {
        let table = &self.model.table;
        let counts = self.belief.entries().iter().map(|&(s, p)| {
            let n = (p * PARTICLES as f64).round() as usize;
            std::iter::repeat_n(s, n)
        });
        let mut particles: Vec<usize> = counts.flatten().collect();
        if particles.is_empty() {
            particles = self.belief.entries().iter().map(|&(s, _)| s).collect();
        }
        let outcome = self
            .despot
            .plan(table, &ParticleBelief::from_particles(particles));
        let operator = Operator::parse(&table.action_name(outcome.action))
            .expect("the model's actions are the operators");
        self.steps.push(Step { operator, location });
    }

    /// The operator of `node`.
    pub fn operator(&self, node: usize) -> &Operator {
        &self.steps[node].operator
    }

    /// The node after `node`, planned from the belief updated with the observation its
    /// operator returned (`none` after a move); `None` after a declaration, for a node
    /// that is not the last one planned, or when the belief rules the observation out.
    pub fn next(&mut self, node: usize, observation: &str) -> Option<usize> {
        if node + 1 != self.steps.len() {
            return None;
        }
        let operator = self.operator(node).clone();
        let location = match &operator {
            Operator::Declare(_) => return None,
            Operator::GoTo(area) => AREAS.iter().copied().find(|a| a == area),
            Operator::Look => self.location(node),
        };
        let table = &self.model.table;
        let action = Operator::all().iter().position(|o| *o == operator)?;
        let z = OBSERVATIONS.iter().position(|o| *o == observation)?;
        self.belief = self.belief.update(table, action, z)?.1;
        self.plan(location);
        Some(node + 1)
    }

    /// The vantage point of `area`.
    pub fn vantage(&self, area: &str) -> &Vantage {
        &self.model.vantages[area_index(area)]
    }

    /// The area whose vantage point the robot stands at when `node` starts (`None` at the
    /// start location).
    pub fn location(&self, node: usize) -> Option<&'static str> {
        self.steps[node].location
    }

    /// The stages that execute the operator of `node` (none for a look from the start,
    /// where no area is in view).
    pub fn stages(&self, node: usize) -> Vec<Stage> {
        Stage::of(self.operator(node), self.location(node))
    }

    /// Logs that the implementation has planned its latest operator: the event (stream
    /// `plan`: the node and its operator) and the decision (DESPOT's plan of one operator).
    pub fn announce(&self, log: &EventLog) {
        let node = self.steps.len() - 1;
        log.push(
            "plan",
            serde_json::json!({ "node": node, "operator": self.operator(node).name() }),
        );
        log.decide(Decision::Plan {
            planner: "despot".to_owned(),
            size: 1,
        });
    }
}
