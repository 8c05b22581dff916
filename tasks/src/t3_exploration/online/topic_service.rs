//! Task 3 planned online in the topic-service framework (derived from
//! `t3_exploration/topic_service.rs`, with DESPOT's [`OnlinePlan`] in place of the policy
//! graph): three ROS nodes on the simulator's bridge (`/pose`, `/camera/detections`,
//! `/cmd_vel`) and the latched `/map`.
//!
//! - `plan_executor` builds the exploration POMDP from the map and the camera's launch
//!   parameters once `/map` arrives, plans its first operator and, after each operator,
//!   the next one on its observation: each operator's stages become goals, `look_into`
//!   goals (the plan's looks, and a declaration's longer look placing the object) to the
//!   perception node and `navigate_to` goals (a vantage point, or the object
//!   a look placed) to the navigation node; a look's observation updates the belief. A
//!   stage's goal follows the one before at once; the next operator is dispatched by the
//!   executive's 10 Hz timer, on the period after its predecessor completed (as the trees'
//!   loops start it on the next tick).
//! - `perception` is the `look_into` action server: it summarizes the camera frames of a look,
//!   from the latest frame when the goal arrives, into an area and answers the observation
//!   and where it saw the area's object; it aborts when the camera stays dark.
//! - `navigation` is the `navigate_to` action server: it plans a grid path from the latest
//!   pose, publishes the first `/cmd_vel` when the goal arrives and follows the path on a
//!   10 Hz timer (then turns to the goal's heading when it has one), succeeding on arrival
//!   and aborting when there is no path.
//!
//! Every node reads the model parameters it needs from the launch parameters and runs on
//! simulated time (`/clock`).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use nalgebra::Point2;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use sim::bridge::convert;
use sim::bridge::map_server::{KnownMapMsg, MAP_TOPIC};
use sim::{KnownMap, ModelParams};
use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
use topic_service::msg::geometry_msgs::{Point, PoseStamped, Twist as TwistMsg};
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::{
    ActionClient, ActionServer, GoalStatusCode, Node, Publisher, Qos, Subscription, Timer,
    define_action,
};

use super::OnlinePlan;
use crate::common::grid;
use crate::common::pursuit::pursuit;
use crate::interface::{Claim, EventLog, Launch, NodesImplementation, Progress};
use crate::t3_exploration::domain::{self, Drive, DriveStatus, Look, LookStatus, Operator, Stage};

/// `t3_msgs/action/LookInto` goal: `string area`, `uint32 frames`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LookIntoGoal {
    /// The area to look into.
    pub area: String,
    /// How many camera frames to take.
    pub frames: u32,
}

/// `t3_msgs/action/LookInto` result: `bool success`, `string message`, `string observation`,
/// `bool object_seen`, `geometry_msgs/Point object`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LookIntoResult {
    /// Whether the look took its frames.
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
    /// The observation (`target`, `decoy` or `inconclusive`).
    pub observation: String,
    /// Whether an object was seen in the area.
    pub object_seen: bool,
    /// Where, in the map frame.
    pub object: Point,
}

/// `t3_msgs/action/LookInto` feedback: `uint32 frames`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LookIntoFeedback {
    /// Camera frames taken so far.
    pub frames: u32,
}

/// `t3_msgs/action/NavigateTo` goal: `geometry_msgs/Point position`, `bool face`,
/// `float64 heading`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToGoal {
    /// Where to go, in the map frame.
    pub position: Point,
    /// Whether to turn to `heading` on arrival.
    pub face: bool,
    /// The heading to face, radians.
    pub heading: f64,
}

/// `t3_msgs/action/NavigateTo` result: `bool success`, `string message`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToResult {
    /// Whether the goal was reached.
    pub success: bool,
    /// Why not, on failure.
    pub message: String,
}

/// `t3_msgs/action/NavigateTo` feedback: `float64 distance_left`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct NavigateToFeedback {
    /// Straight-line distance to the goal, metres.
    pub distance_left: f64,
}

