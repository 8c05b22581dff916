//! Task 3 planned online in the classical behavior-tree framework (derived from
//! `t3_exploration/classical_bt.rs`, with DESPOT's [`OnlinePlan`] in place of the policy
//! graph): one tree of stock nodes (`classical_bt.xml`) that plans the first operator, then,
//! in a loop, dispatches the
//! current node's operator with a Switch on its name in the blackboard entry `operator`
//! (drive to a vantage point; look; declare: drive, place the object, approach it) and moves
//! to the next node, planned on the observation; the loop ends when the operator is `done`.
//! Task-written leaves exchange the node, its operator, the robot's location and the last
//! observation on the blackboard; a failing leaf leaves its reason in the entry `error`.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{
    BtError, Factory, StatefulAction, Status, TickCtx, input_port, input_port_of, output_port,
};
use planning::skills::path_following::PursuitParams;
use planning::solvers::grid::OccupancyGrid;
use sim::{KnownMap, ModelParams, Twist};

use super::OnlinePlan;
use crate::common::grid;
use crate::common::pursuit::pursuit;
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};
use crate::t3_exploration::domain::{self, Drive, DriveStatus, Look, LookStatus, Operator};

/// The tree, in BehaviorTree.CPP v4 XML.
const TREE: &str = include_str!("classical_bt.xml");

/// The operator entry's value once the plan is complete.
const DONE: &str = "done";

/// Fails the leaf with `reason`, left in the blackboard entry `error`.
fn fail(ctx: &mut TickCtx<'_>, reason: String) -> Result<Status, BtError> {
    let written = ctx.blackboard().set("error", reason);
    written.map_err(|kind| ctx.error(kind))?;
    Ok(Status::Failure)
}

/// What the leaves share: the online plan, and the last look taken.
#[derive(Default)]
struct Shared {
    plan: Option<OnlinePlan>,
    look: Option<Look>,
}

/// Writes `node`'s operator and location to the blackboard.
fn enter(ctx: &mut TickCtx<'_>, plan: &OnlinePlan, node: usize) -> Result<(), BtError> {
    ctx.set_output("node", node)?;
    ctx.set_output("operator", plan.operator(node).name())?;
    ctx.set_output("location", plan.location(node).unwrap_or("").to_owned())
}

/// `DriveTo` (a vantage point, the first stage of `{node}`'s operator) and `Approach` (the
/// object the last look placed; writes the area to `{declared}` on arrival).
struct NavigateTo {
    robot: Robot,
    log: EventLog,
    grid: Rc<OccupancyGrid>,
    pursuit: PursuitParams,
    shared: Rc<RefCell<Shared>>,
    approach: bool,
    drive: Option<Drive>,
}

impl NavigateTo {
    fn drive(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let Some(drive) = &mut self.drive else {
            return fail(ctx, "no drive in progress".to_owned());
        };
        let mut robot = self.robot.borrow_mut();
        match drive.step(&robot.pose().pose) {
            DriveStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Ok(Status::Running)
            }
            DriveStatus::Arrived => {
                robot.command(Twist::default());
                drop(robot);
                if self.approach {
                    let area: String = ctx.input("area")?;
                    ctx.set_output("declared", area)?;
                }
                Ok(Status::Success)
            }
        }
    }
}

