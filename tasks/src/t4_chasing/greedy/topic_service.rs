//! Task 4 with the greedy chase in the topic-service framework (derived from
//! `t4_chasing/topic_service.rs`, `chase_planner` taking the greedy chase's move in place of
//! DESPOT's): three ROS nodes on the simulator's bridge
//! (`/scan`, `/pose`, `/cmd_vel`) and the latched `/map`, named after the trees' leaves
//! where they do the same.
//!
//! - `tracker` keeps the belief: it reads every `/scan` at the latest `/pose`, publishes the
//!   observation on `/target_observation` (the robot's cell, the reading, whether the target
//!   is caught), and serves `/update_belief`, which updates the belief with the latest
//!   observation and answers its particles.
//! - `chase_planner` runs the chase: it asks `/update_belief` for the belief, plans the next
//!   move with the greedy chase (`plan_move`) and sends it to `execute_move` as a goal; when the goal
//!   finishes it plans again on the next observation, and it stops (cancelling the goal)
//!   once an observation says the target is caught.
//! - `motion` is the `execute_move` action server: it starts a move as soon as it is
//!   accepted and follows the move's path on every observation (so it acts on the step's own
//!   scan and pose, as the trees do, not on a timer that runs before the step's observation
//!   is published), publishing `/cmd_vel`, and succeeds when an observation puts the robot in
//!   another cell or changes the reading.
//!
//! Every node reads the model parameters and the seed from the launch parameters, and runs
//! on simulated time (`/clock`).

use std::cell::RefCell;
use std::rc::Rc;

use planning::skills::path_following::{FollowStatus, PathFollower};
use planning::solvers::pomdp::particles::ParticleBelief;
use serde::{Deserialize, Serialize};
use serde_json::json;
use sim::bridge::convert;
use sim::bridge::map_server::{KnownMapMsg, MAP_TOPIC, SEED_PARAMETER};
use sim::{KnownMap, ModelParams, Pose2};
use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
use topic_service::msg::geometry_msgs::{PoseStamped, Twist as TwistMsg};
use topic_service::msg::sensor_msgs::LaserScan as ScanMsg;
use topic_service::{
    ActionClient, ActionServer, Client, GoalStatusCode, Node, Publisher, Qos, Service,
    Subscription, define_action, define_service, impl_message,
};

use super::GreedyPlanner;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::interface::{Claim, EventLog, Launch, NodesImplementation, Progress};
use crate::t4_chasing::domain::{
    self, Belief, CellMap, ChaseModel, ChaseState, Observation, Reading,
};

/// `t4_msgs/msg/TargetObservation`: `uint32 robot_cell`, `bool blind`, `bool seen`, `uint8 sector`,
/// `uint8 band`, `bool caught`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TargetObservation {
    /// The robot's cell.
    pub robot_cell: u32,
    /// The scan returned nothing usable.
    pub blind: bool,
    /// A target-like candidate was seen (in `sector` and `band`).
    pub seen: bool,
    /// Its bearing sector.
    pub sector: u8,
    /// Its range band.
    pub band: u8,
    /// The target is within the catch distance.
    pub caught: bool,
}

impl TargetObservation {
    fn from_observation(observation: &Observation) -> Self {
        let (seen, sector, band) = match observation.reading {
            Some(Reading::Seen { sector, band }) => (true, sector, band),
            _ => (false, 0, 0),
        };
        TargetObservation {
            robot_cell: observation.robot,
            blind: observation.reading.is_none(),
            seen,
            sector,
            band,
            caught: observation.caught,
        }
    }

    fn reading(&self) -> Option<Reading> {
        match (self.blind, self.seen) {
            (true, _) => None,
            (false, true) => Some(Reading::Seen {
                sector: self.sector,
                band: self.band,
            }),
            (false, false) => Some(Reading::Unseen),
        }
    }
}

/// `t4_msgs/srv/UpdateBelief` request: empty.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateBeliefRequest {}

/// `t4_msgs/srv/UpdateBelief` response: `bool success`, `string message`,
/// `TargetObservation observation`, `uint32[] target_cells` (one per particle).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateBeliefResponse {
    /// Whether the belief was updated.
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
    /// The observation it was updated with.
    pub observation: TargetObservation,
    /// The particles' target cells.
    pub target_cells: Vec<u32>,
}

