//! The paper's Figure 16: the software of an offline probabilistic task (Task 3, find a
//! target in one of two areas) composed from an S-P structure and a P-A/S structure. The
//! task writes only its sensors, planner and actor; the planning node's contingent plan
//! reaches the P-A/S structure through the blackboard entry `{policy}`.
//!
//! Run with `cargo run -p structural_bt --example offline_exploration`.

use classical_bt::{NodeSpec, TreeDocument};
use structural_bt::compose::{handling, plan_act_sense, sense_plan};
use structural_bt::paradigms::offline_probabilistic;
use structural_bt::{Act, Actor, ContingentPlan, Framework, Operator, Planner, Sensor};

/// The task's operators: look into an area (sensing), go to an area (actuating).
#[derive(Clone, Debug, PartialEq)]
enum Op {
    Look(usize),
    Go(usize),
}

impl Operator for Op {
    fn name(&self) -> &str {
        match self {
            Op::Look(_) => "look",
            Op::Go(_) => "go",
        }
    }
}

type Policy = ContingentPlan<Op, bool>;

/// Generates the planning problem: how many areas there are.
struct AreaMap;

impl Sensor for AreaMap {
    type Input = ();
    type Output = usize;

    fn sense(&mut self, _: &()) -> Result<usize, String> {
        Ok(2)
    }
}

/// Look into each area in turn; go to the first where the target is seen.
struct SearchPolicy;

impl Planner for SearchPolicy {
    type Problem = usize;
    type Plan = Policy;

    fn plan(&mut self, areas: &usize) -> Result<Policy, String> {
        let mut plan = Policy::new();
        let mut next_look = None;
        for area in (0..*areas).rev() {
            let look = plan.add(Op::Look(area));
            let go = plan.add(Op::Go(area));
            plan.on(look, true, go);
            if let Some(next) = next_look {
                plan.on(look, false, next);
            }
            next_look = Some(look);
        }
        plan.root = next_look.ok_or("no area to search")?;
        Ok(plan)
    }
}

/// A camera with a partial view: it sees the target only in area 1.
struct Camera;

impl Sensor for Camera {
    type Input = Op;
    type Output = bool;

    fn sense(&mut self, op: &Op) -> Result<bool, String> {
        let seen = *op == Op::Look(1);
        println!("  {op:?} -> target seen: {seen}");
        Ok(seen)
    }
}

/// A move base that reaches any area in one tick.
struct MoveBase;

impl Actor for MoveBase {
    type Operator = Op;

    fn resume(&mut self, op: &Op) -> Act {
        println!("  {op:?} -> arrived");
        Act::Success
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // the task's customization points, registered by name
    let mut framework = Framework::new();
    framework
        .sensor("SenseAreas", || AreaMap)
        .planner("PlanSearch", || SearchPolicy)
        .sensor("Camera", || Camera)
        .actor("MoveBase", || MoveBase)
        .plan_act_sense::<Policy>("ExecutePolicy");

    // Figure 16: S-P feeds P-A/S through {policy}
    let sp = sense_plan(
        NodeSpec::new("SenseAreas"),
        NodeSpec::new("PlanSearch"),
        "policy",
    );
    let pas = plan_act_sense(
        "ExecutePolicy",
        "policy",
        [
            handling(NodeSpec::new("MoveBase"), &["go"]),
            handling(NodeSpec::new("Camera"), &["look"]),
        ],
    );
    let document = TreeDocument::single("Task3", offline_probabilistic(sp, pas));
    println!("{}", classical_bt::xml::to_xml(&document));
    let mut tree = framework.build(document)?;
    for element in framework.elements(&tree) {
        println!("{:6} {}", element.role.label(), element.path);
    }
    let status = tree.tick_while_running(std::time::Duration::ZERO)?;
    println!("task finished: {status}");
    Ok(())
}
