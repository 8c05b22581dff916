//! Task 5 in the topic-service framework: six ROS nodes on the simulator's bridge
//! (`/scan`, `/pose`, `/cmd_vel`) and the latched `/map`, the deliberative layer in the
//! style of ROSPlan and Nav2 (task 1's nodes), the reactive layer a sense-act pipeline of
//! two nodes (task 2's obstacle monitor and an evasion node), and `twist_mux` arbitrating
//! the two layers' velocity commands.
//!
//! - `tour_planner` keeps the map and serves `/plan_tour`: it generates the tour problem
//!   from the map's waypoints and the requested start pose, publishes it as PDDL on
//!   `/problem_instance` (latched) and answers the visit order of least cost.
//! - `navigation` is the `navigate_to` action server: it plans a grid path from the latest
//!   pose to the goal and follows it, from the goal's acceptance on and then on a 10 Hz
//!   timer, publishing `/navigation/cmd_vel`; it succeeds on arrival, aborts when there is
//!   no path, and winds a cancelled goal down without a command.
//! - `obstacle_monitor` compares every scan on `/scan` with the map's walls and publishes
//!   on `/obstacle` whether an object the map does not explain is near (its bearing and
//!   range), or the laser is blind.
//! - `evasion` publishes, for every report of a near obstacle, the evasion from it on
//!   `/evasion/cmd_vel` (a stop while blind).
//! - `patrol_executive` asks for the plan on the first pose it hears and dispatches the
//!   tour, one `navigate_to` goal at a time, on the reactive layer's reports: on a report of
//!   a near obstacle it cancels the running goal (the interruption); on a clear report with
//!   no goal running it sends the goal of the tour's next stop, which after an interruption
//!   is the interrupted one. It records the stops reached.
//! - `twist_mux` (`topic_service::TwistMux`) forwards to `/cmd_vel` the evasion's commands
//!   above the navigation's, each valid for [`EVASION_TIMEOUT`] and [`NAVIGATION_TIMEOUT`]
//!   after it was heard, so the evasion holds the robot while it publishes and the
//!   navigation gets it back in the first period the evasion sends nothing.
//!
//! Every node reads its parameters (robot, laser and pose noise) from the launch
//! parameters, and runs on simulated time (`/clock`).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use nalgebra::Point2;
use planning::skills::hazard::{Hazard, HazardDetector};
use planning::skills::path_following::{FollowStatus, PathFollower};
use planning::skills::scan::LaserScan;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;
use serde_json::json;
use sim::bridge::convert;
use sim::bridge::map_server::{KnownMapMsg, MAP_TOPIC};
use sim::{ModelParams, Pose2};
use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
use topic_service::msg::geometry_msgs::{Point, PoseStamped, Twist as TwistMsg};
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;
use topic_service::msg::std_msgs::String as StringMsg;
use topic_service::{
    ActionClient, ActionServer, Client, GoalStatusCode, Node, ParameterValue, Publisher, Qos,
    Service, Subscription, Timer, TwistMux,
};

use super::domain;
use crate::common::hazard_msgs::ObstacleMsg;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::common::tour_msgs::{
    NavigateTo, NavigateToFeedback, NavigateToGoal, NavigateToResult, PlanTour, PlanTourRequest,
    PlanTourResponse, TourStop,
};
use crate::common::{grid, hazard, tour};
use crate::interface::{Claim, EventLog, Launch, NodesImplementation, Progress};

/// The control period of the navigation node, node (simulated) time.
const CONTROL_PERIOD: Duration = Duration::from_millis(100);
/// The navigation's velocity commands, the mux's lower input.
const NAVIGATION_CMD_VEL: &str = "/navigation/cmd_vel";
/// The evasion's velocity commands, the mux's higher input.
const EVASION_CMD_VEL: &str = "/evasion/cmd_vel";
/// How long the mux keeps the navigation's command valid, seconds: one control period and
/// a half, so a command counts in the mux's next tick and not in the one after.
pub const NAVIGATION_TIMEOUT: f64 = 0.15;
/// How long the mux keeps the evasion's command valid, seconds: half a control period. The
/// evasion commands on every scan, at the instants the mux ticks, so its command holds the
/// robot in the instant it was sent; in the first instant it sends none, the navigation's
/// command goes out, as the trees switch back to the navigation in the tick the rule stops
/// firing.
pub const EVASION_TIMEOUT: f64 = 0.05;

