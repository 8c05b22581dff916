//! Task 3's model, shared by its three implementations: the exploration POMDP built from the
//! exported camera parameters, its vantage points, and the solver and extraction settings
//! that turn it into the contingent plan (a policy graph).
//!
//! - Hidden state: which area holds the target ([`AREAS`]); the other holds the decoy.
//! - Robot location: `start` (the corridor) or one vantage point per area ([`Vantage`],
//!   just inside the area's door, looking at the area's centre); then one absorbing
//!   `declared` state once the run's outcome is fixed.
//! - Operators ([`Operator`]): move to a vantage point (cost [`MOVE_COST`]); `look`, which
//!   summarizes [`LOOK_FRAMES`] camera frames into one observation (cost [`LOOK_COST`]);
//!   declare an area and approach its object ([`CORRECT_REWARD`] when it holds the target,
//!   [`WRONG_PENALTY`] when not).
//! - Observations of a look: `target` when more frames labelled the viewed object `target`
//!   than `decoy`, `decoy` for the converse, `inconclusive` on a tie (nothing seen
//!   included); every other operator observes `none`. The per-frame label probabilities
//!   are the camera's ([`sim::CameraParams::detection_probability`],
//!   [`sim::CameraParams::look_alike_labels`], its false-positive rate adding a spurious
//!   `target`) at the vantage point's view distance; from the start no area is in view.
//!
//! Executing the plan, the same in all three implementations: a move drives to the vantage
//! point with task 1's path planning and following, then turns to face the area
//! ([`Drive`]); a look summarizes the camera frames from the next look period's start
//! ([`Look`], which repeats the look when the camera drops out and fails after
//! [`LOOK_PATIENCE`] dark frames); a declaration drives to the declared area's vantage
//! point, looks to place the object ([`Look::object`]) and drives to it.
//!
//! ```
//! use sim::{ModelParams, World};
//! use tasks::t3_exploration::domain::ExplorationModel;
//!
//! let map = World::builtin("t3").unwrap().known_map(|_| false);
//! let model = ExplorationModel::build(&map, &ModelParams::default().camera).unwrap();
//! let text = model.to_pomdp();
//! assert!(text.contains("look"));
//! ```

use nalgebra::Point2;
use planning::skills::angles::wrap_angle;
use planning::skills::command::VelocityCommand;
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::pomdp::parse::{ParseError, parse_pomdp};
use planning::solvers::pomdp::point_based::{NotConverged, SolverConfig, solve};
use planning::solvers::pomdp::policy_graph::{GraphConfig, PolicyGraph};
use planning::solvers::pomdp::table::{Labels, ModelError, TableModel, TableParts};
use planning::solvers::pomdp::write::write_pomdp;
use sim::{CameraParams, Detections, KnownMap, Pose2};

use crate::common::grid::SNAP_RINGS;
use crate::interface::{Decision, EventLog};

/// The two areas to explore, in the model's order.
pub const AREAS: [&str; 2] = ["explore_a", "explore_b"];
/// Camera frames one look summarizes (one second at the camera's 10 Hz).
pub const LOOK_FRAMES: usize = 10;
/// Looks start on frames whose index since the start is a multiple of this: a period of
/// [`LOOK_FRAMES`] and as many frames of slack, so that looks started a few control periods
/// apart (as the three implementations start them) take the same frames.
pub const LOOK_PERIOD: usize = 2 * LOOK_FRAMES;
/// Camera frames a declaration takes to place the declared area's object before it drives
/// to it (more than a look's: the camera's distance noise is a tenth of the distance).
pub const PLACE_FRAMES: usize = 30;
/// How far inside its door a vantage point lies, metres.
pub const VANTAGE_DEPTH: f64 = 1.0;
/// Cell size of the grid over which a vantage point's view distance is averaged, metres.
pub const VIEW_GRID: f64 = 0.1;
/// Reward of a move to a vantage point.
pub const MOVE_COST: f64 = -2.0;
/// Reward of a look.
pub const LOOK_COST: f64 = -1.0;
/// Reward of declaring the area that holds the target.
pub const CORRECT_REWARD: f64 = 100.0;
/// Reward of declaring the area that holds the decoy.
pub const WRONG_PENALTY: f64 = -300.0;
/// The model's discount factor.
pub const DISCOUNT: f64 = 0.95;
/// The observations, in the model's order.
pub const OBSERVATIONS: [&str; 4] = ["none", "target", "decoy", "inconclusive"];
/// A look fails after this many camera frames without a valid one in a row (3 s).
pub const LOOK_PATIENCE: usize = 30;
/// At a vantage point the robot turns until it faces the area within this angle, radians.
pub const HEADING_TOLERANCE: f64 = 0.05;
/// Turn rate per radian of heading error when turning at a vantage point, 1/s.
pub const TURN_GAIN: f64 = 1.5;

/// A place the robot looks into an area from.
#[derive(Debug, Clone, PartialEq)]
pub struct Vantage {
    /// The area looked into.
    pub area: String,
    /// Where the robot stands.
    pub position: Point2<f64>,
    /// Which way it faces (towards the area's centre), radians.
    pub heading: f64,
    /// The mean distance to the area's points in the camera's view (see [`vantage`]), at
    /// which the model takes the camera's probabilities.
    pub view_distance: f64,
}

/// One operator of the plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Operator {
    /// Drive to the vantage point of this area.
    GoTo(String),
    /// Look from where the robot stands.
    Look,
    /// Declare this area to hold the target and approach its object.
    Declare(String),
}

