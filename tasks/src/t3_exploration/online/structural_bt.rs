//! Task 3 planned online in Structural-BT (derived from `t3_exploration/structural_bt.rs`,
//! the offline paradigm swapped for the online one and the policy graph for DESPOT's
//! [`OnlinePlan`]): the online probabilistic paradigm. Until the `Declared` goal condition
//! holds, an S-P structure senses the last operator's outcome (`ObserveOutcome`: its look's
//! observation) and plans the next operator on it (`PlanOperator`), and a P-A/S structure
//! executes that operator's [`Stage`]s with acting children (driving; holding still for a
//! look's frames, or a declaration's placing of the object) and a sensing child
//! (summarizing the frames into the observation the next plan is made on). The task writes
//! only the sensors, the planner and the actors.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{Factory, NodeSpec, TreeDocument};
use planning::skills::path_following::PursuitParams;
use planning::solvers::grid::OccupancyGrid;
use sim::{KnownMap, ModelParams, Twist};
use structural_bt::compose::{handling, plan_act_sense, sense_plan};
use structural_bt::paradigms::online_probabilistic;
use structural_bt::{Act, Actor, Framework, Next, Plan, Planner, Sensor};

use super::OnlinePlan;
use crate::common::grid;
use crate::common::pursuit::pursuit;
use crate::interface::{Claim, EventLog, FailureReason, Robot, TreeImplementation, TreeSetup};
use crate::t3_exploration::domain::{
    self, Drive, DriveStatus, ExplorationModel, Look, LookStatus, Operator, Stage,
};

/// One operator of the executed plan: a stage of the policy graph's node `node`, or the
/// summary of its look (`summary`); `begins` and `ends` are the graph's operator this one
/// starts or completes.
#[derive(Clone, Debug)]
struct Op {
    node: usize,
    stage: Stage,
    summary: bool,
    begins: Option<Operator>,
    ends: Option<Operator>,
}

impl structural_bt::Operator for Op {
    fn name(&self) -> &str {
        match (&self.stage, self.summary) {
            (_, true) => "look",
            (Stage::Drive(_), _) => "drive",
            (Stage::Look(_) | Stage::Place(_), _) => "capture",
            (Stage::Approach(_), _) => "approach",
        }
    }
}

/// One planned operator as the P-A/S structure executes it: a step is the index of its
/// stage being executed (a look's capture, then its summary).
struct Policy {
    ops: Vec<Op>,
}

impl Policy {
    fn new(plan: &OnlinePlan, node: usize) -> Policy {
        let mut ops = Vec::new();
        for stage in plan.stages(node) {
            let look = matches!(stage, Stage::Look(_));
            let op = |summary| Op {
                node,
                stage: stage.clone(),
                summary,
                begins: None,
                ends: None,
            };
            ops.push(op(false));
            if look {
                ops.push(op(true));
            }
        }
        if let Some(first) = ops.first_mut() {
            first.begins = Some(plan.operator(node).clone());
        }
        if let Some(last) = ops.last_mut() {
            last.ends = Some(plan.operator(node).clone());
        }
        Policy { ops }
    }
}

impl Plan for Policy {
    type Operator = Op;
    type Observation = String;
    type Step = usize;

    fn start(&self) -> Option<usize> {
        Some(0)
    }

    fn operator(&self, &at: &usize) -> Option<&Op> {
        self.ops.get(at)
    }

    fn operator_name<'a>(&'a self, operator: &'a Op) -> &'a str {
        structural_bt::Operator::name(operator)
    }

    fn next(&self, &at: &usize, _: Option<&String>) -> Next<usize> {
        if at + 1 < self.ops.len() {
            return Next::Step(at + 1);
        }
        Next::Done
    }
}

/// Senses the outcome of the operator last executed: its look's observation, or `none`.
struct ObserveOutcome {
    shared: Rc<RefCell<Shared>>,
}

impl Sensor for ObserveOutcome {
    type Input = ();
    type Output = String;

    fn sense(&mut self, _: &()) -> Result<String, String> {
        let observation = self.shared.borrow_mut().observation.take();
        Ok(observation.unwrap_or_else(|| domain::OBSERVATIONS[0].to_owned()))
    }
}

/// Plans the next operator online on the last one's observation (the first one from the
/// model built from the known map and the camera's parameters).
struct PlanOperator {
    map: KnownMap,
    params: ModelParams,
    plan: Option<(OnlinePlan, usize)>,
    log: EventLog,
}

impl Planner for PlanOperator {
    type Problem = String;
    type Plan = Policy;

