//! Task 2 in the topic-service framework: two ROS nodes on the simulator's bridge
//! (`/scan`, `/pose`, `/camera/detections`, `/cmd_vel`) and the latched `/map`.
//!
//! - `obstacle_monitor` compares every scan on `/scan` with the map's walls and publishes
//!   on `/obstacle` whether an object the map does not explain is near (its bearing and
//!   range), or the laser is blind.
//! - `behaviour_arbiter` owns `/cmd_vel` and holds the priorities as its own logic: once per
//!   instant, when that instant's obstacle report and camera frame are both in (an
//!   exact-time synchronizer), it evades the obstacle if one is near, else looks for the
//!   target in the frame and approaches it once confirmed (the task is done when it
//!   arrives there), else searches the floor with the seeded search wander; a behaviour
//!   that loses the arbitration forgets its path. The target's confirmation sees only the
//!   frames of the instants at which no obstacle was near, as a condition of a lower
//!   priority does in a reactive fallback.
//!
//! Every node reads its parameters (robot, laser, camera and pose noise, the seed) from the
//! launch parameters, and runs on simulated time (`/clock`).

use std::cell::RefCell;
use std::rc::Rc;

use nalgebra::Point2;
use planning::skills::command::VelocityCommand;
use planning::skills::coverage::Coverage;
use planning::skills::goal_seeking::{GoalSeeker, SeekStatus};
use planning::skills::hazard::{Hazard, HazardDetector};
use planning::skills::scan::LaserScan;
use planning::skills::sighting::TargetSighting;
use planning::solvers::grid::OccupancyGrid;
use sim::bridge::convert;
use sim::bridge::map_server::{KnownMapMsg, MAP_TOPIC, SEED_PARAMETER};
use sim::{Detections, ModelParams, Pose2};
use topic_service::msg::geometry_msgs::{Point, PoseStamped, Twist as TwistMsg};
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;
use topic_service::{Node, Publisher, Qos, Subscription};

use super::domain;
use crate::common::hazard_msgs::ObstacleMsg;
use crate::common::scan::scan;
use crate::common::{grid, hazard};
use crate::interface::{Claim, EventLog, Launch, NodesImplementation, Progress};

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
    p.camera.field_of_view =
        node.declare_parameter("camera.field_of_view", p.camera.field_of_view)?;
    p.camera.distance_sigma_fraction = node.declare_parameter(
        "camera.distance_sigma_fraction",
        p.camera.distance_sigma_fraction,
    )?;
    Ok(p)
}

fn point(p: &Point2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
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

/// The behaviour that drove in the last control period.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Behaviour {
    Idle,
    Evade,
    Approach,
    Search,
}

/// Where the arbiter stands, shared with the implementation, which reports it.
#[derive(Debug, Clone, PartialEq)]
enum Outcome {
    Searching,
    Reached,
    Failed(String),
}

/// The arbiter's inputs and behaviours.
struct ArbiterState {
    params: ModelParams,
    seed: u64,
    map: Option<(Rc<OccupancyGrid>, Coverage)>,
    pose: Option<(f64, Pose2)>,
    scan: Option<LaserScan>,
    /// The latest obstacle report and its scan's time.
    obstacle: (f64, Option<Hazard>),
    /// The latest camera frame.
    frame: Option<Detections>,
    /// The target's confirmation from the frames the arbitration looked at.
    sighting: TargetSighting,
    /// The time of the reports the arbiter last acted on.
    acted: Option<f64>,
    approach: GoalSeeker,
    search: GoalSeeker,
    active: Behaviour,
    outcome: Outcome,
    log: EventLog,
}

impl ArbiterState {
    /// Acts once per instant, when the obstacle report and the camera frame of the same
    /// instant are both in (an exact-time synchronizer, as ROS's `message_filters` has): the
    /// arbitration then sees the sensors of its own instant, as a tree ticked after the
    /// step does.
    fn control(&mut self, cmd_vel: &Publisher<TwistMsg>) {
        let instant = self.obstacle.0;
        let framed = self.frame.as_ref().is_some_and(|f| f.stamp == instant);
        if self.outcome != Outcome::Searching || !framed || self.acted == Some(instant) {
            return;
        }
        self.acted = Some(instant);
        if let Some(cmd) = self.arbitrate() {
            let _ = cmd_vel.publish(&TwistMsg::planar(cmd.linear, cmd.angular));
        }
    }

    /// One control period: the first behaviour whose condition holds drives.
    fn arbitrate(&mut self) -> Option<VelocityCommand> {
        let (now, pose) = self.pose?;
        let pose = pose.isometry();
        let (grid, coverage) = self.map.as_mut()?;
        let (command, behaviour) = 'chosen: {
            if let (Some(hazard), Some(scan)) = (&self.obstacle.1, &self.scan) {
                break 'chosen (hazard::evade(hazard, scan), Behaviour::Evade);
            }
            if let Some(frame) = &self.frame {
                let seen = domain::target_detections(frame);
                self.sighting.update(frame.stamp, &pose, &seen);
            }
            if let Some(target) = self.sighting.confirmed() {
                match self.approach.step(grid, &pose, target) {
                    SeekStatus::Driving(cmd) => break 'chosen (cmd, Behaviour::Approach),
                    SeekStatus::Arrived => {
                        self.outcome = Outcome::Reached;
                        break 'chosen (VelocityCommand::STOP, Behaviour::Approach);
                    }
                    SeekStatus::Unreachable(_) => {}
                }
            }
            coverage.observe(&pose);
            let Some(goal) = coverage.goal(grid, &pose, now) else {
                self.outcome = Outcome::Failed("no place left to search".to_owned());
                break 'chosen (VelocityCommand::STOP, Behaviour::Idle);
            };
            match self.search.step(grid, &pose, goal) {
                SeekStatus::Driving(cmd) => (cmd, Behaviour::Search),
                SeekStatus::Arrived => (VelocityCommand::STOP, Behaviour::Search),
                SeekStatus::Unreachable(_) => {
                    coverage.abandon_goal();
                    (VelocityCommand::STOP, Behaviour::Search)
                }
            }
        };
        match behaviour {
            Behaviour::Evade => self.log.rule_holds(hazard::EVADE),
            Behaviour::Approach => self.log.rule_holds(domain::APPROACH),
            Behaviour::Search => self.log.rule_holds(domain::SEARCH),
            Behaviour::Idle => {}
        }
        if behaviour != self.active {
            match self.active {
                Behaviour::Approach => self.approach.reset(),
                Behaviour::Search => self.search.reset(),
                Behaviour::Evade | Behaviour::Idle => {}
            }
            self.active = behaviour;
        }
        Some(command)
    }
}