impl Operator {
    /// The operator's action name in the model.
    pub fn name(&self) -> String {
        match self {
            Operator::GoTo(area) => format!("go_{area}"),
            Operator::Look => "look".to_owned(),
            Operator::Declare(area) => format!("declare_{area}"),
        }
    }

    /// The operator of an action name, if it is one.
    pub fn parse(name: &str) -> Option<Operator> {
        if name == "look" {
            return Some(Operator::Look);
        }
        let area = |prefix| {
            name.strip_prefix(prefix)
                .filter(|a| AREAS.contains(a))
                .map(str::to_owned)
        };
        area("go_")
            .map(Operator::GoTo)
            .or_else(|| area("declare_").map(Operator::Declare))
    }

    /// All operators, in the model's action order.
    pub fn all() -> Vec<Operator> {
        let areas = || AREAS.iter().map(|a| (*a).to_owned());
        areas()
            .map(Operator::GoTo)
            .chain([Operator::Look])
            .chain(areas().map(Operator::Declare))
            .collect()
    }
}

/// The model could not be built or read.
#[derive(Debug, thiserror::Error)]
pub enum DomainError {
    /// The map lacks an area to explore or its door.
    #[error("the map has no {0}")]
    Map(String),
    /// The tables are inconsistent.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A `.pomdp` text could not be read.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// A `.pomdp` text is not an exploration model.
    #[error("not an exploration model: {0}")]
    NotExploration(String),
    /// The offline solver stopped before it converged.
    #[error(transparent)]
    NotConverged(#[from] NotConverged),
    /// The policy graph has a node without operator (cut by the extraction's caps) or an
    /// action that is not an operator.
    #[error("the policy graph's node {0} has no operator")]
    NoOperator(usize),
    /// The policy graph looks where no area is in view (a plan no camera can execute).
    #[error("the policy graph's node {0} looks from the start, where no area is in view")]
    NothingInView(usize),
}

/// The exploration POMDP and the vantage points its locations stand for.
#[derive(Debug, Clone, PartialEq)]
pub struct ExplorationModel {
    /// The model's tables.
    pub table: TableModel,
    /// One vantage point per area, in [`AREAS`] order.
    pub vantages: Vec<Vantage>,
}

/// Robot locations before the declaration, in the model's order: start, one vantage per
/// area. States are `(location, area holding the target)` pairs, then the one absorbing
/// `declared` state.
const LOCATIONS: usize = AREAS.len() + 1;
const DECLARED: usize = LOCATIONS * AREAS.len();

fn state(location: usize, target_area: usize) -> usize {
    location * AREAS.len() + target_area
}

fn state_name(s: usize) -> String {
    let location = match s / AREAS.len() {
        _ if s == DECLARED => return "declared".to_owned(),
        0 => "start",
        l => AREAS[l - 1],
    };
    format!("{location}_{}", AREAS[s % AREAS.len()])
}

/// The vantage point of `area`: [`VANTAGE_DEPTH`] inside the midpoint of the passage on the
/// area's border, facing the area's centre. Its view distance is the mean distance to the
/// area's points (a grid of [`VIEW_GRID`]) inside the camera's field of view and range,
/// where an object unknown to the robot would be seen from it (walls not considered).
pub fn vantage(map: &KnownMap, area: &str, camera: &CameraParams) -> Result<Vantage, DomainError> {
    let a = map
        .areas
        .iter()
        .find(|a| a.name == area)
        .ok_or_else(|| DomainError::Map(format!("area {area}")))?;
    let centre = Point2::from((a.min.coords + a.max.coords) / 2.0);
    let on_border = |p: &Point2<f64>| {
        let inside = (a.min.x - 1e-9..=a.max.x + 1e-9).contains(&p.x)
            && (a.min.y - 1e-9..=a.max.y + 1e-9).contains(&p.y);
        let edge = [a.min.x, a.max.x].iter().any(|x| (p.x - x).abs() < 1e-9)
            || [a.min.y, a.max.y].iter().any(|y| (p.y - y).abs() < 1e-9);
        inside && edge
    };
    let door = map
        .passages
        .iter()
        .map(|p| Point2::from((p.a.coords + p.b.coords) / 2.0))
        .find(on_border)
        .ok_or_else(|| DomainError::Map(format!("door into {area}")))?;
    let towards = (centre - door).normalize();
    let position = door + towards * VANTAGE_DEPTH;
    let d = centre - position;
    let heading = d.y.atan2(d.x);
    let cells = |lo: f64, hi: f64| {
        (0..((hi - lo) / VIEW_GRID) as usize).map(move |i| lo + (i as f64 + 0.5) * VIEW_GRID)
    };
    let distances: Vec<f64> = cells(a.min.x, a.max.x)
        .flat_map(|x| cells(a.min.y, a.max.y).map(move |y| Point2::new(x, y) - position))
        .filter(|v| {
            let bearing = sim::normalize_angle(v.y.atan2(v.x) - heading);
            v.norm() <= camera.range && bearing.abs() <= camera.field_of_view / 2.0
        })
        .map(|v| v.norm())
        .collect();
    if distances.is_empty() {
        return Err(DomainError::Map(format!("view into {area}")));
    }
    Ok(Vantage {
        area: area.to_owned(),
        position,
        heading,
        view_distance: distances.iter().sum::<f64>() / distances.len() as f64,
    })
}

/// Probabilities of a look's observations `[target, decoy, inconclusive]` when the viewed
/// object is the target (`target` true) or the decoy, at `distance` (`None`: nothing in
/// view), over `frames` frames.
pub fn look_probabilities(
    camera: &CameraParams,
    frames: usize,
    target: bool,
    distance: Option<f64>,
) -> [f64; 3] {
    let (p_target, p_decoy) = match distance {
        None => (0.0, 0.0),
        Some(d) => {
            let seen = camera.detection_probability(d);
            let l = camera.look_alike_labels(d);
            if target {
                (seen * l.own, seen * l.other)
            } else {
                (seen * l.other, seen * l.own)
            }
        }
    };
    let f = camera.false_positive_rate;
    // Per frame, the change of (target labels - decoy labels): the object's label and an
    // independent spurious `target`.
    let object = [(-1, p_decoy), (0, 1.0 - p_target - p_decoy), (1, p_target)];
    let step: Vec<(i64, f64)> = object
        .iter()
        .flat_map(|&(k, p)| [(k, p * (1.0 - f)), (k + 1, p * f)])
        .collect();
    let offset = frames as i64;
    let mut margin = vec![0.0; 3 * frames + 1];
    margin[frames] = 1.0;
    for _ in 0..frames {
        let mut next = vec![0.0; margin.len()];
        for (i, &p) in margin.iter().enumerate().filter(|(_, p)| **p > 0.0) {
            for &(k, q) in &step {
                next[(i as i64 + k) as usize] += p * q;
            }
        }
        margin = next;
    }
    let sum = |r: std::ops::Range<usize>| margin[r].iter().sum::<f64>();
    let zero = offset as usize;
    [sum(zero + 1..margin.len()), sum(0..zero), margin[zero]]
}

impl ExplorationModel {
    /// Builds the model on the known map from the camera's parameters.
    pub fn build(map: &KnownMap, camera: &CameraParams) -> Result<ExplorationModel, DomainError> {
        let vantages = AREAS
            .iter()
            .map(|a| vantage(map, a, camera))
            .collect::<Result<Vec<_>, _>>()?;
        let operators = Operator::all();
        let ns = DECLARED + 1;
        let mut transitions = Vec::new();
        let mut observations = Vec::new();
        let mut rewards = Vec::new();
        for op in &operators {
            for s in 0..ns {
                let target_area = s % AREAS.len();
                let (to, reward) = match op {
                    _ if s == DECLARED => (DECLARED, 0.0),
                    Operator::GoTo(area) => (state(area_index(area) + 1, target_area), MOVE_COST),
                    Operator::Look => (s, LOOK_COST),
                    Operator::Declare(area) if area_index(area) == target_area => {
                        (DECLARED, CORRECT_REWARD)
                    }
                    Operator::Declare(_) => (DECLARED, WRONG_PENALTY),
                };
                transitions.push(vec![(to, 1.0)]);
                rewards.push(reward);
            }
            for s2 in 0..ns {
                let (location, target_area) = (s2 / AREAS.len(), s2 % AREAS.len());
                let row = if *op == Operator::Look && s2 != DECLARED {
                    let viewed = location.checked_sub(1);
                    let distance = viewed.map(|v| vantages[v].view_distance);
                    let holds_target = viewed == Some(target_area);
                    let p = look_probabilities(camera, LOOK_FRAMES, holds_target, distance);
                    (1..).zip(p).collect()
                } else {
                    vec![(0, 1.0)]
                };
                observations.push(row);
            }
        }
        let mut initial = vec![0.0; ns];
        for a in 0..AREAS.len() {
            initial[state(0, a)] = 1.0 / AREAS.len() as f64;
        }
        let states = (0..ns).map(state_name).collect();
        let table = TableModel::new(TableParts {
            states: Labels::Names(states),
            actions: Labels::Names(operators.iter().map(Operator::name).collect()),
            observations: Labels::Names(OBSERVATIONS.iter().map(|o| (*o).to_owned()).collect()),
            discount: DISCOUNT,
            transitions,
            observations_table: observations,
            rewards,
            initial,
        })?;
        Ok(ExplorationModel { table, vantages })
    }