define_action! {
    /// `t3_msgs/action/LookInto`: look into an area and answer the observation.
    pub LookInto: "t3_msgs/action/LookInto" {
        goal: LookIntoGoal, result: LookIntoResult, feedback: LookIntoFeedback
    }
}

define_action! {
    /// `t3_msgs/action/NavigateTo`: drive to a point, optionally facing a heading.
    pub NavigateTo: "t3_msgs/action/NavigateTo" {
        goal: NavigateToGoal, result: NavigateToResult, feedback: NavigateToFeedback
    }
}

/// The control period of the navigation node, node (simulated) time.
const CONTROL_PERIOD: Duration = Duration::from_millis(100);

/// The model parameters from the launch parameters: every parameter of the defaults is
/// declared under its dotted name and overridden by the launch.
fn model_params(node: &Node) -> Result<ModelParams, String> {
    fn declare(node: &Node, name: &str, value: &mut Value) -> Result<(), topic_service::Error> {
        let prefix = |key: &str| match name {
            "" => key.to_owned(),
            _ => format!("{name}.{key}"),
        };
        match value {
            Value::Object(fields) => {
                for (key, v) in fields.iter_mut() {
                    declare(node, &prefix(key), v)?;
                }
            }
            Value::Number(n) => {
                *value = match (n.as_i64(), n.is_f64()) {
                    (Some(i), false) => json!(node.declare_parameter(name, i)?),
                    _ => json!(node.declare_parameter(name, n.as_f64().unwrap_or(f64::NAN))?),
                }
            }
            Value::String(s) => *value = json!(node.declare_parameter(name, s.clone())?),
            Value::Bool(b) => *value = json!(node.declare_parameter(name, *b)?),
            Value::Array(_) | Value::Null => {}
        }
        Ok(())
    }
    let mut value = serde_json::to_value(ModelParams::default()).map_err(|e| e.to_string())?;
    declare(node, "", &mut value).map_err(|e| e.to_string())?;
    serde_json::from_value(value).map_err(|e| e.to_string())
}