/// `behaviour_arbiter`: the prioritized behaviours behind `/cmd_vel`.
struct ArbiterNode {
    _map: Subscription<KnownMapMsg>,
    _pose: Subscription<PoseStamped>,
    _scan: Subscription<LaserScanMsg>,
    _obstacle: Subscription<ObstacleMsg>,
    _camera: Subscription<DetectionArray>,
}

impl ArbiterNode {
    fn new(node: &Node, state: Rc<RefCell<ArbiterState>>) -> Result<Self, topic_service::Error> {
        let keep = state.clone();
        let map = node.create_subscription(MAP_TOPIC, Qos::latched(), move |m: &KnownMapMsg| {
            let mut state = keep.borrow_mut();
            let map = m.to_map();
            let built = grid::crowded(&map, state.params.robot.radius).and_then(|grid| {
                domain::coverage(&map, &grid, &state.params, state.seed)
                    .map(|coverage| (Rc::new(grid), coverage))
            });
            match built {
                Ok(built) => state.map = Some(built),
                Err(e) => state.outcome = Outcome::Failed(format!("the map: {e}")),
            }
        })?;
        let keep = state.clone();
        let pose =
            node.create_subscription("/pose", Qos::keep_last(10), move |m: &PoseStamped| {
                keep.borrow_mut().pose =
                    Some((convert::seconds(&m.header.stamp), convert::planar(&m.pose)));
            })?;
        let keep = state.clone();
        let scan =
            node.create_subscription("/scan", Qos::keep_last(10), move |m: &LaserScanMsg| {
                keep.borrow_mut().scan = Some(scan(&convert::scan(m)));
            })?;
        let cmd_vel: Rc<Publisher<TwistMsg>> =
            Rc::new(node.create_publisher("/cmd_vel", Qos::keep_last(10))?);
        let (keep, publish) = (state.clone(), cmd_vel.clone());
        let obstacle =
            node.create_subscription("/obstacle", Qos::keep_last(10), move |m: &ObstacleMsg| {
                let hazard = if m.blind {
                    Some(Hazard::Blind)
                } else if m.near {
                    Some(Hazard::Obstacle {
                        bearing: m.bearing,
                        range: m.range,
                        position: Point2::new(m.position.x, m.position.y),
                    })
                } else {
                    None
                };
                let mut state = keep.borrow_mut();
                state.obstacle = (convert::seconds(&m.header.stamp), hazard);
                state.control(&publish);
            })?;
        let keep = state.clone();
        let camera = node.create_subscription(
            "/camera/detections",
            Qos::keep_last(10),
            move |m: &DetectionArray| {
                let mut state = keep.borrow_mut();
                state.frame = Some(convert::detections_from(m));
                state.control(&cmd_vel);
            },
        )?;
        Ok(ArbiterNode {
            _map: map,
            _pose: pose,
            _scan: scan,
            _obstacle: obstacle,
            _camera: camera,
        })
    }
}

/// Launches the two nodes with the launch parameters; they report the arbiter's outcome.
pub fn launch(launch: &Launch, log: EventLog) -> Result<NodesImplementation, String> {
    let (monitor, arbiter) = (
        launch.node("obstacle_monitor")?,
        launch.node("behaviour_arbiter")?,
    );
    let error = |e: topic_service::Error| e.to_string();
    let params = model_params(&arbiter).map_err(error)?;
    let seed: i64 = arbiter
        .declare_parameter(SEED_PARAMETER, 0)
        .map_err(error)?;
    let state = Rc::new(RefCell::new(ArbiterState {
        approach: domain::approach_seeker(&params),
        search: domain::search_seeker(&params),
        sighting: domain::sighting(&params),
        params,
        seed: seed as u64,
        map: None,
        pose: None,
        scan: None,
        obstacle: (f64::NAN, None),
        frame: None,
        acted: None,
        active: Behaviour::Idle,
        outcome: Outcome::Searching,
        log,
    }));
    let nodes = (
        ObstacleMonitorNode::new(&monitor).map_err(error)?,
        ArbiterNode::new(&arbiter, state.clone()).map_err(error)?,
        [monitor, arbiter],
    );
    Ok(NodesImplementation {
        nodes: Box::new(nodes),
        progress: Box::new(move || match &state.borrow().outcome {
            Outcome::Reached => Progress::Finished(Claim::Done),
            Outcome::Failed(reason) => Progress::Failed(reason.clone()),
            Outcome::Searching => Progress::Running,
        }),
    })
}