    /// The model in the Cassandra `.pomdp` format.
    pub fn to_pomdp(&self) -> String {
        write_pomdp(&self.table)
    }

    /// Reads the model back from `.pomdp` text, with the vantage points of `map` and
    /// `camera`; the text
    /// must name this task's operators and observations.
    pub fn from_pomdp(
        text: &str,
        map: &KnownMap,
        camera: &CameraParams,
    ) -> Result<ExplorationModel, DomainError> {
        let table = parse_pomdp(text)?;
        let names = |l: &Labels| (0..l.len()).map(|i| l.name(i)).collect::<Vec<_>>();
        let actions: Vec<String> = Operator::all().iter().map(Operator::name).collect();
        let found = names(table.action_labels());
        if found != actions {
            return Err(DomainError::NotExploration(format!(
                "actions {found:?}, expected {actions:?}"
            )));
        }
        let found = names(table.observation_labels());
        if found != OBSERVATIONS {
            return Err(DomainError::NotExploration(format!(
                "observations {found:?}, expected {OBSERVATIONS:?}"
            )));
        }
        let vantages = AREAS
            .iter()
            .map(|a| vantage(map, a, camera))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(ExplorationModel { table, vantages })
    }
}

/// The index of `area` in [`AREAS`] (operators name only the model's areas).
pub(crate) fn area_index(area: &str) -> usize {
    AREAS
        .iter()
        .position(|a| *a == area)
        .expect("operators name the model's areas")
}

/// The offline solver's settings: a fine precision that this small model reaches in a few
/// trials, and a trial limit that only a broken model would hit (a solution that did not
/// converge is an error, never a plan).
pub fn solver_config() -> SolverConfig {
    SolverConfig {
        precision: 1e-3,
        max_trials: 10_000,
        ..SolverConfig::default()
    }
}

/// The policy graph's extraction settings: beliefs whose best alpha vector is the same are
/// one node, so a look that stays inconclusive loops back to the look.
pub fn graph_config() -> GraphConfig {
    GraphConfig {
        merge_same_alpha: true,
        ..GraphConfig::default()
    }
}

/// The contingent plan all three implementations execute: the model, its solution's bounds
/// at the initial belief and the policy graph, with each node's operator.
#[derive(Debug, Clone)]
pub struct ContingentPlan {
    /// The model solved.
    pub model: ExplorationModel,
    /// The policy graph (its start node is node 0).
    pub graph: PolicyGraph,
    /// The model's value at the initial belief (the solution's lower bound, the value of
    /// the policy executed).
    pub value: f64,
    /// The solution's upper bound at the initial belief.
    pub upper: f64,
    /// Trials the solver ran.
    pub trials: usize,
    operators: Vec<Operator>,
}

impl ContingentPlan {
    /// Builds the model on `map` from `camera`, solves it to convergence with
    /// [`solver_config`] and extracts its policy graph with [`graph_config`].
    pub fn solve(map: &KnownMap, camera: &CameraParams) -> Result<ContingentPlan, DomainError> {
        ContingentPlan::of(ExplorationModel::build(map, camera)?)
    }