fn point(p: Point2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

/// Where the executor stands.
#[derive(Debug, Clone, PartialEq)]
enum Execution {
    /// Waiting for the map.
    Idle,
    /// Executing stage `stage` of node `node`'s operator.
    Executing { node: usize, stage: usize },
    /// The last operator completed; node `node` is dispatched on the next period.
    Next(usize),
    /// The declared area's object is reached.
    Done(String),
    /// Failed, with the reason.
    Failed(String),
}

/// The executor's state, shared with the implementation, which reports it.
struct ExecutorState {
    execution: Execution,
    plan: Option<OnlinePlan>,
    /// The object the last look placed.
    object: Option<Point2<f64>>,
}

/// `plan_executor`: plans each operator online and executes it, one goal per stage.
struct ExecutorNode {
    _map: Subscription<KnownMapMsg>,
    _timer: Timer,
}

/// The clients the executor sends its goals with.
#[derive(Clone)]
struct Clients {
    state: Rc<RefCell<ExecutorState>>,
    look: Rc<ActionClient<LookInto>>,
    navigation: Rc<ActionClient<NavigateTo>>,
    log: EventLog,
}

impl Clients {
    fn fail(&self, reason: String) {
        self.state.borrow_mut().execution = Execution::Failed(reason);
    }

    /// Sends the goal of stage `stage` of `node`.
    fn dispatch(&self, node: usize, stage: usize) {
        let mut state = self.state.borrow_mut();
        state.execution = Execution::Executing { node, stage };
        let Some(plan) = &state.plan else { return };
        if stage == 0 {
            domain::operator_started(&self.log, node, plan.operator(node));
        }
        let goal = match &plan.stages(node)[stage] {
            Stage::Drive(area) => {
                let v = plan.vantage(area);
                Ok(NavigateToGoal {
                    position: point(v.position),
                    face: true,
                    heading: v.heading,
                })
            }
            Stage::Approach(area) => state
                .object
                .map(|p| NavigateToGoal {
                    position: point(p),
                    ..NavigateToGoal::default()
                })
                .ok_or_else(|| format!("the look into {area} saw no object to approach")),
            Stage::Look(area) | Stage::Place(area) => {
                let (area, stage_frames) = (area.clone(), plan.stages(node)[stage].frames());
                drop(state);
                let goal = LookIntoGoal {
                    area: area.clone(),
                    frames: stage_frames.unwrap_or(domain::LOOK_FRAMES) as u32,
                };
                let done = self.clone();
                let options =
                    SendGoalOptions::<LookInto>::new().result(move |outcome| match outcome {
                        Ok(w) if w.code == GoalStatusCode::Succeeded => {
                            let r = &w.result;
                            done.state.borrow_mut().object =
                                r.object_seen.then(|| Point2::new(r.object.x, r.object.y));
                            done.completed(node, stage, Some(r.observation.clone()));
                        }
                        Ok(w) => done.fail(format!(
                            "the look into {area} ended {}: {}",
                            w.code.name(),
                            w.result.message
                        )),
                        Err(e) => done.fail(format!("the look into {area}: {e}")),
                    });
                if let Err(e) = self.look.async_send_goal(&goal, options) {
                    self.fail(format!("sending a look goal: {e}"));
                }
                return;
            }
        };
        drop(state);
        let goal = match goal {
            Ok(goal) => goal,
            Err(reason) => return self.fail(reason),
        };
        let done = self.clone();
        let options = SendGoalOptions::<NavigateTo>::new().result(move |outcome| match outcome {
            Ok(w) if w.code == GoalStatusCode::Succeeded => done.completed(node, stage, None),
            Ok(w) => done.fail(format!(
                "navigation ended {}: {}",
                w.code.name(),
                w.result.message
            )),
            Err(e) => done.fail(format!("navigation: {e}")),
        });
        if let Err(e) = self.navigation.async_send_goal(&goal, options) {
            self.fail(format!("sending a navigation goal: {e}"));
        }
    }

    /// Stage `stage` of `node` completed (a look with its observation): the next stage,
    /// or the next node of the plan.
    fn completed(&self, node: usize, stage: usize, observation: Option<String>) {
        let mut state = self.state.borrow_mut();
        let Some(plan) = &mut state.plan else { return };
        if stage + 1 < plan.stages(node).len() {
            drop(state);
            return self.dispatch(node, stage + 1);
        }
        let operator = plan.operator(node).clone();
        let z = match operator {
            Operator::Look => observation,
            _ => None,
        };
        domain::operator_done(&self.log, node, &operator, z.as_deref());
        let next = match &operator {
            Operator::Declare(area) => {
                drop(state);
                self.state.borrow_mut().execution = Execution::Done(area.clone());
                return;
            }
            _ => plan.next(node, z.as_deref().unwrap_or(domain::OBSERVATIONS[0])),
        };
        if next.is_some() {
            plan.announce(&self.log);
        }
        drop(state);
        match next {
            Some(next) => self.state.borrow_mut().execution = Execution::Next(next),
            None => self.fail(format!(
                "the plan has no branch after {} on {z:?}",
                operator.name()
            )),
        }
    }
}

impl ExecutorNode {
    fn new(node: &Node, clients: Clients) -> Result<Self, String> {
        let params = model_params(node)?;
        let executing = clients.clone();
        let map = node
            .create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
                if clients.state.borrow().execution != Execution::Idle {
                    return;
                }
                match OnlinePlan::solve(&m.to_map(), &params.camera) {
                    Ok(plan) => {
                        plan.announce(&clients.log);
                        let start = plan.start();
                        clients.state.borrow_mut().plan = Some(plan);
                        clients.dispatch(start, 0);
                    }
                    Err(e) => clients.fail(format!("planning failed: {e}")),
                }
            })
            .map_err(|e| e.to_string())?;
        let timer = node
            .create_timer(CONTROL_PERIOD, move || {
                let next = match executing.state.borrow().execution {
                    Execution::Next(next) => next,
                    _ => return,
                };
                executing.dispatch(next, 0);
            })
            .map_err(|e| e.to_string())?;
        Ok(ExecutorNode {
            _map: map,
            _timer: timer,
        })
    }
}

