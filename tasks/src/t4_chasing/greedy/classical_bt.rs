//! Task 4 with the greedy chase in the classical behavior-tree framework (derived from
//! `t4_chasing/classical_bt.rs`, `PlanMove` taking the greedy chase's move in place of
//! DESPOT's): one tree of stock nodes
//! (`classical_bt.xml`: a ReactiveFallback that succeeds as soon as `TargetCaught` holds,
//! over a KeepRunningUntilFailure loop of "update the belief, plan one move, execute it")
//! with task-written leaves. `ExecuteMove` finishes when the robot enters another cell or
//! the reading changes, so the loop replans while the robot is under way. Leaves exchange
//! the belief, the observation and the move on the blackboard; a failing leaf leaves its reason
//! in the entry `error`.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{BtError, Factory, StatefulAction, Status, TickCtx, input_port_of, output_port};
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use serde_json::json;
use sim::Twist;

use super::GreedyPlanner;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::interface::{Claim, FailureReason, Robot, TreeImplementation, TreeSetup};
use crate::t4_chasing::domain::{self, Belief, CellMap, ChaseModel, Observation, Reading, Sensing};

/// The tree, in BehaviorTree.CPP v4 XML.
const TREE: &str = include_str!("classical_bt.xml");

/// A planned move: its direction, the cell it starts from and the reading it was planned
/// on.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Move {
    direction: usize,
    from: u32,
    reading: Option<Reading>,
}

/// Fails the leaf with `reason`, left in the blackboard entry `error`.
fn fail(ctx: &mut TickCtx<'_>, reason: String) -> Result<Status, BtError> {
    let written = ctx.blackboard().set("error", reason);
    written.map_err(|kind| ctx.error(kind))?;
    Ok(Status::Failure)
}

/// The observation of the robot's latest scan at its pose estimate.
fn observe(robot: &Robot, sensing: &mut Sensing) -> Option<Observation> {
    let robot = robot.borrow();
    let pose = robot.pose().pose.isometry();
    sensing.observe(&scan(robot.scan()), &pose)
}

/// Why an observation failed.
const OFF_THE_MAP: &str = "the pose estimate lies on no cell of the map";

/// `ExecuteMove`: drives `{move}` until the robot enters another cell or the reading
/// changes.
struct ExecuteMove {
    robot: Robot,
    sensing: Sensing,
    cells: Rc<CellMap>,
    pursuit: PursuitParams,
    current: Option<(Move, PathFollower)>,
}

impl ExecuteMove {
    fn drive(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let Some(observation) = observe(&self.robot, &mut self.sensing) else {
            return fail(ctx, OFF_THE_MAP.to_owned());
        };
        let Some((step, follower)) = &mut self.current else {
            return fail(ctx, "no move to execute".to_owned());
        };
        if observation.robot != step.from || observation.reading != step.reading {
            return Ok(Status::Success);
        }
        let mut robot = self.robot.borrow_mut();
        match follower.step(&robot.pose().pose.isometry()) {
            FollowStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Ok(Status::Running)
            }
            FollowStatus::Arrived => Ok(Status::Success),
        }
    }
}

impl StatefulAction for ExecuteMove {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let step: Move = ctx.input("move")?;
        let path = domain::move_path(&self.cells, step.from, step.direction);
        match PathFollower::new(path, self.pursuit) {
            Ok(follower) => self.current = Some((step, follower)),
            Err(e) => return fail(ctx, e.to_string()),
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

/// Registers the leaves and builds the tree.
pub fn build(setup: &TreeSetup) -> Result<TreeImplementation, String> {
    let TreeSetup {
        knowledge,
        robot,
        log,
        ..
    } = setup;
    let params = &knowledge.params;
    let map = &knowledge.map;
    let cells = Rc::new(CellMap::new(
        map,
        params.robot.radius,
        params.laser.range_max,
    ));
    let model = Rc::new(ChaseModel::new(cells.clone(), params));
    let pursuit = pursuit(params);
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));

    let (r, sensing) = (
        robot.clone(),
        Rc::new(RefCell::new(Sensing::new(map, cells.clone(), params))),
    );
    factory.register_simple_condition("TargetCaught", vec![], move |_| {
        Ok(observe(&r, &mut sensing.borrow_mut()).is_some_and(|l| l.caught))
    });
    let (r, m, belief_log) = (robot.clone(), model.clone(), log.clone());
    let sensing = Rc::new(RefCell::new(Sensing::new(map, cells.clone(), params)));
    let belief = Rc::new(RefCell::new(Belief::new(&model, knowledge.seed)));
    factory.register_simple_action(
        "UpdateBelief",
        vec![
            output_port::<Belief>("belief"),
            output_port::<Observation>("observation"),
        ],
        move |ctx| {
            let Some(observation) = observe(&r, &mut sensing.borrow_mut()) else {
                return fail(ctx, OFF_THE_MAP.to_owned());
            };
            let time = r.borrow().time();
            let mut belief = belief.borrow_mut();
            if let Err(e) = belief.update(&m, &observation, time) {
                return fail(ctx, e.to_string());
            }
            if belief_log.is_recording() {
                belief_log.push(
                    "belief",
                    json!({
                        "cells": belief.support(),
                        "reading": format!("{:?}", observation.reading),
                    }),
                );
            }
            ctx.set_output("belief", belief.clone())?;
            ctx.set_output("observation", observation)?;
            Ok(Status::Success)
        },
    );
    let (m, plan_log) = (model.clone(), log.clone());
    let planner = Rc::new(RefCell::new(GreedyPlanner::new(&model)));
    factory.register_simple_action(
        "PlanMove",
        vec![
            input_port_of::<Belief>("belief"),
            input_port_of::<Observation>("observation"),
            output_port::<Move>("move"),
        ],
        move |ctx| {
            let direction = ctx.with_input("belief", |b: &Belief| {
                planner.borrow_mut().plan(&m, b.particles())
            })?;
            let observation: Observation = ctx.input("observation")?;
            plan_log.decide(domain::move_chosen(direction, &observation));
            ctx.set_output(
                "move",
                Move {
                    direction,
                    from: observation.robot,
                    reading: observation.reading,
                },
            )?;
            Ok(Status::Success)
        },
    );
    let r = robot.clone();
    let (map, params) = (map.clone(), params.clone());
    factory.register_stateful_action(
        "ExecuteMove",
        vec![input_port_of::<Move>("move")],
        move || ExecuteMove {
            robot: r.clone(),
            sensing: Sensing::new(&map, cells.clone(), &params),
            cells: cells.clone(),
            pursuit,
            current: None,
        },
    );

    let tree = factory
        .build_from_xml(TREE, "t4_chasing/greedy/classical_bt.xml")
        .map_err(|e| e.to_string())?;
    let stop = robot.clone();
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Entry("error"),
        claim: Box::new(move |_| {
            stop.borrow_mut().command(Twist::default());
            Ok(Claim::Done)
        }),
    })
}