    /// Solves `model` to convergence with [`solver_config`] and extracts its policy graph
    /// with [`graph_config`].
    pub fn of(model: ExplorationModel) -> Result<ContingentPlan, DomainError> {
        let solution = solve(&model.table, &solver_config())?;
        let graph = PolicyGraph::extract(&model.table, &solution.alphas, &graph_config());
        let operators = (0..graph.nodes().len())
            .map(|n| {
                graph
                    .action(n)
                    .and_then(|a| Operator::parse(graph.action_name(a)))
                    .ok_or(DomainError::NoOperator(n))
            })
            .collect::<Result<_, _>>()?;
        let plan = ContingentPlan {
            model,
            graph,
            value: solution.lower,
            upper: solution.upper,
            trials: solution.trials,
            operators,
        };
        match (0..plan.operators.len()).find(|&n| plan.stages(n).is_empty()) {
            Some(n) => Err(DomainError::NothingInView(n)),
            None => Ok(plan),
        }
    }

    /// The operator of `node`.
    pub fn operator(&self, node: usize) -> &Operator {
        &self.operators[node]
    }

    /// The node after `node` given the observation its operator returned (`none` after a
    /// move), or `None` when the plan has no such branch.
    pub fn next(&self, node: usize, observation: &str) -> Option<usize> {
        let o = OBSERVATIONS.iter().position(|z| *z == observation)?;
        self.graph.next(node, o)
    }

    /// The vantage point of `area`.
    pub fn vantage(&self, area: &str) -> &Vantage {
        &self.model.vantages[area_index(area)]
    }

    /// The area whose vantage point the robot stands at when `node` starts (`None` at the
    /// start location), from the node's belief (moves are deterministic, so every state it
    /// holds has the same location).
    pub fn location(&self, node: usize) -> Option<&'static str> {
        let belief = &self.graph.nodes()[node].belief;
        let s = (0..DECLARED).find(|&s| belief.probability(s) > 0.0)?;
        (s / AREAS.len()).checked_sub(1).map(|l| AREAS[l])
    }

    /// The stages that execute the operator of `node`.
    pub fn stages(&self, node: usize) -> Vec<Stage> {
        Stage::of(self.operator(node), self.location(node))
    }

    /// The plan's figures for a run's metrics.
    pub fn metrics(&self) -> serde_json::Value {
        serde_json::json!({
            "model_value": self.value,
            "model_upper": self.upper,
            "solver_trials": self.trials,
            "policy_graph_nodes": self.graph.nodes().len(),
        })
    }

    /// The event an implementation logs (stream `plan`) when it has the plan: the model's
    /// value and the policy graph in DOT.
    pub fn plan_event(&self) -> serde_json::Value {
        serde_json::json!({ "model_value": self.value, "policy_graph": self.graph.to_dot() })
    }

    /// Logs that the implementation has the plan: [`ContingentPlan::plan_event`] and the
    /// decision (the policy graph's node count as its size).
    pub fn announce(&self, log: &EventLog) {
        log.push("plan", self.plan_event());
        log.decide(Decision::Plan {
            planner: "policy".to_owned(),
            size: self.graph.nodes().len(),
        });
    }
}

/// One stage of executing an operator (a plan whose look has no area in view is refused
/// by [`ContingentPlan::solve`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Stage {
    /// Drive to the area's vantage point and face the area.
    Drive(String),
    /// Look into the area ([`Look`] of [`LOOK_FRAMES`]); its observation picks the branch.
    Look(String),
    /// Place the area's object: a [`Look`] of [`PLACE_FRAMES`], whose observation is not
    /// used.
    Place(String),
    /// Drive to the object the last look into the area placed.
    Approach(String),
}

