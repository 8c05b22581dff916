//! Task 5 in the classical behavior-tree framework: one tree of stock nodes
//! (`classical_bt.xml`) with task-written leaves, in BehaviorTree.CPP's idioms for a plan
//! under a reactive guard. A Sequence generates the tour problem and plans the tour once;
//! then a ReactiveFallback ticks, every tick, a ReactiveSequence of `ObstacleNear` and
//! `Evade` before the tour, the SubTree `Tour`, which it halts while the evasion runs. The
//! tour keeps running until no stop is left (KeepRunningUntilFailure over `NextStop` and
//! `NavigateTo`), then `TourDone` confirms that every stop was visited. Progress lives in
//! the blackboard (`{visited}`), so a halted tour resumes at the interrupted stop, whose
//! `NavigateTo` plans its path again. The SubTree remaps `tour`, `visited` and `error`: a
//! failure reason written inside it reaches the caller only through the remapped `error`.

use std::rc::Rc;

use classical_bt::{
    BtError, Factory, StatefulAction, Status, TickCtx, inout_port, input_port_of, output_port,
};
use planning::skills::command::VelocityCommand;
use planning::skills::hazard::Hazard;
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use serde_json::json;
use sim::Twist;

use super::domain;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::common::{grid, hazard, tour};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

/// The tree, in BehaviorTree.CPP v4 XML.
const TREE: &str = include_str!("classical_bt.xml");

fn drive(robot: &Robot, cmd: VelocityCommand) {
    robot
        .borrow_mut()
        .command(Twist::new(cmd.linear, cmd.angular));
}

/// Fails the leaf with `reason`, left in the blackboard entry `error`.
fn fail(ctx: &mut TickCtx<'_>, reason: String) -> Result<Status, BtError> {
    let written = ctx.blackboard().set("error", reason);
    written.map_err(|kind| ctx.error(kind))?;
    Ok(Status::Failure)
}

/// `NavigateTo`: plans a grid path to `{stop}` and follows it; on arrival appends the
/// stop's name to `{visited}`. A halt forgets the path (the evasion commands the robot).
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
        let pose = self.robot.borrow().pose().pose.isometry();
        match follower.step(&pose) {
            FollowStatus::Driving(cmd) => {
                drive(&self.robot, cmd);
                Ok(Status::Running)
            }
            FollowStatus::Arrived => {
                drive(&self.robot, VelocityCommand::STOP);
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
        let stop: Waypoint = ctx.input("stop")?;
        self.log.decide(tour::goto(&stop.name));
        let here = self.robot.borrow().pose().pose.position;
        match domain::path_to(&self.grid, here, &stop, self.pursuit) {
            Ok(follower) => self.goal = Some((stop.name, follower)),
            Err(reason) => return fail(ctx, reason),
        }
        self.follow(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.follow(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.goal = None;
    }
}

/// `Evade`: drives away from `{hazard}` (stands still while blind); runs until halted.
struct Evade {
    robot: Robot,
    log: EventLog,
}

impl Evade {
    fn react(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let hazard: Hazard = ctx.input("hazard")?;
        let scan = scan(self.robot.borrow().scan());
        drive(&self.robot, hazard::evade(&hazard, &scan));
        Ok(Status::Running)
    }
}

impl StatefulAction for Evade {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.log.decide(domain::evasion_started());
        self.react(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.react(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.log.decide(domain::evasion_ended());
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
    let (map, params) = (&knowledge.map, &knowledge.params);
    let grid = Rc::new(grid::crowded(map, params.robot.radius).map_err(|e| e.to_string())?);
    let waypoints = domain::waypoints(map);
    let pursuit = pursuit(params);
    let detector = std::cell::RefCell::new(hazard::hazard_detector(map, params));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));

    let (r, g, problem_log) = (robot.clone(), grid.clone(), log.clone());
    factory.register_simple_action(
        "GenerateTourProblem",
        vec![output_port::<TourProblem>("problem")],
        move |ctx| {
            let here = r.borrow().pose().pose.position;
            match tour::problem(&g, here, &waypoints) {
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
        ],
        move |ctx| {
            let plan = ctx.with_input("problem", |problem: &TourProblem| {
                plan_tour(problem).map(|plan| {
                    let stops: Vec<Waypoint> = plan
                        .order
                        .iter()
                        .map(|&i| problem.waypoints()[i].clone())
                        .collect();
                    stops
                })
            })?;
            match plan {
                Ok(stops) => {
                    plan_log.decide(tour::tour_planned(stops.len()));
                    ctx.set_output("tour", stops)?;
                    Ok(Status::Success)
                }
                Err(e) => fail(ctx, e.to_string()),
            }
        },
    );
    factory.register_simple_condition(
        "NextStop",
        vec![
            input_port_of::<Vec<Waypoint>>("tour"),
            input_port_of::<Vec<String>>("visited"),
            output_port::<Waypoint>("stop"),
        ],
        |ctx| {
            let done = ctx.with_input("visited", |visited: &Vec<String>| visited.len())?;
            let next = ctx.with_input("tour", |stops: &Vec<Waypoint>| stops.get(done).cloned())?;
            match next {
                Some(stop) => ctx.set_output("stop", stop).map(|()| true),
                None => Ok(false),
            }
        },
    );
    factory.register_simple_condition(
        "TourDone",
        vec![
            input_port_of::<Vec<Waypoint>>("tour"),
            input_port_of::<Vec<String>>("visited"),
        ],
        |ctx| {
            let done = ctx.with_input("visited", |visited: &Vec<String>| visited.len())?;
            ctx.with_input("tour", |stops: &Vec<Waypoint>| stops.len() == done)
        },
    );
    let (r, l) = (robot.clone(), log.clone());
    factory.register_stateful_action(
        "NavigateTo",
        vec![
            input_port_of::<Waypoint>("stop"),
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
    let r = robot.clone();
    factory.register_simple_condition(
        "ObstacleNear",
        vec![output_port::<Hazard>("hazard")],
        move |ctx| {
            let robot = r.borrow();
            let scan = scan(robot.scan());
            let found = detector
                .borrow_mut()
                .detect(&scan, &robot.pose().pose.isometry());
            match found {
                Some(hazard) => ctx.set_output("hazard", hazard).map(|()| true),
                None => Ok(false),
            }
        },
    );
    let (r, l) = (robot.clone(), log.clone());
    factory.register_stateful_action(
        "Evade",
        vec![input_port_of::<Hazard>("hazard")],
        move || Evade {
            robot: r.clone(),
            log: l.clone(),
        },
    );

    let mut tree = factory
        .build_from_xml(TREE, "t5_patrol/classical_bt.xml")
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
