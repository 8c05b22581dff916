//! Task 1 in Structural-BT: the hierarchical paradigm, an S-P structure (the problem
//! generator senses the tour problem, the tour planner plans the visit order) feeding a
//! P-A structure that executes the tour with a navigation actor. The task writes only the
//! sensor, the planner and the actor.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{Factory, NodeSpec, TreeDocument};
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::Twist;
use structural_bt::compose::{handling, plan_act_sense, sense_plan};
use structural_bt::paradigms::hierarchical;
use structural_bt::{Act, Actor, Framework, Operator, Planner, Sensor, SequentialPlan};

use super::domain;
use crate::common::pursuit::pursuit;
use crate::common::{grid, tour};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

/// The plan's one operator: go to a target.
#[derive(Clone, Debug)]
struct Goto(Waypoint);

impl Operator for Goto {
    fn name(&self) -> &str {
        "goto"
    }
}

type Tour = SequentialPlan<Goto>;

/// Generates the tour problem from the map, the targets and the robot's pose estimate.
struct GenerateTourProblem {
    robot: Robot,
    grid: Rc<OccupancyGrid>,
    targets: Vec<Waypoint>,
    log: EventLog,
}

impl Sensor for GenerateTourProblem {
    type Input = ();
    type Output = TourProblem;

    fn sense(&mut self, _: &()) -> Result<TourProblem, String> {
        let here = self.robot.borrow().pose().pose.position;
        let problem = tour::problem(&self.grid, here, &self.targets).map_err(|e| e.to_string())?;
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
        let tour = plan_tour(problem).map_err(|e| e.to_string())?;
        self.log.decide(tour::tour_planned(tour.order.len()));
        let goals = tour
            .order
            .iter()
            .map(|&i| Goto(problem.waypoints()[i].clone()));
        Ok(SequentialPlan::new(goals.collect()))
    }
}

/// Drives to a target: plans a grid path from the robot's pose and follows it.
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
        let path = plan_path(&self.grid, here, goto.0.position, grid::SNAP_RINGS);
        match path
            .map_err(|e| e.to_string())
            .and_then(|path| PathFollower::new(path, self.pursuit).map_err(|e| e.to_string()))
        {
            Ok(follower) => self.follower = Some(follower),
            Err(reason) => return Act::Failure(reason),
        }
        self.resume(goto)
    }

    fn resume(&mut self, goto: &Goto) -> Act {
        let Some(follower) = &mut self.follower else {
            return Act::Failure("no path to follow".to_owned());
        };
        let mut robot = self.robot.borrow_mut();
        match follower.step(&robot.pose().pose.isometry()) {
            FollowStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Act::Running
            }
            FollowStatus::Arrived => {
                robot.command(Twist::default());
                self.visited.borrow_mut().push(goto.0.name.clone());
                Act::Success
            }
        }
    }

    fn halt(&mut self) {
        self.robot.borrow_mut().command(Twist::default());
    }
}

/// Registers the task's sensor, planner and actor, composes the hierarchical paradigm and
/// builds the tree.
pub fn build(setup: &TreeSetup) -> Result<TreeImplementation, String> {
    let TreeSetup {
        knowledge,
        robot,
        log,
        ..
    } = setup;
    let grid = Rc::new(
        grid::grid(&knowledge.map, knowledge.params.robot.radius).map_err(|e| e.to_string())?,
    );
    let targets = domain::targets(&knowledge.map);
    let pursuit = pursuit(&knowledge.params);
    let visited = Rc::new(RefCell::new(Vec::new()));
    let failure = Rc::new(RefCell::new(None));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let mut framework = Framework::with_factory(factory);
    let (r, g, l) = (robot.clone(), grid.clone(), log.clone());
    let (r2, v, f) = (robot.clone(), visited.clone(), failure.clone());
    let (l2, l3) = (log.clone(), log.clone());
    framework
        .sensor("GenerateTourProblem", move || GenerateTourProblem {
            robot: r.clone(),
            grid: g.clone(),
            targets: targets.clone(),
            log: l.clone(),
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
        .on_failure(move |failure| *f.borrow_mut() = Some(failure.to_string()));
    let root = hierarchical(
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
        .build(TreeDocument::single("Navigation", root))
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Observed(failure),
        claim: Box::new(move |_| Ok(Claim::VisitOrder(visited.borrow().clone()))),
    })
}