impl Stage {
    /// The stages that execute `operator` with the robot at the vantage point of
    /// `location` (`None`: the start); none for a look from the start, where no area is in
    /// view.
    pub fn of(operator: &Operator, location: Option<&str>) -> Vec<Stage> {
        match operator {
            Operator::GoTo(area) => vec![Stage::Drive(area.clone())],
            Operator::Look => location
                .map(|a| vec![Stage::Look(a.to_owned())])
                .unwrap_or_default(),
            Operator::Declare(area) => vec![
                Stage::Drive(area.clone()),
                Stage::Place(area.clone()),
                Stage::Approach(area.clone()),
            ],
        }
    }

    /// The frames of a look or place stage, `None` for a drive.
    pub fn frames(&self) -> Option<usize> {
        match self {
            Stage::Look(_) => Some(LOOK_FRAMES),
            Stage::Place(_) => Some(PLACE_FRAMES),
            Stage::Drive(_) | Stage::Approach(_) => None,
        }
    }
}

/// What an implementation logs when it dispatches the operator of the plan's node `node`
/// (as its first stage starts): a look's start, or the operator's dispatch with its node.
pub fn operator_started(log: &EventLog, node: usize, operator: &Operator) {
    log.decide(match operator {
        Operator::Look => Decision::LookStarted {
            look: operator.name(),
        },
        _ => Decision::Dispatch {
            operator: operator.name(),
            args: serde_json::json!({ "node": node }),
        },
    });
}

/// What an implementation logs when an operator of the plan ends: the event (stream
/// `operator`: the node, the operator and, after a look, the observation) and the decision
/// (a look's outcome, or the end of a move or declaration).
pub fn operator_done(log: &EventLog, node: usize, operator: &Operator, observation: Option<&str>) {
    log.push(
        "operator",
        serde_json::json!({ "node": node, "operator": operator.name(), "observation": observation }),
    );
    log.decide(match observation {
        Some(outcome) => Decision::LookFinished {
            look: operator.name().to_owned(),
            outcome: outcome.to_owned(),
        },
        None => Decision::Finished {
            operator: operator.name().to_owned(),
            args: serde_json::json!({ "node": node }),
        },
    });
}

/// What one step of a [`Drive`] asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DriveStatus {
    /// Command this velocity.
    Driving(VelocityCommand),
    /// At the goal (and facing its heading): stop.
    Arrived,
}

/// A drive to a goal: a grid path from the robot's pose, followed by pure pursuit, then,
/// when the goal has a heading, a turn in place to face it.
#[derive(Debug, Clone)]
pub struct Drive {
    follower: PathFollower,
    heading: Option<f64>,
    turn_limit: f64,
    arrived: bool,
}

impl Drive {
    /// Plans the path from `from` to `to` on `grid`.
    pub fn new(
        grid: &OccupancyGrid,
        from: Point2<f64>,
        to: Point2<f64>,
        heading: Option<f64>,
        pursuit: PursuitParams,
    ) -> Result<Drive, String> {
        let path = plan_path(grid, from, to, SNAP_RINGS).map_err(|e| e.to_string())?;
        let follower = PathFollower::new(path, pursuit).map_err(|e| e.to_string())?;
        Ok(Drive {
            follower,
            heading,
            turn_limit: pursuit.limits.max_angular,
            arrived: false,
        })
    }

    /// One control step from the robot's pose estimate.
    pub fn step(&mut self, pose: &Pose2) -> DriveStatus {
        if !self.arrived {
            match self.follower.step(&pose.isometry()) {
                FollowStatus::Driving(cmd) => return DriveStatus::Driving(cmd),
                FollowStatus::Arrived => self.arrived = true,
            }
        }
        match self.heading {
            Some(h) if wrap_angle(h - pose.heading).abs() > HEADING_TOLERANCE => {
                let turn = (TURN_GAIN * wrap_angle(h - pose.heading))
                    .clamp(-self.turn_limit, self.turn_limit);
                DriveStatus::Driving(VelocityCommand::new(0.0, turn))
            }
            _ => DriveStatus::Arrived,
        }
    }
}

/// What one frame did to a [`Look`].
#[derive(Debug, Clone, PartialEq)]
pub enum LookStatus {
    /// More frames are needed.
    Looking,
    /// The look is complete with this observation (one of [`OBSERVATIONS`]).
    Observed(&'static str),
    /// The camera stayed dark for too long.
    Failed(String),
}

/// One look from a vantage point: a number of consecutive valid camera frames
/// ([`LOOK_FRAMES`] for the plan's look), starting at the first frame of a look period
/// ([`LOOK_PERIOD`]); summarized into an observation as the model has it (more
/// `target` labels than `decoy` labels, fewer, or as many). The detections that fall inside
/// the viewed area place its object ([`Look::object`]). A dark frame (a camera dropout)
/// discards the frames taken and starts the look again; after [`LOOK_PATIENCE`] dark frames
/// in a row the look fails.
#[derive(Debug, Clone)]
pub struct Look {
    area: sim::Area,
    camera_rate: f64,
    length: usize,
    look_alike: [String; 2],
    unknown: String,
    last_stamp: Option<f64>,
    frames: usize,
    balance: i64,
    dark: usize,
    sightings: Vec<Point2<f64>>,
}

impl Look {
    /// A look of `length` frames into `area` of `map`, with the camera's labels and rate
    /// (frames per second).
    pub fn new(
        map: &KnownMap,
        area: &str,
        camera: &CameraParams,
        camera_rate: f64,
        length: usize,
    ) -> Result<Look, DomainError> {
        let area = map
            .areas
            .iter()
            .find(|a| a.name == area)
            .ok_or_else(|| DomainError::Map(format!("area {area}")))?
            .clone();
        Ok(Look {
            area,
            camera_rate,
            length,
            look_alike: camera.look_alike.clone(),
            unknown: camera.unknown_label.clone(),
            last_stamp: None,
            frames: 0,
            balance: 0,
            dark: 0,
            sightings: Vec::new(),
        })
    }

