//! Task 1 in the topic-service framework: three ROS nodes in the style of ROSPlan and
//! Nav2, on the simulator's bridge (`/pose`, `/cmd_vel`) and the latched `/map`.
//!
//! - `tour_planner` keeps the map and serves `/plan_tour`: it generates the tour problem
//!   from the map's targets and the requested start pose, publishes it as PDDL on
//!   `/problem_instance` (latched, as ROSPlan's problem interface does) and answers the
//!   visit order of least cost.
//! - `plan_dispatcher` asks for the plan on the first pose it hears, then dispatches the
//!   tour: one `navigate_to` goal per target, the next when the previous one succeeded; it
//!   records the targets reached.
//! - `navigation` is the `navigate_to` action server: it plans a grid path from the latest
//!   pose to the goal and follows it, from the goal's acceptance on and then on a 10 Hz
//!   timer, publishing `/cmd_vel` and the
//!   distance left as feedback; it succeeds on arrival and aborts when there is no path.
//!
//! Every node reads its parameters (the robot's radius and speed limits) from the launch
//! parameters, and runs on simulated time (`/clock`).

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use nalgebra::Point2;
use planning::skills::path_following::{FollowStatus, PathFollower};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;
use serde_json::json;
use sim::ModelParams;
use sim::bridge::convert;
use sim::bridge::map_server::{KnownMapMsg, MAP_TOPIC};
use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
use topic_service::msg::geometry_msgs::{Point, PoseStamped, Twist as TwistMsg};
use topic_service::msg::std_msgs::String as StringMsg;
use topic_service::{
    ActionClient, ActionServer, Client, GoalStatusCode, Node, Publisher, Qos, Service,
    Subscription, Timer,
};

use super::domain;
use crate::common::pursuit::pursuit;
use crate::common::tour_msgs::{
    NavigateTo, NavigateToFeedback, NavigateToGoal, NavigateToResult, PlanTour, PlanTourRequest,
    PlanTourResponse, TourStop,
};
use crate::common::{grid, tour};
use crate::interface::{Claim, EventLog, Launch, NodesImplementation, Progress};

/// The control period of the navigation node, node (simulated) time.
const CONTROL_PERIOD: Duration = Duration::from_millis(100);

/// The robot parameters the nodes need, read from the launch parameters.
fn robot_params(node: &Node) -> Result<ModelParams, topic_service::Error> {
    let mut params = ModelParams::default();
    params.robot.radius = node.declare_parameter("robot.radius", params.robot.radius)?;
    params.robot.max_speed = node.declare_parameter("robot.max_speed", params.robot.max_speed)?;
    params.robot.max_turn_rate =
        node.declare_parameter("robot.max_turn_rate", params.robot.max_turn_rate)?;
    Ok(params)
}

fn planar(p: &Point) -> Point2<f64> {
    Point2::new(p.x, p.y)
}