    fn plan(&mut self, observation: &String) -> Result<Policy, String> {
        let (plan, node) = match self.plan.take() {
            None => {
                let model = ExplorationModel::build(&self.map, &self.params.camera);
                let plan = OnlinePlan::of(model.map_err(|e| e.to_string())?);
                let start = plan.start();
                (plan, start)
            }
            Some((mut plan, node)) => match plan.next(node, observation) {
                Some(next) => (plan, next),
                None => return Err(format!("no operator after node {node} on {observation}")),
            },
        };
        plan.announce(&self.log);
        let policy = Policy::new(&plan, node);
        self.plan = Some((plan, node));
        Ok(policy)
    }
}

/// Whether the declared area's object is reached.
struct Declared {
    shared: Rc<RefCell<Shared>>,
}

impl Sensor for Declared {
    type Input = ();
    type Output = Option<()>;

    fn sense(&mut self, _: &()) -> Result<Option<()>, String> {
        Ok(self.shared.borrow().claim.as_ref().map(|_| ()))
    }
}

/// What the actors and the sensors share: the look in progress or last taken, its
/// observation until the next plan takes it, and the claimed area once the object is
/// reached.
#[derive(Default)]
struct Shared {
    look: Option<Look>,
    observation: Option<String>,
    claim: Option<String>,
}

/// Drives: to a vantage point (`drive`), or to the object the last look placed
/// (`approach`, which ends the run's declaration).
struct NavigateTo {
    robot: Robot,
    grid: Rc<OccupancyGrid>,
    pursuit: PursuitParams,
    vantages: Vec<domain::Vantage>,
    shared: Rc<RefCell<Shared>>,
    log: EventLog,
    drive: Option<Drive>,
}

impl Actor for NavigateTo {
    type Operator = Op;

    fn start(&mut self, op: &Op) -> Act {
        if let Some(begun) = &op.begins {
            domain::operator_started(&self.log, op.node, begun);
        }
        let here = self.robot.borrow().pose().pose.position;
        let goal = match &op.stage {
            Stage::Drive(area) => self
                .vantages
                .iter()
                .find(|v| &v.area == area)
                .map(|v| (v.position, Some(v.heading)))
                .ok_or_else(|| format!("no vantage point of {area}")),
            Stage::Approach(area) => self
                .shared
                .borrow()
                .look
                .as_ref()
                .and_then(Look::object)
                .map(|p| (p, None))
                .ok_or_else(|| format!("the look into {area} saw no object to approach")),
            Stage::Look(_) | Stage::Place(_) => Err("a look is not a drive".to_owned()),
        };
        let drive =
            goal.and_then(|(to, heading)| Drive::new(&self.grid, here, to, heading, self.pursuit));
        match drive {
            Ok(drive) => self.drive = Some(drive),
            Err(reason) => return Act::Failure(reason),
        }
        self.resume(op)
    }

    fn resume(&mut self, op: &Op) -> Act {
        let Some(drive) = &mut self.drive else {
            return Act::Failure("no drive in progress".to_owned());
        };
        let mut robot = self.robot.borrow_mut();
        match drive.step(&robot.pose().pose) {
            DriveStatus::Driving(cmd) => {
                robot.command(Twist::new(cmd.linear, cmd.angular));
                Act::Running
            }
            DriveStatus::Arrived => {
                robot.command(Twist::default());
                if let Some(ended) = &op.ends {
                    domain::operator_done(&self.log, op.node, ended, None);
                }
                if let (Stage::Approach(area), Some(_)) = (&op.stage, &op.ends) {
                    self.shared.borrow_mut().claim = Some(area.clone());
                }
                Act::Success
            }
        }
    }

    fn halt(&mut self) {
        self.robot.borrow_mut().command(Twist::default());
    }
}

/// Holds the robot still while a look takes its camera frames (`capture`).
struct CaptureFrames {
    robot: Robot,
    log: EventLog,
    map: KnownMap,
    params: ModelParams,
    shared: Rc<RefCell<Shared>>,
}

impl Actor for CaptureFrames {
    type Operator = Op;

    fn start(&mut self, op: &Op) -> Act {
        let (Stage::Look(area) | Stage::Place(area), Some(frames)) = (&op.stage, op.stage.frames())
        else {
            return Act::Failure("a capture needs an area to look into".to_owned());
        };
        if let Some(begun) = &op.begins {
            domain::operator_started(&self.log, op.node, begun);
        }
        let camera = &self.params.camera;
        match Look::new(&self.map, area, camera, self.params.rates.camera, frames) {
            Ok(look) => self.shared.borrow_mut().look = Some(look),
            Err(e) => return Act::Failure(e.to_string()),
        }
        self.resume(op)
    }