/// The model parameters the nodes need, read from the launch parameters.
fn model_params(node: &Node) -> Result<ModelParams, topic_service::Error> {
    let mut p = ModelParams::default();
    p.robot.radius = node.declare_parameter("robot.radius", p.robot.radius)?;
    p.robot.max_speed = node.declare_parameter("robot.max_speed", p.robot.max_speed)?;
    p.robot.max_turn_rate = node.declare_parameter("robot.max_turn_rate", p.robot.max_turn_rate)?;
    p.laser.noise_sigma = node.declare_parameter("laser.noise_sigma", p.laser.noise_sigma)?;
    p.localization.position_sigma =
        node.declare_parameter("localization.position_sigma", p.localization.position_sigma)?;
    p.localization.heading_sigma =
        node.declare_parameter("localization.heading_sigma", p.localization.heading_sigma)?;
    Ok(p)
}

fn planar(p: &Point) -> Point2<f64> {
    Point2::new(p.x, p.y)
}

fn point(p: &Point2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

/// The planner node's state: the map's grid and waypoints once `/map` arrived.
#[derive(Default)]
struct PlannerState {
    grid: Option<(OccupancyGrid, Vec<Waypoint>)>,
}

/// `tour_planner`: problem generation and tour planning behind `/plan_tour`.
struct TourPlannerNode {
    _map: Subscription<KnownMapMsg>,
    _service: Service<PlanTour>,
    _problem: Rc<Publisher<StringMsg>>,
}

impl TourPlannerNode {
    fn new(node: &Node, log: EventLog) -> Result<Self, topic_service::Error> {
        let params = model_params(node)?;
        let state = Rc::new(RefCell::new(PlannerState::default()));
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            let map = m.to_map();
            keep.borrow_mut().grid = grid::crowded(&map, params.robot.radius)
                .ok()
                .map(|grid| (grid, domain::waypoints(&map)));
        })?;
        let problem = Rc::new(node.create_publisher("/problem_instance", Qos::latched())?);
        let publish = problem.clone();
        let service = node.create_service::<PlanTour>("/plan_tour", move |request| {
            let state = state.borrow();
            let Some((grid, waypoints)) = &state.grid else {
                return PlanTourResponse {
                    message: "no map yet".to_owned(),
                    ..PlanTourResponse::default()
                };
            };
            let start = planar(&request.start.pose.position);
            let planned = tour::problem(grid, start, waypoints).and_then(|problem| {
                let pddl = domain::pddl_problem(&problem);
                log.push("problem", json!({ "pddl": pddl }));
                let _ = publish.publish(&StringMsg { data: pddl });
                plan_tour(&problem).map(|plan| {
                    log.decide(tour::tour_planned(plan.order.len()));
                    let stops = plan.order.iter().map(|&i| {
                        let w = &problem.waypoints()[i];
                        TourStop {
                            name: w.name.clone(),
                            position: point(&w.position),
                        }
                    });
                    stops.collect()
                })
            });
            match planned {
                Ok(tour) => PlanTourResponse {
                    success: true,
                    message: String::new(),
                    tour,
                },
                Err(e) => PlanTourResponse {
                    message: e.to_string(),
                    ..PlanTourResponse::default()
                },
            }
        })?;
        Ok(TourPlannerNode {
            _map: map,
            _service: service,
            _problem: problem,
        })
    }
}

/// The navigation node's state: the grid, the latest pose, the goal being driven to.
#[derive(Default)]
struct NavigationState {
    grid: Option<OccupancyGrid>,
    pose: Option<Pose2>,
    goal: Option<(ServerGoalHandle<NavigateTo>, PathFollower)>,
}