/// The perception node's state: the map, the latest pose and camera frame, the look in
/// progress.
#[derive(Default)]
struct PerceptionState {
    map: Option<KnownMap>,
    pose: Option<sim::Pose2>,
    frame: Option<sim::Detections>,
    look: Option<(ServerGoalHandle<LookInto>, Look)>,
}

impl PerceptionState {
    /// Adds the latest frame to the look in progress; finishes its goal when the look
    /// completes or fails.
    fn take_frame(&mut self) {
        let (Some(pose), Some(frame)) = (self.pose, &self.frame) else {
            return;
        };
        let Some((handle, look)) = &mut self.look else {
            return;
        };
        let _ = match look.add(&pose, frame) {
            LookStatus::Looking => return,
            LookStatus::Observed(z) => {
                let object = look.object();
                handle.succeed(LookIntoResult {
                    success: true,
                    message: String::new(),
                    observation: z.to_owned(),
                    object_seen: object.is_some(),
                    object: object.map(point).unwrap_or_default(),
                })
            }
            LookStatus::Failed(message) => handle.abort(LookIntoResult {
                message,
                ..LookIntoResult::default()
            }),
        };
        self.look = None;
    }
}

/// `perception`: the `look_into` action server on the camera's detections.
struct PerceptionNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _detections: Subscription<DetectionArray>,
    _server: ActionServer<LookInto>,
}

impl PerceptionNode {
    fn new(node: &Node) -> Result<Self, String> {
        let params = model_params(node)?;
        let state = Rc::new(RefCell::new(PerceptionState::default()));
        let e = |e: topic_service::Error| e.to_string();
        let keep = state.clone();
        let map = node
            .create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
                keep.borrow_mut().map = Some(m.to_map());
            })
            .map_err(e)?;
        let keep = state.clone();
        let pose = node
            .create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose = Some(convert::planar(&m.pose));
            })
            .map_err(e)?;
        let keep = state.clone();
        let detections = node
            .create_subscription(
                "/camera/detections",
                Qos::keep_last(10),
                move |m: &DetectionArray| {
                    let mut state = keep.borrow_mut();
                    state.frame = Some(convert::detections_from(m));
                    state.take_frame();
                },
            )
            .map_err(e)?;
        let accepted = state.clone();
        let server = node
            .create_action_server::<LookInto>(
                "look_into",
                |_, _| GoalResponse::AcceptAndExecute,
                |_| CancelResponse::Accept,
                move |handle| {
                    let mut state = accepted.borrow_mut();
                    let look = match &state.map {
                        Some(map) => Look::new(
                            map,
                            &handle.goal().area,
                            &params.camera,
                            params.rates.camera,
                            handle.goal().frames as usize,
                        )
                        .map_err(|e| e.to_string()),
                        None => Err("no map yet".to_owned()),
                    };
                    match look {
                        // A look starts with the latest frame.
                        Ok(look) => {
                            state.look = Some((handle, look));
                            state.take_frame();
                        }
                        Err(message) => {
                            let _ = handle.abort(LookIntoResult {
                                message,
                                ..LookIntoResult::default()
                            });
                        }
                    }
                },
            )
            .map_err(e)?;
        Ok(PerceptionNode {
            _map: map,
            _pose: pose,
            _detections: detections,
            _server: server,
        })
    }
}

/// The navigation node's state: the grid, the latest pose, the goal being driven to.
struct NavigationState {
    grid: Option<planning::solvers::grid::OccupancyGrid>,
    pose: Option<sim::Pose2>,
    goal: Option<(ServerGoalHandle<NavigateTo>, Drive)>,
    cmd_vel: Publisher<TwistMsg>,
}