    fn resume(&mut self, _: &Op) -> Act {
        let mut robot = self.robot.borrow_mut();
        robot.command(Twist::default());
        let (pose, frame) = (robot.pose().pose, robot.detections().clone());
        let mut shared = self.shared.borrow_mut();
        let Some(look) = &mut shared.look else {
            return Act::Failure("no look in progress".to_owned());
        };
        match look.add(&pose, &frame) {
            LookStatus::Looking => Act::Running,
            LookStatus::Observed(_) => Act::Success,
            LookStatus::Failed(reason) => Act::Failure(reason),
        }
    }
}

/// Formulates the look's observation from the frames it took (`look`).
struct SummarizeLook {
    shared: Rc<RefCell<Shared>>,
    log: EventLog,
}

impl Sensor for SummarizeLook {
    type Input = Op;
    type Output = String;

    fn sense(&mut self, op: &Op) -> Result<String, String> {
        let mut shared = self.shared.borrow_mut();
        let z = shared
            .look
            .as_ref()
            .and_then(Look::observation)
            .ok_or("no complete look to summarize")?;
        if let Some(ended) = &op.ends {
            domain::operator_done(&self.log, op.node, ended, Some(z));
        }
        shared.observation = Some(z.to_owned());
        Ok(z.to_owned())
    }
}

/// Registers the task's sensors, planner and actors, composes the online probabilistic
/// paradigm and builds the tree.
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
    let vantages = ExplorationModel::build(&knowledge.map, &knowledge.params.camera)
        .map_err(|e| e.to_string())?
        .vantages;
    let pursuit = pursuit(&knowledge.params);
    let shared = Rc::new(RefCell::new(Shared::default()));
    let failure = Rc::new(RefCell::new(None));
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(setup.clock.clone()));
    let mut framework = Framework::with_factory(factory);
    let (map, params) = (knowledge.map.clone(), knowledge.params.clone());
    let (m, p, l) = (map.clone(), params.clone(), log.clone());
    let (r, s, l2) = (robot.clone(), shared.clone(), log.clone());
    let (r2, s2) = (robot.clone(), shared.clone());
    let (s3, l3, l4, f) = (shared.clone(), log.clone(), log.clone(), failure.clone());
    let (s4, s5) = (shared.clone(), shared.clone());
    framework
        .condition("Declared", move || Declared { shared: s4.clone() })
        .sensor("ObserveOutcome", move || ObserveOutcome {
            shared: s5.clone(),
        })
        .planner("PlanOperator", move || PlanOperator {
            map: m.clone(),
            params: p.clone(),
            plan: None,
            log: l.clone(),
        })
        .actor("NavigateTo", move || NavigateTo {
            robot: r.clone(),
            grid: grid.clone(),
            pursuit,
            vantages: vantages.clone(),
            shared: s.clone(),
            log: l2.clone(),
            drive: None,
        })
        .actor("CaptureFrames", move || CaptureFrames {
            robot: r2.clone(),
            log: l4.clone(),
            map: map.clone(),
            params: params.clone(),
            shared: s2.clone(),
        })
        .sensor("SummarizeLook", move || SummarizeLook {
            shared: s3.clone(),
            log: l3.clone(),
        })
        .plan_act_sense::<Policy>("ExecutePolicy")
        .on_failure(move |failure| *f.borrow_mut() = Some(failure.to_string()));
    let root = online_probabilistic(
        NodeSpec::new("Declared"),
        sense_plan(
            NodeSpec::new("ObserveOutcome"),
            NodeSpec::new("PlanOperator"),
            "policy",
        ),
        plan_act_sense(
            "ExecutePolicy",
            "policy",
            [
                handling(NodeSpec::new("NavigateTo"), &["drive", "approach"]),
                handling(NodeSpec::new("CaptureFrames"), &["capture"]),
                handling(NodeSpec::new("SummarizeLook"), &["look"]),
            ],
        ),
    );
    let tree = framework
        .build(TreeDocument::single("Exploration", root))
        .map_err(|e| e.to_string())?;
    Ok(TreeImplementation {
        tree,
        failure: FailureReason::Observed(failure),
        claim: Box::new(move |_| {
            let claim = shared.borrow().claim.clone();
            claim
                .map(Claim::Area)
                .ok_or_else(|| "the plan ended without a declaration".to_owned())
        }),
    })
}
