//! Task 5 in Structural-BT: the hybrid paradigm (`paradigms::hybrid`, the paper's
//! Algorithm 3). An S-P structure senses the tour problem and plans the tour once; a P-A/S
//! structure executes it with a navigation actor, in its resume mode, while an S-A
//! pipeline watches for obstacles the map does not explain. When it triggers, only the
//! running `goto` is halted, the evasion runs, and then the P-A/S structure resumes at the
//! interrupted `goto`, which plans its path again. The task writes only the sensors, the
//! planner and the actors.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{Factory, NodeSpec, TreeDocument};
use planning::skills::command::VelocityCommand;
use planning::skills::hazard::{Hazard, HazardDetector};
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::Twist;
use structural_bt::compose::{handling, plan_act_sense, sense_act, sense_plan};
use structural_bt::paradigms::hybrid;
use structural_bt::{Act, Actor, Framework, Operator, Planner, Sensor, SequentialPlan};

use super::domain;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::common::{grid, hazard, tour};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

fn drive(robot: &Robot, cmd: VelocityCommand) {
    robot
        .borrow_mut()
        .command(Twist::new(cmd.linear, cmd.angular));
}

/// The plan's one operator: go to a waypoint.
#[derive(Clone, Debug)]
struct Goto(Waypoint);

impl Operator for Goto {
    fn name(&self) -> &str {
        "goto"
    }
}

type Tour = SequentialPlan<Goto>;

/// Generates the tour problem from the map, the waypoints and the robot's pose estimate.
struct GenerateTourProblem {
    robot: Robot,
    grid: Rc<OccupancyGrid>,
    waypoints: Vec<Waypoint>,
    log: EventLog,
}

impl Sensor for GenerateTourProblem {
    type Input = ();
    type Output = TourProblem;

    fn sense(&mut self, _: &()) -> Result<TourProblem, String> {
        let here = self.robot.borrow().pose().pose.position;
        let problem =
            tour::problem(&self.grid, here, &self.waypoints).map_err(|e| e.to_string())?;
        self.log
            .push("problem", json!({ "pddl": domain::pddl_problem(&problem) }));
        Ok(problem)
    }
}

/// Plans the visit order of least cost.
struct PlanTour {
    log: EventLog,
}

impl Planner for PlanTour {
    type Problem = TourProblem;
    type Plan = Tour;

    fn plan(&mut self, problem: &TourProblem) -> Result<Tour, String> {
        let planned = plan_tour(problem).map_err(|e| e.to_string())?;
        self.log.decide(tour::tour_planned(planned.order.len()));
        let goals = planned
            .order
            .iter()
            .map(|&i| Goto(problem.waypoints()[i].clone()));
        Ok(SequentialPlan::new(goals.collect()))
    }
}

/// Drives to a waypoint: plans a grid path from the robot's pose and follows it; a halt
/// forgets the path (the evasion commands the robot).
struct NavigateTo {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    pursuit: PursuitParams,
    follower: Option<PathFollower>,
    visited: Rc<RefCell<Vec<String>>>,
}

impl Actor for NavigateTo {
    type Operator = Goto;

    fn start(&mut self, goto: &Goto) -> Act {
        self.log.decide(tour::goto(&goto.0.name));
        let here = self.robot.borrow().pose().pose.position;
        match domain::path_to(&self.grid, here, &goto.0, self.pursuit) {
            Ok(follower) => self.follower = Some(follower),
            Err(reason) => return Act::Failure(reason),
        }
        self.resume(goto)
    }

    fn resume(&mut self, goto: &Goto) -> Act {
        let Some(follower) = &mut self.follower else {
            return Act::Failure("no path to follow".to_owned());
        };
        let pose = self.robot.borrow().pose().pose.isometry();
        match follower.step(&pose) {
            FollowStatus::Driving(cmd) => {
                drive(&self.robot, cmd);
                Act::Running
            }
            FollowStatus::Arrived => {
                drive(&self.robot, VelocityCommand::STOP);
                self.visited.borrow_mut().push(goto.0.name.clone());
                Act::Success
            }
        }
    }