/// `t4_msgs/action/ExecuteMove` goal: `uint8 direction`, `TargetObservation planned_on`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ExecuteMoveGoal {
    /// The move, counter-clockwise from east in 45-degree steps.
    pub direction: u8,
    /// The observation the move was planned on (its cell and reading).
    pub planned_on: TargetObservation,
}

/// `t4_msgs/action/ExecuteMove` result: `bool success`, `string message`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ExecuteMoveResult {
    /// Whether the move ended as planned (another cell or another reading).
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
}

/// `t4_msgs/action/ExecuteMove` feedback: `uint32 robot_cell`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ExecuteMoveFeedback {
    /// The robot's cell.
    pub robot_cell: u32,
}

impl_message!(TargetObservation => "t4_msgs/msg/TargetObservation");

define_service! {
    /// `t4_msgs/srv/UpdateBelief`: update the belief with the latest observation and return it.
    pub UpdateBelief: "t4_msgs/srv/UpdateBelief" {
        request: UpdateBeliefRequest, response: UpdateBeliefResponse
    }
}

define_action! {
    /// `t4_msgs/action/ExecuteMove`: drive one planned move.
    pub ExecuteMove: "t4_msgs/action/ExecuteMove" {
        goal: ExecuteMoveGoal, result: ExecuteMoveResult, feedback: ExecuteMoveFeedback
    }
}

/// The observation topic.
const OBSERVATION_TOPIC: &str = "/target_observation";

/// The model parameters the nodes need, read from the launch parameters.
fn model_params(node: &Node) -> Result<(ModelParams, u64), topic_service::Error> {
    let mut p = ModelParams::default();
    p.robot.radius = node.declare_parameter("robot.radius", p.robot.radius)?;
    p.robot.max_speed = node.declare_parameter("robot.max_speed", p.robot.max_speed)?;
    p.robot.max_turn_rate = node.declare_parameter("robot.max_turn_rate", p.robot.max_turn_rate)?;
    p.laser.range_max = node.declare_parameter("laser.range_max", p.laser.range_max)?;
    p.laser.noise_sigma = node.declare_parameter("laser.noise_sigma", p.laser.noise_sigma)?;
    let l = &mut p.localization;
    l.position_sigma = node.declare_parameter("localization.position_sigma", l.position_sigma)?;
    l.heading_sigma = node.declare_parameter("localization.heading_sigma", l.heading_sigma)?;
    let t = &mut p.target;
    t.sight_range = node.declare_parameter("target.sight_range", t.sight_range)?;
    t.flee_speed = node.declare_parameter("target.flee_speed", t.flee_speed)?;
    t.wander_speed = node.declare_parameter("target.wander_speed", t.wander_speed)?;
    t.catch_distance = node.declare_parameter("target.catch_distance", t.catch_distance)?;
    let seed: i64 = node.declare_parameter(SEED_PARAMETER, 0)?;
    Ok((p, seed as u64))
}

/// The cells and the model of the map.
fn model_of(map: &KnownMap, params: &ModelParams) -> (Rc<CellMap>, ChaseModel) {
    let cells = Rc::new(CellMap::new(
        map,
        params.robot.radius,
        params.laser.range_max,
    ));
    let model = ChaseModel::new(cells.clone(), params);
    (cells, model)
}

/// The tracker's state once `/map` arrived.
struct Tracking {
    model: ChaseModel,
    sensing: domain::Sensing,
    belief: Belief,
    observation: Option<(Observation, f64)>,
}

/// `tracker`: reads the scans, publishes the observations and keeps the belief.
struct TrackerNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _scan: Subscription<ScanMsg>,
    _service: Service<UpdateBelief>,
}

