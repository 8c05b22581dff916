//! Errors: unknown operator, missing branch, depth-capped leaf, failed action, planner
//! and sensing failures, wrong port types and malformed compositions; each a Failure with
//! its reason (on `last_error` and to the observer) or a clear error, never a panic.

use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{BtErrorKind, LoadErrorKind, NodeSpec, Status, Tree, TreeDocument};
use structural_bt::compose::{handling, plan_act_sense, sense_act, sense_plan};
use structural_bt::{ContingentPlan, Failure, FailureReason, Framework, SequentialPlan};

use crate::toy::{ListPlanner, log, scripted, timed};

type Policy = ContingentPlan<String, bool>;

/// A framework with the toy parts, and the failures its observer saw.
fn framework() -> (Framework, Rc<RefCell<Vec<Failure>>>) {
    let log = log();
    let seen = Rc::new(RefCell::new(Vec::new()));
    let mut fw = Framework::new();
    let (l1, l2, l3, l4, l5) = (log.clone(), log.clone(), log.clone(), log.clone(), log);
    let sink = seen.clone();
    fw.actor("Act", move || timed(&l1, 1))
        .sensor("Look", move || scripted::<String, _>(&l2, vec![Ok(false)]))
        .sensor("Problem", move || {
            scripted::<(), _>(&l3, vec![Ok(Vec::<String>::new())])
        })
        .condition("Broken", move || {
            scripted::<(), Option<String>>(&l4, vec![Err("sensor unplugged".to_owned())])
        })
        .planner("Plan", move || ListPlanner { log: l5.clone() })
        .plan_act_sense::<Policy>("Execute")
        .plan_act_sense::<SequentialPlan<String>>("ExecuteSeq")
        .on_failure(move |f| sink.borrow_mut().push(f.clone()));
    (fw, seen)
}

fn tick_to_end(tree: &mut Tree) -> Status {
    (0..20)
        .map(|_| tree.tick_once().unwrap())
        .find(|s| *s != Status::Running)
        .unwrap_or(Status::Running)
}

/// Runs `plan` on an `Execute` P-A/S with `Act` (handling `go`, `fail`) and `Look`
/// (handling `look`, observing `false`); returns the final status and the failure.
fn execute(plan: Policy) -> (Status, Failure, Vec<Failure>) {
    let (fw, seen) = framework();
    let root = plan_act_sense(
        "Execute",
        "plan",
        [
            handling(NodeSpec::new("Act"), &["go", "fail"]),
            handling(NodeSpec::new("Look"), &["look"]),
        ],
    )
    .attr("last_error", "{error}");
    let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
    tree.blackboard().set("plan", plan).unwrap();
    let status = tick_to_end(&mut tree);
    let failure = tree.blackboard().get::<Failure>("error").unwrap();
    let seen = seen.borrow().clone();
    (status, failure, seen)
}

fn chain(names: &[&str]) -> Policy {
    let mut plan = Policy::new();
    let ids: Vec<usize> = names.iter().map(|n| plan.add((*n).to_owned())).collect();
    for pair in ids.windows(2) {
        plan.then(pair[0], pair[1]);
    }
    plan
}

#[test]
fn an_operator_no_child_handles_fails_with_its_name() {
    let (status, failure, seen) = execute(chain(&["go", "fly"]));
    assert_eq!(status, Status::Failure);
    assert_eq!(
        failure,
        Failure {
            path: "Execute".to_owned(),
            reason: FailureReason::UnknownOperator("fly".to_owned()),
        }
    );
    assert_eq!(
        failure.to_string(),
        "Execute: no acting or sensing child handles operator `fly`"
    );
    assert_eq!(seen, [failure]);
}

#[test]
fn an_observation_without_branch_fails_naming_both() {
    let mut plan = Policy::new();
    let look = plan.add("look".to_owned());
    let go = plan.add("go".to_owned());
    plan.on(look, true, go);
    let (status, failure, _) = execute(plan);
    assert_eq!(status, Status::Failure);
    assert_eq!(
        failure.reason,
        FailureReason::NoBranch {
            operator: "look".to_owned(),
            observation: "false".to_owned(),
        }
    );
}

#[test]
fn a_depth_capped_leaf_fails_with_its_step() {
    let mut plan = Policy::new();
    let look = plan.add("look".to_owned());
    let leaf = plan.add_leaf();
    plan.on(look, false, leaf);
    let (status, failure, _) = execute(plan);
    assert_eq!(status, Status::Failure);
    assert_eq!(failure.reason, FailureReason::NoOperator("1".to_owned()));
}

#[test]
fn a_failed_action_fails_with_the_operator_and_the_actors_reason() {
    let (status, failure, seen) = execute(chain(&["go", "fail", "go"]));
    assert_eq!(status, Status::Failure);
    let reason = FailureReason::ActionFailed {
        action: "fail".to_owned(),
        reason: "it cannot".to_owned(),
    };
    assert_eq!(failure.reason, reason);
    assert_eq!(seen.len(), 1);
}