    fn halt(&mut self) {
        self.follower = None;
    }
}

/// `ObstacleNear`: the laser sees an object the map does not explain nearby, or nothing.
struct ObstacleNear {
    robot: Robot,
    detector: HazardDetector,
}

impl Sensor for ObstacleNear {
    type Input = ();
    type Output = Option<Hazard>;

    fn sense(&mut self, _: &()) -> Result<Option<Hazard>, String> {
        let robot = self.robot.borrow();
        let scan = scan(robot.scan());
        Ok(self.detector.detect(&scan, &robot.pose().pose.isometry()))
    }
}

/// `Evade`: drives away from the hazard (stands still while blind); runs until preempted.
struct Evade {
    robot: Robot,
    log: EventLog,
}

impl Actor for Evade {
    type Operator = Hazard;

    fn start(&mut self, hazard: &Hazard) -> Act {
        self.log.decide(domain::evasion_started());
        self.resume(hazard)
    }

    fn resume(&mut self, hazard: &Hazard) -> Act {
        let scan = scan(self.robot.borrow().scan());
        drive(&self.robot, hazard::evade(hazard, &scan));
        Act::Running
    }

    fn halt(&mut self) {
        self.log.decide(domain::evasion_ended());
    }
}

/// Registers the task's sensors, planner and actors, composes the hybrid paradigm and
/// builds the tree.
pub fn build(setup: &TreeSetup) -> Result<TreeImplementation, String> {
    let TreeSetup {
        knowledge,
        robot,
        log,
        ..
    } = setup;
    let (map, params) = (&knowledge.map, &knowledge.params);
    let grid = Rc::new(grid::crowded(map, params.robot.radius).map_err(|e| e.to_string())?);
    let waypoints = domain::waypoints(map);
    let pursuit = pursuit(params);
    let detector = hazard::hazard_detector(map, params);
    let visited = Rc::new(RefCell::new(Vec::new()));
    let failure = Rc::new(RefCell::new(None));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let mut framework = Framework::with_factory(factory);
    let (r1, r2, r3, r4) = (robot.clone(), robot.clone(), robot.clone(), robot.clone());
    let (l1, l2, l3, l4) = (log.clone(), log.clone(), log.clone(), log.clone());
    let (g, v, f) = (grid.clone(), visited.clone(), failure.clone());
    framework
        .sensor("GenerateTourProblem", move || GenerateTourProblem {
            robot: r1.clone(),
            grid: g.clone(),
            waypoints: waypoints.clone(),
            log: l1.clone(),
        })
        .planner("PlanTour", move || PlanTour { log: l2.clone() })
        .actor("NavigateTo", move || NavigateTo {
            robot: r2.clone(),
            log: l3.clone(),
            grid: grid.clone(),
            pursuit,
            follower: None,
            visited: v.clone(),
        })
        .plan_act_sense::<Tour>("ExecuteTour")
        .condition("ObstacleNear", move || ObstacleNear {
            robot: r3.clone(),
            detector: detector.clone(),
        })
        .actor("Evade", move || Evade {
            robot: r4.clone(),
            log: l4.clone(),
        })
        .on_failure(move |failure| *f.borrow_mut() = Some(failure.to_string()));
    let root = hybrid(
        [sense_act(
            NodeSpec::new("ObstacleNear"),
            NodeSpec::new("Evade"),
        )],
        sense_plan(
            NodeSpec::new("GenerateTourProblem"),
            NodeSpec::new("PlanTour"),
            "tour",
        ),
        plan_act_sense(
            "ExecuteTour",
            "tour",
            [handling(NodeSpec::new("NavigateTo"), &["goto"])],
        ),
    );
    let tree = framework
        .build(TreeDocument::single("Patrol", root))
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Observed(failure),
        claim: Box::new(move |_| Ok(Claim::VisitOrder(visited.borrow().clone()))),
    })
}