/// The planner node's state: the map's grid and targets once `/map` arrived.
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
        let params = robot_params(node)?;
        let state = Rc::new(RefCell::new(PlannerState::default()));
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            let map = m.to_map();
            keep.borrow_mut().grid = grid::grid(&map, params.robot.radius)
                .ok()
                .map(|grid| (grid, domain::targets(&map)));
        })?;
        let problem = Rc::new(node.create_publisher("/problem_instance", Qos::latched())?);
        let publish = problem.clone();
        let service = node.create_service::<PlanTour>("/plan_tour", move |request| {
            let state = state.borrow();
            let Some((grid, targets)) = &state.grid else {
                return PlanTourResponse {
                    message: "no map yet".to_owned(),
                    ..PlanTourResponse::default()
                };
            };
            let start = planar(&request.start.pose.position);
            let planned = tour::problem(grid, start, targets).and_then(|problem| {
                let pddl = domain::pddl_problem(&problem);
                log.push("problem", json!({ "pddl": pddl }));
                let _ = publish.publish(&StringMsg { data: pddl });
                plan_tour(&problem).map(|plan| {
                    log.decide(tour::tour_planned(plan.order.len()));
                    plan.order
                        .iter()
                        .map(|&i| {
                            let w = &problem.waypoints()[i];
                            TourStop {
                                name: w.name.clone(),
                                position: Point {
                                    x: w.position.x,
                                    y: w.position.y,
                                    z: 0.0,
                                },
                            }
                        })
                        .collect()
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

/// Where the dispatcher stands.
#[derive(Debug, Clone, PartialEq)]
enum Dispatch {
    /// Waiting for the first pose.
    Idle,
    /// Asked for the plan.
    Planning,
    /// Navigating to the tour's stops; `next` is the index of the stop being driven to.
    Navigating { tour: Vec<TourStop>, next: usize },
    /// Every stop reached.
    Done,
    /// Failed, with the reason.
    Failed(String),
}

/// The dispatcher's state, shared with the implementation, which reports it.
struct DispatchState {
    dispatch: Dispatch,
    visited: Vec<String>,
}

/// `plan_dispatcher`: asks for the plan, then dispatches one navigation goal per stop.
struct DispatcherNode {
    _pose: Subscription<PoseStamped>,
    _planner: Rc<Client<PlanTour>>,
    _navigation: Rc<ActionClient<NavigateTo>>,
}

/// Sends the goal of the stop `next` of `tour`, or finishes the tour.
fn dispatch_next(
    state: &Rc<RefCell<DispatchState>>,
    navigation: &Rc<ActionClient<NavigateTo>>,
    log: &EventLog,
    tour: Vec<TourStop>,
    next: usize,
) {
    let Some(stop) = tour.get(next).cloned() else {
        state.borrow_mut().dispatch = Dispatch::Done;
        return;
    };
    state.borrow_mut().dispatch = Dispatch::Navigating {
        tour: tour.clone(),
        next,
    };
    let (done, client, logged) = (state.clone(), navigation.clone(), log.clone());
    let name = stop.name.clone();
    log.decide(tour::goto(&name));
    let options = SendGoalOptions::<NavigateTo>::new().result(move |outcome| match outcome {
        Ok(wrapped) if wrapped.code == GoalStatusCode::Succeeded => {
            done.borrow_mut().visited.push(name);
            dispatch_next(&done, &client, &logged, tour, next + 1);
        }
        Ok(wrapped) => {
            done.borrow_mut().dispatch = Dispatch::Failed(format!(
                "navigation to {name} ended {}: {}",
                wrapped.code.name(),
                wrapped.result.message
            ))
        }
        Err(e) => {
            done.borrow_mut().dispatch = Dispatch::Failed(format!("navigation to {name}: {e}"))
        }
    });
    if let Err(e) = navigation.async_send_goal(&NavigateToGoal { target: stop }, options) {
        state.borrow_mut().dispatch = Dispatch::Failed(format!("sending a goal: {e}"));
    }
}

impl DispatcherNode {
    fn new(
        node: &Node,
        state: Rc<RefCell<DispatchState>>,
        log: EventLog,
    ) -> Result<Self, topic_service::Error> {
        let planner = Rc::new(node.create_client::<PlanTour>("/plan_tour")?);
        let navigation = Rc::new(node.create_action_client::<NavigateTo>("navigate_to")?);
        let (client, actions) = (planner.clone(), navigation.clone());
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                if state.borrow().dispatch != Dispatch::Idle {
                    return;
                }
                state.borrow_mut().dispatch = Dispatch::Planning;
                let (planned, navigation, log) = (state.clone(), actions.clone(), log.clone());
                let sent = client.async_send_request_with_callback(
                    &PlanTourRequest { start: m.clone() },
                    move |response: &PlanTourResponse| {
                        if response.success {
                            dispatch_next(&planned, &navigation, &log, response.tour.clone(), 0);
                        } else {
                            planned.borrow_mut().dispatch =
                                Dispatch::Failed(format!("planning failed: {}", response.message));
                        }
                    },
                );
                if let Err(e) = sent {
                    state.borrow_mut().dispatch =
                        Dispatch::Failed(format!("asking for a plan: {e}"));
                }
            })?;
        Ok(DispatcherNode {
            _pose: pose,
            _planner: planner,
            _navigation: navigation,
        })
    }
}

/// The navigation node's state: the grid, the latest pose, the goal being driven to.
#[derive(Default)]
struct NavigationState {
    grid: Option<OccupancyGrid>,
    pose: Option<sim::Pose2>,
    goal: Option<(ServerGoalHandle<NavigateTo>, PathFollower)>,
}

impl NavigationState {
    /// One control step of the goal being driven to, on the latest pose: the command and
    /// the distance left as feedback, or on arrival a stop and the goal's success.
    fn drive(&mut self, cmd_vel: &Publisher<TwistMsg>) {
        let Some(pose) = self.pose else { return };
        let Some((handle, follower)) = &mut self.goal else {
            return;
        };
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
        let params = robot_params(node)?;
        let pursuit = pursuit(&params);
        let state = Rc::new(RefCell::new(NavigationState::default()));
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            keep.borrow_mut().grid = grid::grid(&m.to_map(), params.robot.radius).ok();
        })?;
        let keep = state.clone();
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose = Some(convert::planar(&m.pose));
            })?;
        let cmd_vel: Rc<Publisher<TwistMsg>> =
            Rc::new(node.create_publisher("/cmd_vel", Qos::keep_last(10))?);
        let (accepted, publish) = (state.clone(), cmd_vel.clone());
        let server = node.create_action_server::<NavigateTo>(
            "navigate_to",
            |_, _| GoalResponse::AcceptAndExecute,
            |_| CancelResponse::Accept,
            move |handle| {
                let mut state = accepted.borrow_mut();
                let target = planar(&handle.goal().target.position);
                let path = match (&state.grid, &state.pose) {
                    (Some(grid), Some(pose)) => {
                        plan_path(grid, pose.position, target, grid::SNAP_RINGS)
                            .map_err(|e| e.to_string())
                    }
                    _ => Err("no map or pose yet".to_owned()),
                };
                match path.and_then(|p| PathFollower::new(p, pursuit).map_err(|e| e.to_string())) {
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

/// Launches the three nodes with the launch parameters; they report the dispatcher's state.
pub fn launch(launch: &Launch, log: EventLog) -> Result<NodesImplementation, String> {
    let state = Rc::new(RefCell::new(DispatchState {
        dispatch: Dispatch::Idle,
        visited: Vec::new(),
    }));
    let (planner, dispatcher, navigation) = (
        launch.node("tour_planner")?,
        launch.node("plan_dispatcher")?,
        launch.node("navigation")?,
    );
    let error = |e: topic_service::Error| e.to_string();
    let nodes = (
        TourPlannerNode::new(&planner, log.clone()).map_err(error)?,
        DispatcherNode::new(&dispatcher, state.clone(), log).map_err(error)?,
        NavigationNode::new(&navigation).map_err(error)?,
        [planner, dispatcher, navigation],
    );
    Ok(NodesImplementation {
        nodes: Box::new(nodes),
        progress: Box::new(move || {
            let state = state.borrow();
            match &state.dispatch {
                Dispatch::Done => Progress::Finished(Claim::VisitOrder(state.visited.clone())),
                Dispatch::Failed(reason) => Progress::Failed(reason.clone()),
                _ => Progress::Running,
            }
        }),
    })
}