impl NavigationState {
    /// One control step of the goal being driven to, on the latest pose: the command and
    /// the distance left as feedback, or on arrival a stop and the goal's success; a
    /// cancelled goal ends without a command (the evasion commands the robot).
    fn drive(&mut self, cmd_vel: &Publisher<TwistMsg>) {
        let Some(pose) = self.pose else { return };
        let Some((handle, follower)) = &mut self.goal else {
            return;
        };
        if handle.is_canceling() {
            let _ = handle.canceled(NavigateToResult {
                success: false,
                message: "cancelled".to_owned(),
            });
            self.goal = None;
            return;
        }
        let status = follower.step(&pose.isometry());
        let left = nalgebra::distance(&pose.position, &planar(&handle.goal().target.position));
        let command = match status {
            FollowStatus::Driving(cmd) => TwistMsg::planar(cmd.linear, cmd.angular),
            FollowStatus::Arrived => TwistMsg::default(),
        };
        let _ = cmd_vel.publish(&command);
        match status {
            FollowStatus::Driving(_) => {
                let _ = handle.publish_feedback(&NavigateToFeedback {
                    distance_left: left,
                });
            }
            FollowStatus::Arrived => {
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
    fn new(node: &Node) -> Result<Self, topic_service::Error> {
        let params = model_params(node)?;
        let pursuit = pursuit(&params);
        let state = Rc::new(RefCell::new(NavigationState::default()));
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            keep.borrow_mut().grid = grid::crowded(&m.to_map(), params.robot.radius).ok();
        })?;
        let keep = state.clone();
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose = Some(convert::planar(&m.pose));
            })?;
        let cmd_vel: Rc<Publisher<TwistMsg>> =
            Rc::new(node.create_publisher(NAVIGATION_CMD_VEL, Qos::keep_last(10))?);
        let (accepted, publish) = (state.clone(), cmd_vel.clone());
        let server = node.create_action_server::<NavigateTo>(
            "navigate_to",
            |_, _| GoalResponse::AcceptAndExecute,
            |_| CancelResponse::Accept,
            move |handle| {
                let mut state = accepted.borrow_mut();
                if let Some((previous, _)) = state.goal.take() {
                    let _ = previous.abort(NavigateToResult {
                        success: false,
                        message: "preempted by a new goal".to_owned(),
                    });
                }
                let target = &handle.goal().target;
                let waypoint = Waypoint::new(target.name.clone(), planar(&target.position));
                let follower = match (&state.grid, &state.pose) {
                    (Some(grid), Some(pose)) => {
                        domain::path_to(grid, pose.position, &waypoint, pursuit)
                    }
                    _ => Err("no map or pose yet".to_owned()),
                };
                match follower {
                    Ok(follower) => {
                        state.goal = Some((handle, follower));
                        state.drive(&publish);
                    }
                    Err(message) => {
                        let _ = handle.abort(NavigateToResult {
                            success: false,
                            message,
                        });
                    }
                }
            },
        )?;
        let timer = node.create_timer(CONTROL_PERIOD, move || {
            state.borrow_mut().drive(&cmd_vel);
        })?;
        Ok(NavigationNode {
            _map: map,
            _pose: pose,
            _server: server,
            _timer: timer,
        })
    }
}

/// `obstacle_monitor`: hazard detection on `/scan` against the map.
struct ObstacleMonitorNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _scan: Subscription<LaserScanMsg>,
}

impl ObstacleMonitorNode {
    fn new(node: &Node) -> Result<Self, topic_service::Error> {
        let params = model_params(node)?;
        let detector: Rc<RefCell<Option<HazardDetector>>> = Rc::default();
        let pose: Rc<RefCell<Option<Pose2>>> = Rc::default();
        let keep = detector.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            *keep.borrow_mut() = Some(hazard::hazard_detector(&m.to_map(), &params));
        })?;
        let keep = pose.clone();
        let pose_sub =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                *keep.borrow_mut() = Some(convert::planar(&m.pose));
            })?;
        let obstacle: Publisher<ObstacleMsg> =
            node.create_publisher("/obstacle", Qos::keep_last(10))?;
        let scan =
            node.create_subscription("/scan", Qos::keep_last(10), move |m: &LaserScanMsg| {
                let (mut detector, pose) = (detector.borrow_mut(), pose.borrow());
                let (Some(detector), Some(pose)) = (detector.as_mut(), pose.as_ref()) else {
                    return;
                };
                let scan = scan(&convert::scan(m));
                let mut msg = ObstacleMsg {
                    header: m.header.clone(),
                    ..ObstacleMsg::default()
                };
                match detector.detect(&scan, &pose.isometry()) {
                    Some(Hazard::Blind) => msg.blind = true,
                    Some(Hazard::Obstacle {
                        bearing,
                        range,
                        position,
                    }) => {
                        msg.near = true;
                        msg.bearing = bearing;
                        msg.range = range;
                        msg.position = point(&position);
                    }
                    None => {}
                }
                let _ = obstacle.publish(&msg);
            })?;
        Ok(ObstacleMonitorNode {
            _map: map,
            _pose: pose_sub,
            _scan: scan,
        })
    }
}

/// The hazard an obstacle report describes, if any.
fn reported_hazard(m: &ObstacleMsg) -> Option<Hazard> {
    if m.blind {
        Some(Hazard::Blind)
    } else if m.near {
        Some(Hazard::Obstacle {
            bearing: m.bearing,
            range: m.range,
            position: planar(&m.position),
        })
    } else {
        None
    }
}

/// `evasion`: the evasion from every reported obstacle, on the mux's higher input.
struct EvasionNode {
    _scan: Subscription<LaserScanMsg>,
    _obstacle: Subscription<ObstacleMsg>,
}

