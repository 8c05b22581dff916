//! Task 1 in the classical behavior-tree framework: one tree of stock nodes
//! (`classical_bt.xml`: a Sequence that generates the tour problem, plans the tour, then
//! repeats "take the next target, navigate to it" once per target) with task-written
//! leaves. Leaves exchange the problem, the tour and the current target on the
//! blackboard; a failing leaf leaves its reason in the entry `error`.

use std::rc::Rc;

use classical_bt::{
    BtError, Factory, StatefulAction, Status, TickCtx, inout_port, input_port_of, output_port,
};
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::Twist;

use super::domain;
use crate::common::pursuit::pursuit;
use crate::common::{grid, tour};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

/// The tree, in BehaviorTree.CPP v4 XML.
const TREE: &str = include_str!("classical_bt.xml");

/// Fails the leaf with `reason`, left in the blackboard entry `error`.
fn fail(ctx: &mut TickCtx<'_>, reason: String) -> Result<Status, BtError> {
    let written = ctx.blackboard().set("error", reason);
    written.map_err(|kind| ctx.error(kind))?;
    Ok(Status::Failure)
}

/// `NavigateTo`: plans a grid path to `{target}` and follows it; on arrival appends the
/// target's name to `{visited}`.
struct NavigateTo {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    pursuit: PursuitParams,
    goal: Option<(String, PathFollower)>,
}

impl NavigateTo {
    fn follow(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let Some((name, follower)) = &mut self.goal else {
            return fail(ctx, "no path to follow".to_owned());
        };
        let mut robot = self.robot.borrow_mut();
        match follower.step(&robot.pose().pose.isometry()) {
            FollowStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Ok(Status::Running)
            }
            FollowStatus::Arrived => {
                robot.command(Twist::default());
                let mut visited: Vec<String> = ctx.input("visited")?;
                visited.push(name.clone());
                ctx.set_output("visited", visited)?;
                Ok(Status::Success)
            }
        }
    }
}

impl StatefulAction for NavigateTo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let target: Waypoint = ctx.input("target")?;
        self.log.decide(tour::goto(&target.name));
        let here = self.robot.borrow().pose().pose.position;
        let follower = plan_path(&self.grid, here, target.position, grid::SNAP_RINGS)
            .map_err(|e| e.to_string())
            .and_then(|path| PathFollower::new(path, self.pursuit).map_err(|e| e.to_string()));
        match follower {
            Ok(follower) => self.goal = Some((target.name, follower)),
            Err(reason) => return fail(ctx, format!("no path to {}: {reason}", target.name)),
        }
        self.follow(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.follow(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.robot.borrow_mut().command(Twist::default());
    }
}

/// Registers the leaves and builds the tree.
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
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));

    let (r, g, problem_log) = (robot.clone(), grid.clone(), log.clone());
    factory.register_simple_action(
        "GenerateTourProblem",
        vec![output_port::<TourProblem>("problem")],
        move |ctx| {
            let here = r.borrow().pose().pose.position;
            match tour::problem(&g, here, &targets) {
                Ok(problem) => {
                    problem_log.push("problem", json!({ "pddl": domain::pddl_problem(&problem) }));
                    ctx.set_output("problem", problem)?;
                    Ok(Status::Success)
                }
                Err(e) => fail(ctx, e.to_string()),
            }
        },
    );
    let plan_log = log.clone();
    factory.register_simple_action(
        "PlanTour",
        vec![
            input_port_of::<TourProblem>("problem"),
            output_port::<Vec<Waypoint>>("tour"),
            output_port::<i32>("length"),
        ],
        move |ctx| {
            let plan = ctx.with_input("problem", |problem: &TourProblem| {
                plan_tour(problem).map(|plan| {
                    let tour: Vec<Waypoint> = plan
                        .order
                        .iter()
                        .map(|&i| problem.waypoints()[i].clone())
                        .collect();
                    tour
                })
            })?;
            match plan {
                Ok(tour) => {
                    plan_log.decide(tour::tour_planned(tour.len()));
                    ctx.set_output("length", tour.len() as i32)?;
                    ctx.set_output("tour", tour)?;
                    Ok(Status::Success)
                }
                Err(e) => fail(ctx, e.to_string()),
            }
        },
    );
    factory.register_simple_action(
        "NextTarget",
        vec![
            inout_port::<Vec<Waypoint>>("tour"),
            output_port::<Waypoint>("target"),
        ],
        |ctx| {
            let mut tour: Vec<Waypoint> = ctx.input("tour")?;
            if tour.is_empty() {
                return fail(ctx, "the tour has no target left".to_owned());
            }
            let next = tour.remove(0);
            ctx.set_output("tour", tour)?;
            ctx.set_output("target", next)?;
            Ok(Status::Success)
        },
    );
    let (r, l) = (robot.clone(), log.clone());
    factory.register_stateful_action(
        "NavigateTo",
        vec![
            input_port_of::<Waypoint>("target"),
            inout_port::<Vec<String>>("visited"),
        ],
        move || NavigateTo {
            robot: r.clone(),
            log: l.clone(),
            grid: grid.clone(),
            pursuit,
            goal: None,
        },
    );

    let mut tree = factory
        .build_from_xml(TREE, "t1_navigation/classical_bt.xml")
        .map_err(|e| e.to_string())?;
    tree.blackboard()
        .set("visited", Vec::<String>::new())
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Entry("error"),
        claim: Box::new(|tree| {
            let visited = tree.blackboard().get::<Vec<String>>("visited");
            visited.map(Claim::VisitOrder).map_err(|e| e.to_string())
        }),
    })
}