impl NavigationState {
    /// One control step of the goal being driven to from the latest pose: publishes the
    /// command, and finishes the goal on arrival.
    fn control(&mut self) {
        let Some(pose) = self.pose else { return };
        let Some((handle, drive)) = &mut self.goal else {
            return;
        };
        let status = drive.step(&pose);
        let command = match status {
            DriveStatus::Driving(cmd) => TwistMsg::planar(cmd.linear, cmd.angular),
            DriveStatus::Arrived => TwistMsg::default(),
        };
        let _ = self.cmd_vel.publish(&command);
        let goal = &handle.goal().position;
        let left = nalgebra::distance(&pose.position, &Point2::new(goal.x, goal.y));
        match status {
            DriveStatus::Driving(_) => {
                let _ = handle.publish_feedback(&NavigateToFeedback {
                    distance_left: left,
                });
            }
            DriveStatus::Arrived => {
                let _ = handle.succeed(NavigateToResult {
                    success: true,
                    message: String::new(),
                });
                self.goal = None;
            }
        }
    }
}

/// `navigation`: the `navigate_to` action server following grid paths.
struct NavigationNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _server: ActionServer<NavigateTo>,
    _timer: Timer,
}

impl NavigationNode {
    fn new(node: &Node) -> Result<Self, String> {
        let params = model_params(node)?;
        let pursuit = pursuit(&params);
        let e = |e: topic_service::Error| e.to_string();
        let state = Rc::new(RefCell::new(NavigationState {
            grid: None,
            pose: None,
            goal: None,
            cmd_vel: node
                .create_publisher("/cmd_vel", Qos::keep_last(10))
                .map_err(e)?,
        }));
        let keep = state.clone();
        let map = node
            .create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
                keep.borrow_mut().grid = grid::grid(&m.to_map(), params.robot.radius).ok();
            })
            .map_err(e)?;
        let keep = state.clone();
        let pose = node
            .create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose = Some(convert::planar(&m.pose));
            })
            .map_err(e)?;
        let accepted = state.clone();
        let server = node
            .create_action_server::<NavigateTo>(
                "navigate_to",
                |_, _| GoalResponse::AcceptAndExecute,
                |_| CancelResponse::Accept,
                move |handle| {
                    let mut state = accepted.borrow_mut();
                    let g = handle.goal();
                    let to = Point2::new(g.position.x, g.position.y);
                    let heading = g.face.then_some(g.heading);
                    let drive = match (&state.grid, &state.pose) {
                        (Some(grid), Some(pose)) => {
                            Drive::new(grid, pose.position, to, heading, pursuit)
                        }
                        _ => Err("no map or pose yet".to_owned()),
                    };
                    match drive {
                        // The first command goes out at once.
                        Ok(drive) => {
                            state.goal = Some((handle, drive));
                            state.control();
                        }
                        Err(message) => {
                            let _ = handle.abort(NavigateToResult {
                                success: false,
                                message,
                            });
                        }
                    }
                },
            )
            .map_err(e)?;
        let timer = node
            .create_timer(CONTROL_PERIOD, move || state.borrow_mut().control())
            .map_err(e)?;
        Ok(NavigationNode {
            _map: map,
            _pose: pose,
            _server: server,
            _timer: timer,
        })
    }
}

/// Launches the three nodes with the launch parameters; they report the plan executor's
/// state.
pub fn launch(launch: &Launch, log: EventLog) -> Result<NodesImplementation, String> {
    let state = Rc::new(RefCell::new(ExecutorState {
        execution: Execution::Idle,
        plan: None,
        object: None,
    }));
    let (executor, perception, navigation) = (
        launch.node("plan_executor")?,
        launch.node("perception")?,
        launch.node("navigation")?,
    );
    let e = |e: topic_service::Error| e.to_string();
    let clients = Clients {
        state: state.clone(),
        look: Rc::new(executor.create_action_client("look_into").map_err(e)?),
        navigation: Rc::new(executor.create_action_client("navigate_to").map_err(e)?),
        log,
    };
    let nodes = (
        ExecutorNode::new(&executor, clients)?,
        PerceptionNode::new(&perception)?,
        NavigationNode::new(&navigation)?,
        [executor, perception, navigation],
    );
    Ok(NodesImplementation {
        nodes: Box::new(nodes),
        progress: Box::new(move || match &state.borrow().execution {
            Execution::Done(area) => Progress::Finished(Claim::Area(area.clone())),
            Execution::Failed(reason) => Progress::Failed(reason.clone()),
            _ => Progress::Running,
        }),
    })
}