impl EvasionNode {
    fn new(node: &Node, log: EventLog) -> Result<Self, topic_service::Error> {
        let latest: Rc<RefCell<Option<LaserScan>>> = Rc::default();
        let keep = latest.clone();
        let scan_sub =
            node.create_subscription("/scan", Qos::keep_last(10), move |m: &LaserScanMsg| {
                *keep.borrow_mut() = Some(scan(&convert::scan(m)));
            })?;
        let cmd_vel: Publisher<TwistMsg> =
            node.create_publisher(EVASION_CMD_VEL, Qos::keep_last(10))?;
        let mut evading = false;
        let obstacle =
            node.create_subscription("/obstacle", Qos::keep_last(10), move |m: &ObstacleMsg| {
                let (hazard, scan) = (reported_hazard(m), latest.borrow());
                match (hazard, scan.as_ref()) {
                    (Some(hazard), Some(scan)) => {
                        if !evading {
                            log.decide(domain::evasion_started());
                            evading = true;
                        }
                        let cmd = hazard::evade(&hazard, scan);
                        let _ = cmd_vel.publish(&TwistMsg::planar(cmd.linear, cmd.angular));
                    }
                    _ if evading => {
                        log.decide(domain::evasion_ended());
                        evading = false;
                    }
                    _ => {}
                }
            })?;
        Ok(EvasionNode {
            _scan: scan_sub,
            _obstacle: obstacle,
        })
    }
}

/// Where the executive stands.
#[derive(Debug, Clone, PartialEq)]
enum Stage {
    /// Waiting for the first pose.
    Idle,
    /// Asked for the plan.
    Planning,
    /// Executing the tour.
    Touring,
    /// Every stop reached.
    Done,
    /// Failed, with the reason.
    Failed(String),
}

/// The executive's state, shared with the implementation, which reports it.
struct ExecutiveState {
    stage: Stage,
    tour: Vec<TourStop>,
    visited: Vec<String>,
    /// A goal is out: sent, neither finished nor cancelled.
    navigating: bool,
    /// The latest report holds an obstacle (or a blind laser).
    obstacle: bool,
}

/// The executive's state and its action client, which its callbacks share.
#[derive(Clone)]
struct Executive {
    state: Rc<RefCell<ExecutiveState>>,
    navigation: Rc<ActionClient<NavigateTo>>,
    log: EventLog,
}

impl Executive {
    /// Sends the goal of the tour's next stop, unless the tour is done.
    fn dispatch(&self) {
        let mut state = self.state.borrow_mut();
        let Some(stop) = state.tour.get(state.visited.len()).cloned() else {
            state.stage = Stage::Done;
            return;
        };
        state.navigating = true;
        drop(state);
        self.log.decide(tour::goto(&stop.name));
        let done = self.clone();
        let name = stop.name.clone();
        let options = SendGoalOptions::<NavigateTo>::new().result(move |outcome| {
            let mut state = done.state.borrow_mut();
            match outcome {
                Ok(wrapped) if wrapped.code == GoalStatusCode::Succeeded => {
                    state.visited.push(name);
                    state.navigating = false;
                    if state.visited.len() == state.tour.len() {
                        state.stage = Stage::Done;
                    }
                }
                Ok(wrapped) if wrapped.code == GoalStatusCode::Canceled => {}
                Ok(wrapped) => {
                    state.stage = Stage::Failed(format!(
                        "navigation to {name} ended {}: {}",
                        wrapped.code.name(),
                        wrapped.result.message
                    ))
                }
                Err(e) => state.stage = Stage::Failed(format!("navigation to {name}: {e}")),
            }
        });
        if let Err(e) = self
            .navigation
            .async_send_goal(&NavigateToGoal { target: stop }, options)
        {
            self.state.borrow_mut().stage = Stage::Failed(format!("sending a goal: {e}"));
        }
    }

    /// Acts on a report of the reactive layer: interrupts the running goal when an
    /// obstacle is near, else resumes the tour when no goal runs.
    fn report(&self, obstacle: bool) {
        let mut state = self.state.borrow_mut();
        state.obstacle = obstacle;
        if state.stage != Stage::Touring {
            return;
        }
        if !obstacle && !state.navigating {
            drop(state);
            self.dispatch();
        } else if obstacle && state.navigating {
            state.navigating = false;
            if let Err(e) = self.navigation.async_cancel_all_goals() {
                state.stage = Stage::Failed(format!("cancelling a goal: {e}"));
            }
        }
    }
}

/// `patrol_executive`: asks for the plan, then dispatches and interrupts the tour's goals.
struct ExecutiveNode {
    _pose: Subscription<PoseStamped>,
    _obstacle: Subscription<ObstacleMsg>,
    _planner: Rc<Client<PlanTour>>,
}