impl TrackerNode {
    fn new(node: &Node, log: EventLog) -> Result<Self, topic_service::Error> {
        let (params, seed) = model_params(node)?;
        let state: Rc<RefCell<Option<Tracking>>> = Rc::default();
        let pose: Rc<RefCell<Option<Pose2>>> = Rc::default();
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            let map = m.to_map();
            let (cells, model) = model_of(&map, &params);
            *keep.borrow_mut() = Some(Tracking {
                sensing: domain::Sensing::new(&map, cells, &params),
                belief: Belief::new(&model, seed),
                model,
                observation: None,
            });
        })?;
        let latest = pose.clone();
        let pose_sub =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                *latest.borrow_mut() = Some(convert::planar(&m.pose));
            })?;
        let observations: Publisher<TargetObservation> =
            node.create_publisher(OBSERVATION_TOPIC, Qos::keep_last(10))?;
        let keep = state.clone();
        let scan = node.create_subscription("/scan", Qos::keep_last(10), move |m: &ScanMsg| {
            let (Some(tracking), Some(pose)) = (&mut *keep.borrow_mut(), *pose.borrow()) else {
                return;
            };
            let scan = scan(&convert::scan(m));
            if let Some(observation) = tracking.sensing.observe(&scan, &pose.isometry()) {
                tracking.observation = Some((observation, convert::seconds(&m.header.stamp)));
                let _ = observations.publish(&TargetObservation::from_observation(&observation));
            }
        })?;
        let service = node.create_service::<UpdateBelief>("/update_belief", move |_| {
            let mut state = state.borrow_mut();
            let Some(Tracking {
                model,
                belief,
                observation: Some((observation, time)),
                ..
            }) = &mut *state
            else {
                return UpdateBeliefResponse {
                    message: "no map or scan yet".to_owned(),
                    ..UpdateBeliefResponse::default()
                };
            };
            if let Err(e) = belief.update(model, observation, *time) {
                return UpdateBeliefResponse {
                    message: e.to_string(),
                    ..UpdateBeliefResponse::default()
                };
            }
            if log.is_recording() {
                log.push(
                    "belief",
                    json!({
                        "cells": belief.support(),
                        "reading": format!("{:?}", observation.reading),
                    }),
                );
            }
            UpdateBeliefResponse {
                success: true,
                message: String::new(),
                observation: TargetObservation::from_observation(observation),
                target_cells: belief
                    .particles()
                    .particles()
                    .iter()
                    .map(|p| p.target)
                    .collect(),
            }
        })?;
        Ok(TrackerNode {
            _map: map,
            _pose: pose_sub,
            _scan: scan,
            _service: service,
        })
    }
}

/// Where the chase stands.
#[derive(Debug, Clone, PartialEq)]
enum Chase {
    /// Waiting for the first observation.
    Idle,
    /// Asked for the belief, or driving a move.
    Chasing,
    /// The target is caught.
    Caught,
    /// Failed, with the reason.
    Failed(String),
}

/// The planner node's parts, shared by its callbacks.
struct Planning {
    model: Option<(ChaseModel, GreedyPlanner)>,
    chase: Chase,
    /// The last move ended: plan the next one on the next observation.
    replan: bool,
    log: EventLog,
}

/// `chase_planner`: belief, plan, move, again, until the target is caught.
struct PlannerNode {
    _map: Subscription<KnownMapMsg>,
    _observation: Subscription<TargetObservation>,
    _belief: Rc<Client<UpdateBelief>>,
    _motion: Rc<ActionClient<ExecuteMove>>,
}

