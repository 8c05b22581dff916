//! Task 4 with the greedy chase in Structural-BT (derived from `t4_chasing/structural_bt.rs`,
//! the planner `PlanMove` taking the greedy chase's move in place of DESPOT's): the online
//! probabilistic paradigm. Until the `TargetCaught`
//! goal condition holds, an S-P structure senses (`UpdateBelief`: the tracker's observation
//! updates the particle belief) and plans the next operator (`PlanMove`: the greedy chase's move), and
//! a P-A structure (`ExecutePlan`) executes it with the `ExecuteMove` actor, which drives
//! towards the next cell and finishes when the robot enters another cell or the reading
//! changes, so the next step replans while the robot is still under way. The task writes
//! only the sensors, the planner and the actor.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{Factory, NodeSpec, TreeDocument};
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use serde_json::json;
use sim::Twist;
use structural_bt::compose::{handling, plan_act_sense, sense_plan};
use structural_bt::paradigms::online_probabilistic;
use structural_bt::{Act, Actor, Framework, NextOperator, Operator, Planner, Sensor};

use super::GreedyPlanner;
use crate::common::pursuit::pursuit;
use crate::common::scan::scan;
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};
use crate::t4_chasing::domain::{self, Belief, CellMap, ChaseModel, Observation, Reading, Sensing};

/// The plan's one operator: a move from a cell, planned on a reading.
#[derive(Clone, Debug)]
struct Move {
    direction: usize,
    from: u32,
    reading: Option<Reading>,
}

impl Operator for Move {
    fn name(&self) -> &str {
        "move"
    }
}

/// The observation of the robot's latest scan at its pose estimate.
fn observe(robot: &Robot, sensing: &mut Sensing) -> Result<Observation, String> {
    let robot = robot.borrow();
    let pose = robot.pose().pose.isometry();
    sensing
        .observe(&scan(robot.scan()), &pose)
        .ok_or_else(|| "the pose estimate lies on no cell of the map".to_owned())
}

/// What the planner plans from: the belief after the latest observation, and that
/// observation.
struct Problem {
    belief: Belief,
    observation: Observation,
}

/// Looks at the scan and updates the belief.
struct UpdateBelief {
    robot: Robot,
    sensing: Sensing,
    model: Rc<ChaseModel>,
    belief: Belief,
    log: EventLog,
}

impl Sensor for UpdateBelief {
    type Input = ();
    type Output = Problem;

    fn sense(&mut self, _: &()) -> Result<Problem, String> {
        let observation = observe(&self.robot, &mut self.sensing)?;
        let time = self.robot.borrow().time();
        self.belief
            .update(&self.model, &observation, time)
            .map_err(|e| e.to_string())?;
        if self.log.is_recording() {
            self.log.push(
                "belief",
                json!({
                    "cells": self.belief.support(),
                    "reading": format!("{:?}", observation.reading),
                }),
            );
        }
        Ok(Problem {
            belief: self.belief.clone(),
            observation,
        })
    }
}

/// Whether the target is within the catch distance.
struct TargetCaught {
    robot: Robot,
    sensing: Sensing,
}

impl Sensor for TargetCaught {
    type Input = ();
    type Output = Option<()>;

    fn sense(&mut self, _: &()) -> Result<Option<()>, String> {
        Ok(observe(&self.robot, &mut self.sensing)?
            .caught
            .then_some(()))
    }
}

/// Plans the next move with the greedy chase.
struct PlanMove {
    model: Rc<ChaseModel>,
    planner: GreedyPlanner,
    log: EventLog,
}

impl Planner for PlanMove {
    type Problem = Problem;
    type Plan = NextOperator<Move>;

    fn plan(&mut self, problem: &Problem) -> Result<NextOperator<Move>, String> {
        let direction = self.planner.plan(&self.model, problem.belief.particles());
        self.log
            .decide(domain::move_chosen(direction, &problem.observation));
        Ok(NextOperator(Move {
            direction,
            from: problem.observation.robot,
            reading: problem.observation.reading,
        }))
    }
}

/// Drives a move until the robot enters another cell or the reading changes.
struct ExecuteMove {
    robot: Robot,
    sensing: Sensing,
    cells: Rc<CellMap>,
    pursuit: PursuitParams,
    follower: Option<PathFollower>,
}

impl Actor for ExecuteMove {
    type Operator = Move;

    fn start(&mut self, step: &Move) -> Act {
        let path = domain::move_path(&self.cells, step.from, step.direction);
        match PathFollower::new(path, self.pursuit) {
            Ok(f) => self.follower = Some(f),
            Err(e) => return Act::Failure(e.to_string()),
        }
        self.resume(step)
    }

    fn resume(&mut self, step: &Move) -> Act {
        let observation = match observe(&self.robot, &mut self.sensing) {
            Ok(observation) => observation,
            Err(reason) => return Act::Failure(reason),
        };
        if observation.robot != step.from || observation.reading != step.reading {
            return Act::Success;
        }
        let Some(follower) = &mut self.follower else {
            return Act::Failure("no path to follow".to_owned());
        };
        let mut robot = self.robot.borrow_mut();
        match follower.step(&robot.pose().pose.isometry()) {
            FollowStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Act::Running
            }
            FollowStatus::Arrived => Act::Success,
        }
    }

    fn halt(&mut self) {
        self.robot.borrow_mut().command(Twist::default());
    }
}

/// Registers the task's sensors, planner and actor, composes the online probabilistic
/// paradigm and builds the tree.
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
    let failure = Rc::new(RefCell::new(None));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let mut framework = Framework::with_factory(factory);
    let seed = knowledge.seed;
    let pursuit = pursuit(params);
    let (f, l, l2) = (failure.clone(), log.clone(), log.clone());
    let [s1, s2, s3] = std::array::from_fn(|_| Sensing::new(map, cells.clone(), params));
    let (r1, r2, r3) = (robot.clone(), robot.clone(), robot.clone());
    let (m1, m2, c) = (model.clone(), model.clone(), cells.clone());
    framework
        .sensor("UpdateBelief", move || UpdateBelief {
            robot: r1.clone(),
            sensing: s1.clone(),
            model: m1.clone(),
            belief: Belief::new(&m1, seed),
            log: l.clone(),
        })
        .condition("TargetCaught", move || TargetCaught {
            robot: r2.clone(),
            sensing: s2.clone(),
        })
        .planner("PlanMove", move || PlanMove {
            model: m2.clone(),
            log: l2.clone(),
            planner: GreedyPlanner::new(&m2),
        })
        .actor("ExecuteMove", move || ExecuteMove {
            robot: r3.clone(),
            sensing: s3.clone(),
            cells: c.clone(),
            pursuit,
            follower: None,
        })
        .plan_act_sense::<NextOperator<Move>>("ExecutePlan")
        .on_failure(move |failure| *f.borrow_mut() = Some(failure.to_string()));
    let root = online_probabilistic(
        NodeSpec::new("TargetCaught"),
        sense_plan(
            NodeSpec::new("UpdateBelief"),
            NodeSpec::new("PlanMove"),
            "move",
        ),
        plan_act_sense(
            "ExecutePlan",
            "move",
            [handling(NodeSpec::new("ExecuteMove"), &["move"])],
        ),
    );
    let tree = framework
        .build(TreeDocument::single("Chasing", root))
        .map_err(|e| e.to_string())?;
    let stop = robot.clone();
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Observed(failure),
        claim: Box::new(move |_| {
            stop.borrow_mut().command(Twist::default());
            Ok(Claim::Done)
        }),
    })
}