#[test]
fn a_planner_failure_fails_the_sense_plan_structure() {
    let (fw, seen) = framework();
    let root = sense_plan(NodeSpec::new("Problem"), NodeSpec::new("Plan"), "plan")
        .attr("last_error", "{error}");
    let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
    let failure = tree.blackboard().get::<Failure>("error").unwrap();
    let reason = FailureReason::PlanningFailed("nothing to do".to_owned());
    assert_eq!(failure.reason, reason);
    assert_eq!(failure.path, "SensePlan");
    assert_eq!(seen.borrow().as_slice(), [failure]);
}

#[test]
fn a_planning_child_failure_fails_the_plan_act_sense_structure() {
    let (fw, seen) = framework();
    let root = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [
            NodeSpec::new("Plan")
                .attr("problem", "{goal}")
                .attr("plan", "{plan}"),
            handling(NodeSpec::new("Act"), &["go"]),
        ],
    );
    let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
    tree.blackboard().set("goal", Vec::<String>::new()).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
    let reasons: Vec<FailureReason> = seen.borrow().iter().map(|f| f.reason.clone()).collect();
    assert_eq!(
        reasons,
        [FailureReason::PlanningFailed("nothing to do".to_owned())]
    );
}

#[test]
fn a_sensor_error_in_a_sense_act_structure_is_reported() {
    let (fw, seen) = framework();
    let root = sense_act(NodeSpec::new("Broken"), NodeSpec::new("Act"));
    let mut tree = fw.build(TreeDocument::single("T", root)).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
    let reasons: Vec<FailureReason> = seen.borrow().iter().map(|f| f.reason.clone()).collect();
    assert_eq!(
        reasons,
        [FailureReason::SensingFailed("sensor unplugged".to_owned())]
    );
}

#[test]
fn wrong_port_types_are_load_or_tick_errors() {
    let (fw, _) = framework();
    // the planner writes a sequential plan where a contingent plan is read
    let sp = sense_plan(NodeSpec::new("Problem"), NodeSpec::new("Plan"), "plan");
    let pas = plan_act_sense("Execute", "plan", [handling(NodeSpec::new("Act"), &["go"])]);
    let root = NodeSpec::new("Sequence").child(sp).child(pas);
    let err = fw.build(TreeDocument::single("T", root)).unwrap_err();
    assert!(matches!(err.kind, LoadErrorKind::EntryTypeConflict { ref key, .. } if key == "plan"));

    // a plan cannot be written as text
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <ExecuteSeq plan="go"><Act handles="go"/></ExecuteSeq>
      </BehaviorTree></root>"#;
    let err = fw.build_xml(xml, "t.xml").unwrap_err();
    assert!(matches!(err.kind, LoadErrorKind::BadValue { .. }), "{err}");

    // a value of another type, and a plan that was never written
    let pas = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [handling(NodeSpec::new("Act"), &["go"])],
    );
    let mut tree = fw.build(TreeDocument::single("T", pas)).unwrap();
    let wrong = tree.blackboard().set("plan", 3_i32).unwrap_err();
    assert!(matches!(wrong, BtErrorKind::TypeMismatch { .. }));
    let err = tree.tick_once().unwrap_err();
    assert!(matches!(err.kind, BtErrorKind::EmptyEntry { .. }), "{err}");
    assert_eq!(err.path, "ExecuteSeq");
}

fn load_error(fw: &Framework, body: &str) -> String {
    let xml = format!(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n{body}\n</BehaviorTree>\n</root>"
    );
    fw.build_xml(&xml, "t.xml").unwrap_err().to_string()
}

#[test]
fn malformed_plan_act_sense_structures_are_load_errors_with_positions() {
    let (fw, _) = framework();
    let cases = [
        (
            r#"<ExecuteSeq plan="{p}"><Act/></ExecuteSeq>"#,
            "t.xml:3:1: `Act` under `ExecuteSeq` needs `handles` (operator names; child at line 3, column 24)",
        ),
        (
            r#"<ExecuteSeq plan="{p}"><AlwaysSuccess/></ExecuteSeq>"#,
            "t.xml:3:1: `AlwaysSuccess` cannot be a child of `ExecuteSeq`",
        ),
        (
            r#"<ExecuteSeq plan="{p}"><Act handles="go"/><Plan problem="{x}" plan="{p}"/></ExecuteSeq>"#,
            "planning node `Plan` must be the first child of `ExecuteSeq`",
        ),
        (
            r#"<Execute plan="{p}"><Act handles="go;look"/><Look handles="look"/></Execute>"#,
            "operator `look` is handled by two children of `Execute`",
        ),
        (
            r#"<ExecuteSeq plan="{p}" routes="act:x"><Act handles="go"/></ExecuteSeq>"#,
            "has no port `routes`",
        ),
    ];
    for (body, expected) in cases {
        let message = load_error(&fw, body);
        assert!(message.contains(expected), "{message}");
    }
    // a P-A/S node routes itself from its children, so the classical factory builds it too
    let pas = plan_act_sense("ExecuteSeq", "p", [handling(NodeSpec::new("Act"), &["go"])]);
    assert!(fw.factory().build(TreeDocument::single("T", pas)).is_ok());
}