impl ExecutiveNode {
    fn new(node: &Node, executive: &Executive) -> Result<Self, topic_service::Error> {
        let planner = Rc::new(node.create_client::<PlanTour>("/plan_tour")?);
        let (client, plan) = (planner.clone(), executive.clone());
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                if plan.state.borrow().stage != Stage::Idle {
                    return;
                }
                plan.state.borrow_mut().stage = Stage::Planning;
                let planned = plan.clone();
                let sent = client.async_send_request_with_callback(
                    &PlanTourRequest { start: m.clone() },
                    move |response: &PlanTourResponse| {
                        let mut state = planned.state.borrow_mut();
                        if !response.success {
                            state.stage =
                                Stage::Failed(format!("planning failed: {}", response.message));
                            return;
                        }
                        state.tour = response.tour.clone();
                        state.stage = Stage::Touring;
                        let obstacle = state.obstacle;
                        drop(state);
                        planned.report(obstacle);
                    },
                );
                if let Err(e) = sent {
                    plan.state.borrow_mut().stage =
                        Stage::Failed(format!("asking for a plan: {e}"));
                }
            })?;
        let reports = executive.clone();
        let obstacle =
            node.create_subscription("/obstacle", Qos::keep_last(10), move |m: &ObstacleMsg| {
                reports.report(reported_hazard(m).is_some());
            })?;
        Ok(ExecutiveNode {
            _pose: pose,
            _obstacle: obstacle,
            _planner: planner,
        })
    }
}

/// The multiplexer's parameters: the evasion above the navigation, valid for
/// [`EVASION_TIMEOUT`] and [`NAVIGATION_TIMEOUT`], ticking at the control rate into
/// `/cmd_vel`.
fn mux_parameters() -> Vec<(&'static str, ParameterValue)> {
    vec![
        ("topics.navigation.topic", NAVIGATION_CMD_VEL.into()),
        ("topics.navigation.timeout", NAVIGATION_TIMEOUT.into()),
        ("topics.navigation.priority", 10_i64.into()),
        ("topics.evasion.topic", EVASION_CMD_VEL.into()),
        ("topics.evasion.timeout", EVASION_TIMEOUT.into()),
        ("topics.evasion.priority", 100_i64.into()),
        ("output_topic", "/cmd_vel".into()),
        ("publish_rate", (1.0 / CONTROL_PERIOD.as_secs_f64()).into()),
    ]
}

/// Launches the six nodes with the launch parameters; they report the executive's state.
pub fn launch(launch: &Launch, log: EventLog) -> Result<NodesImplementation, String> {
    let error = |e: topic_service::Error| e.to_string();
    let (planner, navigation, monitor, evasion, executive) = (
        launch.node("tour_planner")?,
        launch.node("navigation")?,
        launch.node("obstacle_monitor")?,
        launch.node("evasion")?,
        launch.node("patrol_executive")?,
    );
    let options = mux_parameters()
        .into_iter()
        .fold(launch.node_options(), |o, (k, v)| {
            o.parameter_override(k, v)
        });
    let mux = launch
        .executor
        .create_node_with_options("twist_mux", options)
        .map_err(error)?;
    let state = Rc::new(RefCell::new(ExecutiveState {
        stage: Stage::Idle,
        tour: Vec::new(),
        visited: Vec::new(),
        navigating: false,
        obstacle: false,
    }));
    let client = executive
        .create_action_client::<NavigateTo>("navigate_to")
        .map_err(error)?;
    let dispatcher = Executive {
        state: state.clone(),
        navigation: Rc::new(client),
        log: log.clone(),
    };
    let nodes = (
        TourPlannerNode::new(&planner, log.clone()).map_err(error)?,
        NavigationNode::new(&navigation).map_err(error)?,
        ObstacleMonitorNode::new(&monitor).map_err(error)?,
        EvasionNode::new(&evasion, log).map_err(error)?,
        ExecutiveNode::new(&executive, &dispatcher).map_err(error)?,
        TwistMux::new(&mux).map_err(error)?,
        [planner, navigation, monitor, evasion, executive, mux],
    );
    Ok(NodesImplementation {
        nodes: Box::new(nodes),
        progress: Box::new(move || {
            let state = state.borrow();
            match &state.stage {
                Stage::Done => Progress::Finished(Claim::VisitOrder(state.visited.clone())),
                Stage::Failed(reason) => Progress::Failed(reason.clone()),
                _ => Progress::Running,
            }
        }),
    })
}