    /// Takes one camera frame, seen from the pose estimate `pose`; a frame seen before (the
    /// same stamp) only repeats the status.
    pub fn add(&mut self, pose: &Pose2, frame: &Detections) -> LookStatus {
        if self.last_stamp == Some(frame.stamp) {
            return self
                .observation()
                .map_or(LookStatus::Looking, LookStatus::Observed);
        }
        self.last_stamp = Some(frame.stamp);
        if !frame.valid {
            self.dark += 1;
            self.frames = 0;
            self.balance = 0;
            self.sightings.clear();
            if self.dark >= LOOK_PATIENCE {
                return LookStatus::Failed(format!(
                    "the camera gave no valid frame in {} frames of a look into {}",
                    self.dark, self.area.name
                ));
            }
            return LookStatus::Looking;
        }
        self.dark = 0;
        let index = (frame.stamp * self.camera_rate).round() as i64;
        if self.frames == 0 && index % LOOK_PERIOD as i64 != 0 {
            return LookStatus::Looking;
        }
        for d in &frame.items {
            if d.label == self.look_alike[0] {
                self.balance += 1;
            } else if d.label == self.look_alike[1] {
                self.balance -= 1;
            }
            let known = self.look_alike.contains(&d.label) || d.label == self.unknown;
            let bearing = pose.heading + d.bearing;
            let at =
                pose.position + nalgebra::Vector2::new(bearing.cos(), bearing.sin()) * d.distance;
            if known && self.area.contains(&at) {
                self.sightings.push(at);
            }
        }
        self.frames += 1;
        self.observation()
            .map_or(LookStatus::Looking, LookStatus::Observed)
    }

    /// The look's observation once it is complete.
    pub fn observation(&self) -> Option<&'static str> {
        (self.frames >= self.length).then(|| match self.balance.cmp(&0) {
            std::cmp::Ordering::Greater => OBSERVATIONS[1],
            std::cmp::Ordering::Less => OBSERVATIONS[2],
            std::cmp::Ordering::Equal => OBSERVATIONS[3],
        })
    }

    /// Where the look saw an object in the viewed area: the coordinate-wise median of its
    /// detections there, or `None` when it saw none.
    pub fn object(&self) -> Option<Point2<f64>> {
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            let n = v.len();
            (n > 0).then(|| (v[(n - 1) / 2] + v[n / 2]) / 2.0)
        };
        let x = median(self.sightings.iter().map(|p| p.x).collect())?;
        let y = median(self.sightings.iter().map(|p| p.y).collect())?;
        Some(Point2::new(x, y))
    }
}

#[cfg(test)]
mod tests {
    use planning::solvers::pomdp::model::DiscreteModel;
    use sim::{ModelParams, World};

    use super::*;

    fn map() -> KnownMap {
        World::builtin("t3").unwrap().known_map(|_| false)
    }

    fn model() -> ExplorationModel {
        ExplorationModel::build(&map(), &ModelParams::default().camera).unwrap()
    }