/// Asks for the belief, plans on it and sends the move; on its end, starts over.
fn plan_move(
    state: &Rc<RefCell<Planning>>,
    belief: &Rc<Client<UpdateBelief>>,
    motion: &Rc<ActionClient<ExecuteMove>>,
) {
    let (planned, actions) = (state.clone(), motion.clone());
    let sent = belief.async_send_request_with_callback(
        &UpdateBeliefRequest {},
        move |response: &UpdateBeliefResponse| {
            if planned.borrow().chase != Chase::Chasing {
                return;
            }
            if !response.success {
                planned.borrow_mut().chase =
                    Chase::Failed(format!("updating the belief: {}", response.message));
                return;
            }
            let direction = {
                let mut state = planned.borrow_mut();
                let Some((model, planner)) = &mut state.model else {
                    return;
                };
                let robot = response.observation.robot_cell;
                let particles = response.target_cells.iter().map(|&target| ChaseState {
                    robot,
                    target,
                    caught: false,
                });
                let belief = ParticleBelief::from_particles(particles.collect());
                let direction = planner.plan(model, &belief);
                let planned_on = Observation {
                    robot,
                    reading: response.observation.reading(),
                    caught: response.observation.caught,
                };
                state
                    .log
                    .decide(domain::move_chosen(direction, &planned_on));
                direction
            };
            let goal = ExecuteMoveGoal {
                direction: direction as u8,
                planned_on: response.observation.clone(),
            };
            let done = planned.clone();
            let options =
                SendGoalOptions::<ExecuteMove>::new().result(move |outcome| match outcome {
                    Ok(wrapped) if wrapped.code == GoalStatusCode::Succeeded => {
                        done.borrow_mut().replan = true
                    }
                    Ok(wrapped) if wrapped.code == GoalStatusCode::Canceled => {}
                    Ok(wrapped) => {
                        done.borrow_mut().chase = Chase::Failed(format!(
                            "the move ended {}: {}",
                            wrapped.code.name(),
                            wrapped.result.message
                        ))
                    }
                    Err(e) => done.borrow_mut().chase = Chase::Failed(format!("the move: {e}")),
                });
            if let Err(e) = actions.async_send_goal(&goal, options) {
                planned.borrow_mut().chase = Chase::Failed(format!("sending a move: {e}"));
            }
        },
    );
    if let Err(e) = sent {
        state.borrow_mut().chase = Chase::Failed(format!("asking for the belief: {e}"));
    }
}

impl PlannerNode {
    fn new(node: &Node, state: Rc<RefCell<Planning>>) -> Result<Self, topic_service::Error> {
        let (params, _) = model_params(node)?;
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            let (_, model) = model_of(&m.to_map(), &params);
            let planner = GreedyPlanner::new(&model);
            keep.borrow_mut().model = Some((model, planner));
        })?;
        let belief = Rc::new(node.create_client::<UpdateBelief>("/update_belief")?);
        let motion = Rc::new(node.create_action_client::<ExecuteMove>("execute_move")?);
        let (client, actions) = (belief.clone(), motion.clone());
        let observation = node.create_subscription(
            OBSERVATION_TOPIC,
            Qos::keep_last(10),
            move |m: &TargetObservation| {
                let chase = state.borrow().chase.clone();
                match chase {
                    Chase::Chasing if m.caught => {
                        state.borrow_mut().chase = Chase::Caught;
                        let _ = actions.async_cancel_all_goals();
                    }
                    Chase::Idle if m.caught => state.borrow_mut().chase = Chase::Caught,
                    Chase::Idle if state.borrow().model.is_some() => {
                        state.borrow_mut().chase = Chase::Chasing;
                        plan_move(&state, &client, &actions);
                    }
                    Chase::Chasing if state.borrow().replan => {
                        state.borrow_mut().replan = false;
                        plan_move(&state, &client, &actions);
                    }
                    _ => {}
                }
            },
        )?;
        Ok(PlannerNode {
            _map: map,
            _observation: observation,
            _belief: belief,
            _motion: motion,
        })
    }
}

/// The motion node's state: the cells, the latest pose and observation, the move being driven.
#[derive(Default)]
struct MotionState {
    cells: Option<Rc<CellMap>>,
    pose: Option<Pose2>,
    observation: Option<TargetObservation>,
    goal: Option<(ServerGoalHandle<ExecuteMove>, PathFollower)>,
}

impl MotionState {
    /// One control step of the move being driven, on the latest pose: the command, or the
    /// move's end when `observation` puts the robot in another cell or changes the reading
    /// (the observation the move was planned on does not), when its path ends, or when it is
    /// cancelled.
    fn drive(&mut self, observation: Option<&TargetObservation>, cmd_vel: &Publisher<TwistMsg>) {
        let Some(pose) = self.pose else { return };
        let Some((handle, follower)) = &mut self.goal else {
            return;
        };
        if handle.is_canceling() {
            let _ = cmd_vel.publish(&TwistMsg::default());
            let _ = handle.canceled(ExecuteMoveResult::default());
            self.goal = None;
            return;
        }
        let planned = &handle.goal().planned_on;
        let moved = observation.is_some_and(|observation| {
            observation.robot_cell != planned.robot_cell
                || observation.reading() != planned.reading()
        });
        let command = match follower.step(&pose.isometry()) {
            FollowStatus::Driving(cmd) if !moved => TwistMsg::planar(cmd.linear, cmd.angular),
            _ => {
                let _ = handle.succeed(ExecuteMoveResult {
                    success: true,
                    message: String::new(),
                });
                self.goal = None;
                return;
            }
        };
        let _ = cmd_vel.publish(&command);
        let _ = handle.publish_feedback(&ExecuteMoveFeedback {
            robot_cell: planned.robot_cell,
        });
    }
}