impl StatefulAction for NavigateTo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let area: String = ctx.input("area")?;
        let here = self.robot.borrow().pose().pose.position;
        let shared = self.shared.borrow();
        let goal = match (&shared.plan, self.approach) {
            (Some(plan), false) => {
                let node: usize = ctx.input("node")?;
                domain::operator_started(&self.log, node, plan.operator(node));
                let v = plan.vantage(&area);
                Ok((v.position, Some(v.heading)))
            }
            (_, true) => shared
                .look
                .as_ref()
                .and_then(Look::object)
                .map(|p| (p, None))
                .ok_or_else(|| format!("the look into {area} saw no object to approach")),
            (None, false) => Err("no plan yet".to_owned()),
        };
        let drive = goal.and_then(|(to, h)| Drive::new(&self.grid, here, to, h, self.pursuit));
        drop(shared);
        match drive {
            Ok(drive) => self.drive = Some(drive),
            Err(reason) => return fail(ctx, reason),
        }
        self.drive(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.drive(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {
        self.robot.borrow_mut().command(Twist::default());
    }
}

/// `LookInto` (the plan's look at `{node}`, writing its observation) and `PlaceObject` (a
/// declaration's longer look that places the object): hold still while a look into
/// `{area}` takes its frames.
struct LookInto {
    frames: usize,
    log: EventLog,
    robot: Robot,
    map: KnownMap,
    params: ModelParams,
    shared: Rc<RefCell<Shared>>,
}

impl LookInto {
    fn look(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let mut robot = self.robot.borrow_mut();
        robot.command(Twist::default());
        let (pose, frame) = (robot.pose().pose, robot.detections().clone());
        drop(robot);
        let status = match &mut self.shared.borrow_mut().look {
            Some(look) => look.add(&pose, &frame),
            None => LookStatus::Failed("no look in progress".to_owned()),
        };
        match status {
            LookStatus::Looking => Ok(Status::Running),
            LookStatus::Observed(z) => {
                if self.frames == domain::LOOK_FRAMES {
                    ctx.set_output("observation", z.to_owned())?;
                }
                Ok(Status::Success)
            }
            LookStatus::Failed(reason) => fail(ctx, reason),
        }
    }
}

impl StatefulAction for LookInto {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let area: String = ctx.input("area")?;
        if self.frames == domain::LOOK_FRAMES {
            let node: usize = ctx.input("node")?;
            domain::operator_started(&self.log, node, &Operator::Look);
        }
        match Look::new(
            &self.map,
            &area,
            &self.params.camera,
            self.params.rates.camera,
            self.frames,
        ) {
            Ok(look) => self.shared.borrow_mut().look = Some(look),
            Err(e) => return fail(ctx, e.to_string()),
        }
        self.look(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.look(ctx)
    }

    fn on_halted(&mut self, _: &mut TickCtx<'_>) {}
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
    let pursuit = pursuit(&knowledge.params);
    let shared = Rc::new(RefCell::new(Shared::default()));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let entering = || {
        vec![
            output_port::<usize>("node"),
            output_port::<String>("operator"),
            output_port::<String>("location"),
        ]
    };

    let (s, l) = (shared.clone(), log.clone());
    let (map, params) = (knowledge.map.clone(), knowledge.params.clone());
    factory.register_simple_action(
        "PlanOperator",
        entering(),
        move |ctx| match OnlinePlan::solve(&map, &params.camera) {
            Ok(plan) => {
                plan.announce(&l);
                enter(ctx, &plan, plan.start())?;
                s.borrow_mut().plan = Some(plan);
                Ok(Status::Success)
            }
            Err(e) => fail(ctx, e.to_string()),
        },
    );
    let (s, l) = (shared.clone(), log.clone());
    let mut ports = entering();
    ports.push(input_port_of::<usize>("node"));
    ports.push(input_port_of::<String>("observation"));
    factory.register_simple_action("NextOperator", ports, move |ctx| {
        let node: usize = ctx.input("node")?;
        let mut shared = s.borrow_mut();
        let Some(plan) = &mut shared.plan else {
            return fail(ctx, "no plan yet".to_owned());
        };
        let operator = plan.operator(node).clone();
        let observation = match operator {
            Operator::Look => Some(ctx.input::<String>("observation")?),
            _ => None,
        };
        domain::operator_done(&l, node, &operator, observation.as_deref());
        if let Operator::Declare(_) = operator {
            ctx.set_output("operator", DONE.to_owned())?;
            return Ok(Status::Success);
        }
        let z = observation.as_deref().unwrap_or(domain::OBSERVATIONS[0]);
        match plan.next(node, z) {
            Some(next) => {
                plan.announce(&l);
                enter(ctx, plan, next)?;
                Ok(Status::Success)
            }
            None => fail(
                ctx,
                format!("the plan has no branch after {} on {z}", operator.name()),
            ),
        }
    });
    for (id, approach) in [("DriveTo", false), ("Approach", true)] {
        let mut ports = vec![input_port::<String>("area")];
        if approach {
            ports.push(output_port::<String>("declared"));
        } else {
            ports.push(input_port_of::<usize>("node"));
        }
        let (r, g, s, l) = (robot.clone(), grid.clone(), shared.clone(), log.clone());
        factory.register_stateful_action(id, ports, move || NavigateTo {
            robot: r.clone(),
            log: l.clone(),
            grid: g.clone(),
            pursuit,
            shared: s.clone(),
            approach,
            drive: None,
        });
    }
    for (id, frames) in [
        ("LookInto", domain::LOOK_FRAMES),
        ("PlaceObject", domain::PLACE_FRAMES),
    ] {
        let mut ports = vec![input_port::<String>("area")];
        if frames == domain::LOOK_FRAMES {
            ports.push(output_port::<String>("observation"));
            ports.push(input_port_of::<usize>("node"));
        }
        let (r, s, l) = (robot.clone(), shared.clone(), log.clone());
        let (map, params) = (knowledge.map.clone(), knowledge.params.clone());
        factory.register_stateful_action(id, ports, move || LookInto {
            frames,
            log: l.clone(),
            robot: r.clone(),
            map: map.clone(),
            params: params.clone(),
            shared: s.clone(),
        });
    }

    let tree = factory
        .build_from_xml(TREE, "t3_exploration/online/classical_bt.xml")
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Entry("error"),
        claim: Box::new(|tree| {
            let declared = tree.blackboard().get::<String>("declared");
            declared
                .map(Claim::Area)
                .map_err(|e| format!("the plan ended without a declaration: {e}"))
        }),
    })
}
