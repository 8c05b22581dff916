//! Task 2 in the classical behavior-tree framework: one tree of stock nodes
//! (`classical_bt.xml`: a ReactiveFallback over three ReactiveSequences, each a condition
//! and an action, in priority order: evade an obstacle the map does not explain, approach
//! the recognized target, search the floor) with task-written leaves. The conditions hand
//! what they found to their actions on the blackboard (`{hazard}`, `{target}`, `{goal}`);
//! the tree succeeds only when `Approach` reaches the target (the other actions keep
//! running). A failing action leaves its reason in the entry `error`.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{BtError, Factory, StatefulAction, Status, TickCtx, input_port_of, output_port};
use nalgebra::Point2;
use planning::skills::command::VelocityCommand;
use planning::skills::coverage::Coverage;
use planning::skills::goal_seeking::{GoalSeeker, SeekStatus};
use planning::skills::hazard::Hazard;
use planning::solvers::grid::OccupancyGrid;
use sim::Twist;

use super::domain;
use crate::common::scan::scan;
use crate::common::{grid, hazard};
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};

/// The tree, in BehaviorTree.CPP v4 XML.
const TREE: &str = include_str!("classical_bt.xml");

fn drive(robot: &Robot, cmd: VelocityCommand) {
    robot
        .borrow_mut()
        .command(Twist::new(cmd.linear, cmd.angular));
}

/// `Evade`: drives away from `{hazard}` (stands still while blind); runs until halted.
struct Evade {
    robot: Robot,
    log: EventLog,
}

impl Evade {
    fn react(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.log.rule_holds(hazard::EVADE);
        let hazard: Hazard = ctx.input("hazard")?;
        let scan = scan(self.robot.borrow().scan());
        drive(&self.robot, hazard::evade(&hazard, &scan));
        Ok(Status::Running)
    }
}

impl StatefulAction for Evade {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.react(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.react(ctx)
    }
}

/// `Approach`: drives to `{target}`, the target's estimated position; succeeds there.
struct Approach {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    seeker: GoalSeeker,
}

impl Approach {
    fn go(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.log.rule_holds(domain::APPROACH);
        let target: Point2<f64> = ctx.input("target")?;
        let pose = self.robot.borrow().pose().pose.isometry();
        match self.seeker.step(&self.grid, &pose, target) {
            SeekStatus::Driving(cmd) => {
                drive(&self.robot, cmd);
                Ok(Status::Running)
            }
            SeekStatus::Arrived => {
                drive(&self.robot, VelocityCommand::STOP);
                Ok(Status::Success)
            }
            SeekStatus::Unreachable(reason) => {
                let written = ctx.blackboard().set("error", reason);
                written.map_err(|kind| ctx.error(kind))?;
                Ok(Status::Failure)
            }
        }
    }
}

impl StatefulAction for Approach {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.go(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.go(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.seeker.reset();
    }
}

/// `Search`: drives to `{goal}`, the search wander's goal; gives up goals it cannot
/// reach; runs until halted.
struct Search {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    coverage: Rc<RefCell<Coverage>>,
    seeker: GoalSeeker,
}

impl Search {
    fn go(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.log.rule_holds(domain::SEARCH);
        let goal: Point2<f64> = ctx.input("goal")?;
        let pose = self.robot.borrow().pose().pose.isometry();
        match self.seeker.step(&self.grid, &pose, goal) {
            SeekStatus::Driving(cmd) => drive(&self.robot, cmd),
            SeekStatus::Arrived => drive(&self.robot, VelocityCommand::STOP),
            SeekStatus::Unreachable(_) => {
                self.coverage.borrow_mut().abandon_goal();
                drive(&self.robot, VelocityCommand::STOP);
            }
        }
        Ok(Status::Running)
    }
}

impl StatefulAction for Search {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.go(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.go(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.seeker.reset();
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
    let coverage = Rc::new(RefCell::new(
        domain::coverage(map, &grid, params, knowledge.seed).map_err(|e| e.to_string())?,
    ));
    let detector = Rc::new(RefCell::new(hazard::hazard_detector(map, params)));
    let sighting = Rc::new(RefCell::new(domain::sighting(params)));
    let (approach, search) = (
        domain::approach_seeker(params),
        domain::search_seeker(params),
    );
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));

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
    let r = robot.clone();
    factory.register_simple_condition(
        "TargetSeen",
        vec![output_port::<Point2<f64>>("target")],
        move |ctx| {
            let robot = r.borrow();
            let seen = domain::target_detections(robot.detections());
            let pose = robot.pose().pose.isometry();
            let mut sighting = sighting.borrow_mut();
            sighting.update(robot.time(), &pose, &seen);
            match sighting.confirmed() {
                Some(target) => ctx.set_output("target", target).map(|()| true),
                None => Ok(false),
            }
        },
    );
    let (r, g, l) = (robot.clone(), grid.clone(), log.clone());
    factory.register_stateful_action(
        "Approach",
        vec![input_port_of::<Point2<f64>>("target")],
        move || Approach {
            robot: r.clone(),
            log: l.clone(),
            grid: g.clone(),
            seeker: approach.clone(),
        },
    );
    let (r, g, c) = (robot.clone(), grid.clone(), coverage.clone());
    factory.register_simple_condition(
        "SearchGoal",
        vec![output_port::<Point2<f64>>("goal")],
        move |ctx| {
            let robot = r.borrow();
            let pose = robot.pose().pose.isometry();
            let mut coverage = c.borrow_mut();
            coverage.observe(&pose);
            match coverage.goal(&g, &pose, robot.time()) {
                Some(goal) => ctx.set_output("goal", goal).map(|()| true),
                None => Ok(false),
            }
        },
    );
    let (r, l) = (robot.clone(), log.clone());
    factory.register_stateful_action(
        "Search",
        vec![input_port_of::<Point2<f64>>("goal")],
        move || Search {
            robot: r.clone(),
            log: l.clone(),
            grid: grid.clone(),
            coverage: coverage.clone(),
            seeker: search.clone(),
        },
    );

    let tree = factory
        .build_from_xml(TREE, "t2_searching/classical_bt.xml")
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Entry("error"),
        claim: Box::new(|_| Ok(Claim::Done)),
    })
}