/// `motion`: the `execute_move` action server. It drives on every observation (the
/// tracker's result of the step's own scan and pose), and starts a move as soon as it is
/// accepted, on the observation it was planned on.
struct MotionNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _observation: Subscription<TargetObservation>,
    _server: ActionServer<ExecuteMove>,
}

impl MotionNode {
    fn new(node: &Node) -> Result<Self, topic_service::Error> {
        let (params, _) = model_params(node)?;
        let pursuit = pursuit(&params);
        let state = Rc::new(RefCell::new(MotionState::default()));
        let cmd_vel: Rc<Publisher<TwistMsg>> =
            Rc::new(node.create_publisher("/cmd_vel", Qos::keep_last(10))?);
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            keep.borrow_mut().cells = Some(model_of(&m.to_map(), &params).0);
        })?;
        let keep = state.clone();
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose = Some(convert::planar(&m.pose));
            })?;
        let (keep, publish) = (state.clone(), cmd_vel.clone());
        let observation = node.create_subscription(
            OBSERVATION_TOPIC,
            Qos::keep_last(10),
            move |m: &TargetObservation| {
                let mut state = keep.borrow_mut();
                state.observation = Some(m.clone());
                state.drive(Some(m), &publish);
            },
        )?;
        let accepted = state.clone();
        let server = node.create_action_server::<ExecuteMove>(
            "execute_move",
            |_, _| GoalResponse::AcceptAndExecute,
            |_| CancelResponse::Accept,
            move |handle| {
                let mut state = accepted.borrow_mut();
                let Some(cells) = &state.cells else {
                    let _ = handle.abort(ExecuteMoveResult {
                        success: false,
                        message: "no map yet".to_owned(),
                    });
                    return;
                };
                let goal = handle.goal();
                let path = domain::move_path(
                    cells,
                    goal.planned_on.robot_cell,
                    usize::from(goal.direction),
                );
                match PathFollower::new(path, pursuit) {
                    Ok(follower) => {
                        state.goal = Some((handle, follower));
                        state.drive(None, &cmd_vel);
                    }
                    Err(e) => {
                        let _ = handle.abort(ExecuteMoveResult {
                            success: false,
                            message: e.to_string(),
                        });
                    }
                }
            },
        )?;
        Ok(MotionNode {
            _map: map,
            _pose: pose,
            _observation: observation,
            _server: server,
        })
    }
}

/// Launches the three nodes with the launch parameters; they report the chase planner's
/// state.
pub fn launch(launch: &Launch, log: EventLog) -> Result<NodesImplementation, String> {
    let state = Rc::new(RefCell::new(Planning {
        model: None,
        chase: Chase::Idle,
        replan: false,
        log: log.clone(),
    }));
    let (tracker, planner, motion) = (
        launch.node("tracker")?,
        launch.node("chase_planner")?,
        launch.node("motion")?,
    );
    let error = |e: topic_service::Error| e.to_string();
    let nodes = (
        TrackerNode::new(&tracker, log).map_err(error)?,
        PlannerNode::new(&planner, state.clone()).map_err(error)?,
        MotionNode::new(&motion).map_err(error)?,
        [tracker, planner, motion],
    );
    Ok(NodesImplementation {
        nodes: Box::new(nodes),
        progress: Box::new(move || match &state.borrow().chase {
            Chase::Caught => Progress::Finished(Claim::Done),
            Chase::Failed(reason) => Progress::Failed(reason.clone()),
            _ => Progress::Running,
        }),
    })
}