    #[test]
    fn the_vantage_points_look_into_their_areas() {
        let v = model().vantages;
        assert_eq!(v[0].position, Point2::new(3.5, 9.5));
        assert!((v[0].heading - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // The objects of world t3 stand 3.35 m and 3.61 m from their vantage points.
        assert!(
            (v[0].view_distance - 3.809).abs() < 1e-3,
            "{}",
            v[0].view_distance
        );
        assert!(
            (v[1].view_distance - 3.888).abs() < 1e-3,
            "{}",
            v[1].view_distance
        );
        assert_eq!(v[1].position, Point2::new(15.0, 5.5));
        assert!((v[1].heading + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn one_frame_at_three_metres_matches_the_hand_computation() {
        // At 3 m: detection 0.95 - 0.65 / 3, recognition 0.95 - 0.35 / 3, confusion
        // 0.05 + 0.25 / 3. A `target` summary: the target labelled `target`, or labelled
        // nothing (missed or unknown) with a spurious `target` in the frame.
        let camera = ModelParams::default().camera;
        let (seen, r, c, f) = (
            0.95 - 0.65 / 3.0,
            0.95 - 0.35 / 3.0,
            0.05 + 0.25 / 3.0,
            0.01,
        );
        let own = seen * (1.0 - c) * r;
        let other = seen * c;
        let expected = own + (1.0 - own - other) * f;
        let p = look_probabilities(&camera, 1, true, Some(3.0));
        assert!((p[0] - expected).abs() < 1e-12, "{p:?} vs {expected}");
        assert!((p[0] - 0.533_356).abs() < 1e-6);
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_models_look_at_explore_a_matches_the_hand_computation() {
        // At explore_a's view distance d, by the camera's linear interpolation between 1.5 m
        // and the 6 m range: detection, recognition and confusion per frame.
        let m = model();
        let d = m.vantages[0].view_distance;
        let t = (d - 1.5) / 4.5;
        let seen = 0.95 + (0.3 - 0.95) * t;
        let (r, c, f) = (0.95 + (0.6 - 0.95) * t, 0.05 + (0.3 - 0.05) * t, 0.01);
        // The viewed object is the target: labelled `target` (+1), `decoy` (-1) or nothing
        // (0), and a spurious `target` (+1) with probability f; over ten frames, the count
        // of each of the six outcomes is multinomial.
        let object = [(1, seen * (1.0 - c) * r), (-1, seen * c)];
        let object = [object[0], object[1], (0, 1.0 - object[0].1 - object[1].1)];
        let outcomes: Vec<(i64, f64)> = object
            .iter()
            .flat_map(|&(k, p)| [(k, p * (1.0 - f)), (k + 1, p * f)])
            .collect();
        let factorial = |n: usize| (1..=n).map(|i| i as f64).product::<f64>();
        let mut p_target = 0.0;
        let mut counts = [0usize; 6];
        loop {
            if counts.iter().sum::<usize>() == LOOK_FRAMES {
                let balance: i64 = counts
                    .iter()
                    .zip(&outcomes)
                    .map(|(&n, o)| n as i64 * o.0)
                    .sum();
                if balance > 0 {
                    let ways = counts
                        .iter()
                        .fold(factorial(LOOK_FRAMES), |w, &n| w / factorial(n));
                    p_target += counts
                        .iter()
                        .zip(&outcomes)
                        .fold(ways, |p, (&n, o)| p * o.1.powi(n as i32));
                }
            }
            let Some(i) = (0..6).find(|&i| counts[i] < LOOK_FRAMES) else {
                break;
            };
            counts[i] += 1;
            counts[..i].iter_mut().for_each(|n| *n = 0);
        }
        let t = &m.table;
        let look = (0..t.num_actions())
            .find(|&a| t.action_name(a) == "look")
            .unwrap();
        // At explore_a's vantage point, the target in explore_a.
        let at_a = state(1, 0);
        let target = OBSERVATIONS.iter().position(|o| *o == "target").unwrap();
        assert!(
            (t.observation(look, at_a, target) - p_target).abs() < 1e-9,
            "{} vs {p_target}",
            t.observation(look, at_a, target)
        );
        assert!((p_target - 0.8763).abs() < 1e-4, "{p_target}");
    }

    fn frame(stamp: f64, labels: &[&str]) -> Detections {
        Detections {
            stamp,
            valid: true,
            items: labels
                .iter()
                .map(|l| sim::Detection {
                    label: (*l).to_owned(),
                    bearing: 0.0,
                    distance: 3.0,
                })
                .collect(),
        }
    }

    #[test]
    fn a_look_starts_on_its_period_counts_labels_and_repeats_after_a_dropout() {
        let camera = ModelParams::default().camera;
        let mut look = Look::new(&map(), "explore_a", &camera, 10.0, LOOK_FRAMES).unwrap();
        // At the vantage point facing north: objects 3 m ahead lie in explore_a.
        let pose = Pose2::new(3.5, 9.5, std::f64::consts::FRAC_PI_2);
        assert_eq!(
            look.add(&pose, &frame(1.0, &["target"])),
            LookStatus::Looking
        );
        assert_eq!(look.observation(), None, "frame 10 is not a period's start");
        let mut status = LookStatus::Looking;
        for i in 20..30 {
            let labels: &[&str] = if i < 23 { &["decoy"] } else { &["target"] };
            status = look.add(&pose, &frame(i as f64 / 10.0, labels));
            // A frame seen twice counts once.
            assert_eq!(look.add(&pose, &frame(i as f64 / 10.0, labels)), status);
        }
        assert_eq!(
            status,
            LookStatus::Observed("target"),
            "7 targets, 3 decoys"
        );
        let object = look.object().unwrap();
        assert!((object - Point2::new(3.5, 12.5)).norm() < 1e-9, "{object}");

        let mut look = Look::new(&map(), "explore_a", &camera, 10.0, LOOK_FRAMES).unwrap();
        for i in 0..5 {
            look.add(&pose, &frame(i as f64 / 10.0, &["target"]));
        }
        let dark = |stamp| Detections {
            stamp,
            valid: false,
            items: Vec::new(),
        };
        assert_eq!(look.add(&pose, &dark(0.5)), LookStatus::Looking);
        for i in 6..30 {
            let status = look.add(&pose, &frame(i as f64 / 10.0, &["decoy"]));
            assert_eq!(
                status == LookStatus::Observed("decoy"),
                i == 29,
                "frame {i}"
            );
        }
        let mut look = Look::new(&map(), "explore_a", &camera, 10.0, LOOK_FRAMES).unwrap();
        for i in 0..LOOK_PATIENCE {
            let status = look.add(&pose, &dark(i as f64 / 10.0));
            assert_eq!(
                matches!(status, LookStatus::Failed(_)),
                i + 1 == LOOK_PATIENCE
            );
        }
    }

    #[test]
    fn the_summary_matches_an_enumeration_of_every_frame_outcome() {
        let camera = ModelParams::default().camera;
        let d = 4.0;
        let l = camera.look_alike_labels(d);
        let seen = camera.detection_probability(d);
        let f = camera.false_positive_rate;
        // Outcomes per frame: (target labels, decoy labels, probability), the viewed object
        // being the decoy.
        let object = [
            (1, 0, seen * l.other),
            (0, 1, seen * l.own),
            (0, 0, 1.0 - seen * (l.other + l.own)),
        ];
        let mut frame = Vec::new();
        for (t, dc, p) in object {
            frame.push((t, dc, p * (1.0 - f)));
            frame.push((t + 1, dc, p * f));
        }
        let frames = 4;
        let mut expected = [0.0; 3];
        for code in 0..frame.len().pow(frames as u32) {
            let (mut t, mut dc, mut p, mut rest) = (0, 0, 1.0, code);
            for _ in 0..frames {
                let (ft, fd, fp) = frame[rest % frame.len()];
                rest /= frame.len();
                t += ft;
                dc += fd;
                p *= fp;
            }
            expected[match t.cmp(&dc) {
                std::cmp::Ordering::Greater => 0,
                std::cmp::Ordering::Less => 1,
                std::cmp::Ordering::Equal => 2,
            }] += p;
        }
        let p = look_probabilities(&camera, frames, false, Some(d));
        for (a, b) in p.iter().zip(expected) {
            assert!((a - b).abs() < 1e-12, "{p:?} vs {expected:?}");
        }
        assert!(p[1] > p[0], "a decoy mostly looks like a decoy");
    }

    #[test]
    fn the_model_round_trips_through_the_pomdp_format() {
        let m = model();
        let text = m.to_pomdp();
        let back =
            ExplorationModel::from_pomdp(&text, &map(), &ModelParams::default().camera).unwrap();
        assert_eq!(back, m);
        let tiger = planning::solvers::pomdp::write::write_pomdp(
            &planning::solvers::pomdp::models::tiger::tiger(),
        );
        let err = ExplorationModel::from_pomdp(&tiger, &map(), &ModelParams::default().camera)
            .unwrap_err();
        assert!(
            err.to_string().contains("not an exploration model"),
            "{err}"
        );
    }

    /// The best expected discounted reward from a belief `b` (probability per state) over
    /// `depth` more operators, by enumerating every operator and observation, valuing the
    /// beliefs left at the horizon with `leaf`.
    fn brute_force(m: &TableModel, b: &[f64], depth: usize, leaf: &dyn Fn(&[f64]) -> f64) -> f64 {
        if depth == 0 {
            return leaf(b);
        }
        let n = m.num_states();
        (0..m.num_actions())
            .map(|a| {
                let reward: f64 = (0..n).map(|s| b[s] * m.reward(s, a)).sum();
                let mut future = 0.0;
                for o in 0..m.num_observations() {
                    let mut next = vec![0.0; n];
                    for s in (0..n).filter(|&s| b[s] > 0.0) {
                        for &(s2, p) in m.transitions(s, a) {
                            next[s2] += b[s] * p * m.observation(a, s2, o);
                        }
                    }
                    let po: f64 = next.iter().sum();
                    if po > 1e-15 {
                        next.iter_mut().for_each(|x| *x /= po);
                        future += po * brute_force(m, &next, depth - 1, leaf);
                    }
                }
                reward + m.discount() * future
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    #[test]
    fn the_solved_value_lies_in_a_brute_force_policy_trees_bracket() {
        let m = model();
        let solution = solve(&m.table, &solver_config()).unwrap();
        let t = &m.table;
        // Below: at the horizon, declare the likelier area (a policy the solver can take).
        let declare: Vec<usize> = (0..t.num_actions())
            .filter(|&a| t.action_name(a).starts_with("declare_"))
            .collect();
        let blind = |b: &[f64]| {
            declare
                .iter()
                .map(|&a| (0..b.len()).map(|s| b[s] * t.reward(s, a)).sum::<f64>())
                .fold(f64::NEG_INFINITY, f64::max)
        };
        // Above: no future is worth more than a correct declaration.
        let best = |b: &[f64]| (1.0 - b[DECLARED]) * CORRECT_REWARD;
        let low = brute_force(t, t.initial_belief(), 8, &blind);
        let high = brute_force(t, t.initial_belief(), 8, &best);
        assert!(high - low < 0.2, "the bracket is tight: {low} .. {high}");
        assert!(
            low <= solution.upper + 1e-9 && solution.lower <= high + 1e-9,
            "{low} .. {high} vs {solution:?}"
        );
        assert!((solution.lower - 78.139).abs() < 1e-3, "{}", solution.lower);
    }

    #[test]
    fn the_plan_looks_before_it_declares() {
        let m = model();
        let solution = solve(&m.table, &solver_config()).unwrap();
        let graph = PolicyGraph::extract(&m.table, &solution.alphas, &graph_config());
        let operator = |node| {
            graph
                .action(node)
                .and_then(|a| Operator::parse(graph.action_name(a)))
        };
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![(graph.start(), false)];
        let mut declared = 0;
        while let Some((node, looked)) = stack.pop() {
            if !seen.insert((node, looked)) {
                continue;
            }
            let op = operator(node).expect("every node of the plan has an operator");
            if let Operator::Declare(_) = op {
                assert!(
                    looked,
                    "node {node} declares without a look:\n{}",
                    graph.to_dot()
                );
                declared += 1;
            }
            let looked = looked || op == Operator::Look;
            stack.extend(graph.nodes()[node].edges.iter().map(|&(_, t)| (t, looked)));
        }
        assert!(
            declared >= 2,
            "the plan declares either area:\n{}",
            graph.to_dot()
        );
        assert!(matches!(operator(graph.start()), Some(Operator::GoTo(_))));
        // One look at the view distance is not enough to risk a declaration on.
        let target = OBSERVATIONS.iter().position(|o| *o == "target").unwrap();
        let after = graph.next(1, target).and_then(operator);
        assert_eq!(after, Some(Operator::Look), "{}", graph.to_dot());
    }
}
