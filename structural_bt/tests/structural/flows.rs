//! Control and data flow of each structure, as in the paper's Figures 11b, 12b and 13b.

use std::rc::Rc;
use std::time::Duration;

use classical_bt::{
    BtError, ManualClock, NodeKind, NodeModel, NodeSpec, Status, TickCtx, Tree, TreeDocument,
    TreeNode,
};
use structural_bt::compose::{handling, plan_act_sense, sense_act, sense_plan};
use structural_bt::{
    Act, Actor, ContingentPlan, Element, Framework, Next, Plan, Role, SequentialPlan,
};

use crate::toy::{ListPlanner, Log, entries, log, names, record_changes, scripted, timed};

type Tiger = ContingentPlan<String, bool>;

fn doc(root: NodeSpec) -> TreeDocument {
    TreeDocument::single("Main", root)
}

#[test]
fn sense_plan_senses_then_plans_and_writes_the_plan() {
    let log = log();
    let mut fw = Framework::new();
    let (l1, l2) = (log.clone(), log.clone());
    fw.sensor("Sense", move || {
        scripted::<(), _>(&l1, vec![Ok(names(&["a", "b"]))])
    })
    .planner("Plan", move || ListPlanner { log: l2.clone() });
    let root = sense_plan(NodeSpec::new("Sense"), NodeSpec::new("Plan"), "plan");
    let mut tree = fw.build(doc(root)).unwrap();
    let changes = record_changes(&mut tree);

    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(entries(&log), ["sense ()", "plan"]);
    assert_eq!(
        entries(&changes),
        [
            "SensePlan/Sense SUCCESS",
            "SensePlan/Plan SUCCESS",
            "SensePlan/Sense IDLE",
            "SensePlan/Plan IDLE",
            "SensePlan SUCCESS",
            "SensePlan IDLE",
        ]
    );
    let mut bb = tree.blackboard();
    assert_eq!(
        bb.get::<Vec<String>>("plan.problem").unwrap(),
        names(&["a", "b"])
    );
    let plan = bb.get::<SequentialPlan<String>>("plan").unwrap();
    assert_eq!(plan.operators, names(&["a", "b"]));
}

/// A control that ticks every child on every tick and never resets them: it re-ticks an
/// S-P structure that already succeeded.
struct TickAll;

impl TreeNode for TickAll {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let mut status = Status::Success;
        for i in 0..ctx.child_count() {
            if ctx.tick_child(i)? == Status::Running {
                status = Status::Running;
            }
        }
        Ok(status)
    }
}

/// A tree that ticks an S-P structure on every tick while a long action runs beside it.
fn replanning_tree(replan: &str, clock: Option<Rc<ManualClock>>) -> (Tree, Log) {
    let log = log();
    let mut fw = Framework::new();
    if let Some(clock) = clock {
        fw.factory_mut().set_clock(clock);
    }
    let model = NodeModel::new("TickAll", NodeKind::Control, vec![]);
    fw.factory_mut().register(model, |_| Ok(Box::new(TickAll)));
    let (l1, l2, l3) = (log.clone(), log.clone(), log.clone());
    fw.sensor("Sense", move || {
        scripted::<(), _>(&l1, vec![Ok(names(&["x"]))])
    })
    .planner("Plan", move || ListPlanner { log: l2.clone() })
    .actor("Work", move || timed(&l3, 100));
    let sp =
        sense_plan(NodeSpec::new("Sense"), NodeSpec::new("Plan"), "plan").attr("replan", replan);
    let root = NodeSpec::new("TickAll")
        .child(sp)
        .child(NodeSpec::new("Work").attr("operator", "{work}"));
    let mut tree = fw.build(doc(root)).unwrap();
    tree.blackboard().set("work", "w".to_owned()).unwrap();
    (tree, log)
}

fn plans(log: &Log) -> usize {
    entries(log).iter().filter(|e| *e == "plan").count()
}

#[test]
fn one_shot_sense_plan_keeps_its_plan_and_periodic_replans() {
    let (mut once, log) = replanning_tree("once", None);
    for _ in 0..3 {
        assert_eq!(once.tick_once().unwrap(), Status::Running);
    }
    assert_eq!(plans(&log), 1);

    let (mut every, log) = replanning_tree("tick", None);
    for _ in 0..3 {
        every.tick_once().unwrap();
    }
    assert_eq!(plans(&log), 3);

    let clock = Rc::new(ManualClock::new());
    let (mut rated, log) = replanning_tree("100", Some(clock.clone()));
    for _ in 0..4 {
        rated.tick_once().unwrap();
        clock.advance(Duration::from_millis(40));
    }
    // ticks at 0, 40, 80, 120 ms: plans at 0 and 120
    assert_eq!(plans(&log), 2);
}

fn pas_framework(log: &Log, observations: Vec<Result<bool, String>>) -> Framework {
    let mut fw = Framework::new();
    let (l1, l2) = (log.clone(), log.clone());
    fw.actor("Act", move || timed(&l1, 2))
        .sensor("Look", move || {
            scripted::<String, _>(&l2, observations.clone())
        })
        .plan_act_sense::<Tiger>("Execute")
        .plan_act_sense::<SequentialPlan<String>>("ExecuteSeq");
    fw
}

/// look -> (true) go -> end; (false) back -> end
fn two_branch_plan() -> Tiger {
    let mut plan = Tiger::new();
    let look = plan.add("look".into());
    let go = plan.add("go".into());
    let back = plan.add("back".into());
    plan.on(look, true, go).on(look, false, back);
    plan
}

#[test]
fn plan_act_sense_dispatches_each_operator_and_follows_the_observation() {
    for (seen, branch) in [(true, "go"), (false, "back")] {
        let log = log();
        let fw = pas_framework(&log, vec![Ok(seen)]);
        let root = plan_act_sense(
            "Execute",
            "plan",
            [
                handling(NodeSpec::new("Act"), &["go", "back"]),
                handling(NodeSpec::new("Look"), &["look"]),
            ],
        );
        let mut tree = fw.build(doc(root)).unwrap();
        tree.blackboard().set("plan", two_branch_plan()).unwrap();
        let changes = record_changes(&mut tree);

        // (5)-(6): the sensing operator is dispatched and its observation fed back
        assert_eq!(tree.tick_once().unwrap(), Status::Running);
        assert_eq!(entries(&log), ["sense \"look\""]);
        assert_eq!(tree.blackboard().get::<bool>("observation").unwrap(), seen);
        assert_eq!(
            entries(&changes),
            [
                "Execute/Look SUCCESS",
                "Execute/Look IDLE",
                "Execute RUNNING"
            ]
        );
        // (3)-(4): the actuating operator of the branch runs for two ticks
        assert_eq!(tree.tick_once().unwrap(), Status::Running);
        assert_eq!(tree.blackboard().get::<String>("operator").unwrap(), branch);
        assert_eq!(tree.tick_once().unwrap(), Status::Success);
        let expected = [
            "sense \"look\"".to_owned(),
            format!("start {branch}"),
            format!("resume {branch}"),
        ];
        assert_eq!(entries(&log), expected);
    }
}

/// A sequential P-A/S structure whose own planning child plans `operators` from `{goal}`.
fn planning_pas(operators: &[&str]) -> NodeSpec {
    plan_act_sense(
        "ExecuteSeq",
        "plan",
        [
            NodeSpec::new("Plan")
                .attr("problem", "{goal}")
                .attr("plan", "{plan}"),
            handling(NodeSpec::new("Act"), operators),
        ],
    )
}

#[test]
fn plan_act_sense_runs_its_own_planning_child_first() {
    let log = log();
    let mut fw = pas_framework(&log, vec![Ok(true)]);
    let l = log.clone();
    fw.planner("Plan", move || ListPlanner { log: l.clone() });
    let root = planning_pas(&["a", "b"]);
    let mut tree = fw.build(doc(root)).unwrap();
    tree.blackboard().set("goal", names(&["a", "b"])).unwrap();
    let statuses: Vec<Status> = (0..4).map(|_| tree.tick_once().unwrap()).collect();
    use Status::{Running, Success};
    assert_eq!(statuses, [Running, Running, Running, Success]);
    assert_eq!(
        entries(&log),
        ["plan", "start a", "resume a", "start b", "resume b"]
    );
}

#[test]
fn halting_plan_act_sense_halts_the_running_actor_once_and_restarts_the_plan() {
    let log = log();
    let fw = pas_framework(&log, vec![Ok(true)]);
    let root = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [handling(NodeSpec::new("Act"), &["a", "b"])],
    );
    let mut tree = fw.build(doc(root)).unwrap();
    let plan = SequentialPlan::new(names(&["a", "b"]));
    tree.blackboard().set("plan", plan).unwrap();
    tree.tick_once().unwrap();
    tree.tick_once().unwrap();
    tree.tick_once().unwrap(); // b started
    tree.halt();
    tree.halt();
    assert_eq!(entries(&log), ["start a", "resume a", "start b", "halt"]);
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(entries(&log).last().unwrap(), "start a");
}

#[test]
fn in_resume_mode_a_halted_plan_act_sense_resumes_at_the_interrupted_operator() {
    let log = log();
    let mut fw = pas_framework(&log, vec![Ok(true)]);
    let l = log.clone();
    fw.planner("Plan", move || ListPlanner { log: l.clone() });
    let root = planning_pas(&["a", "b", "c"]).attr("on_halt", "resume");
    let mut tree = fw.build(doc(root)).unwrap();
    tree.blackboard()
        .set("goal", names(&["a", "b", "c"]))
        .unwrap();
    for _ in 0..3 {
        tree.tick_once().unwrap(); // a, then b started
    }
    tree.halt();
    // the running operator is halted, the plan kept: b starts anew, without planning again
    let statuses: Vec<Status> = (0..4).map(|_| tree.tick_once().unwrap()).collect();
    use Status::{Running, Success};
    assert_eq!(statuses, [Running, Running, Running, Success]);
    assert_eq!(
        entries(&log),
        [
            "plan", "start a", "resume a", "start b", "halt", "start b", "resume b", "start c",
            "resume c",
        ]
    );
    // halted between two steps, it resumes at the step that was next
    tree.tick_once().unwrap();
    tree.tick_once().unwrap(); // a done, b next
    tree.halt();
    tree.tick_once().unwrap();
    assert_eq!(
        entries(&log)[9..],
        ["plan", "start a", "resume a", "start b"]
    );
}

#[test]
fn in_resume_mode_a_new_plan_made_while_halted_starts_from_its_first_step() {
    let log = log();
    let fw = pas_framework(&log, vec![Ok(true)]);
    let root = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [handling(NodeSpec::new("Act"), &["a", "b", "x"])],
    )
    .attr("on_halt", "resume");
    let mut tree = fw.build(doc(root)).unwrap();
    tree.blackboard()
        .set("plan", SequentialPlan::new(names(&["a", "b"])))
        .unwrap();
    tree.blackboard().set("plan.id", 1_u64).unwrap();
    tree.tick_once().unwrap();
    tree.halt();
    tree.blackboard()
        .set("plan", SequentialPlan::new(names(&["x"])))
        .unwrap();
    tree.blackboard().set("plan.id", 2_u64).unwrap();
    tree.tick_once().unwrap();
    assert_eq!(entries(&log), ["start a", "halt", "start x"]);
}

#[test]
fn on_halt_is_restart_or_resume() {
    let fw = pas_framework(&log(), vec![Ok(true)]);
    let root = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [handling(NodeSpec::new("Act"), &["a"])],
    )
    .attr("on_halt", "pause");
    let err = fw.build(doc(root)).unwrap_err().to_string();
    assert!(
        err.contains("on_halt") && err.contains("`restart` or `resume`"),
        "{err}"
    );
}

#[test]
fn sense_act_reacts_only_while_its_condition_holds() {
    let log = log();
    let mut fw = Framework::new();
    let (l1, l2) = (log.clone(), log.clone());
    let script = vec![
        Ok(None),
        Ok(Some("dodge".to_owned())),
        Ok(Some("dodge".to_owned())),
        Ok(None),
    ];
    fw.condition("Obstacle", move || scripted::<(), _>(&l1, script.clone()))
        .actor("Move", move || timed(&l2, 5));
    let root = sense_act(NodeSpec::new("Obstacle"), NodeSpec::new("Move"));
    let mut tree = fw.build(doc(root)).unwrap();
    let changes = record_changes(&mut tree);

    // (1) the condition does not hold: Failure, the actor is not ticked
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
    assert_eq!(entries(&log), ["sense ()"]);
    // (2)-(4) it holds: the reaction it wrote is executed
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(
        tree.blackboard()
            .get::<String>("Obstacle.reaction")
            .unwrap(),
        "dodge"
    );
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    // sensed again each tick; when the condition stops holding, the reaction is halted
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
    assert_eq!(
        entries(&log),
        [
            "sense ()",
            "sense ()",
            "start dodge",
            "sense ()",
            "resume dodge",
            "sense ()",
            "halt"
        ]
    );
    let tail: Vec<String> = entries(&changes).into_iter().rev().take(4).collect();
    assert_eq!(
        tail,
        [
            "SenseAct IDLE",
            "SenseAct FAILURE",
            "SenseAct/Move IDLE",
            "SenseAct/Obstacle IDLE"
        ]
    );
}

#[test]
fn structures_are_xml_node_types_and_are_listed_in_a_built_tree() {
    let log = log();
    let mut fw = pas_framework(&log, vec![Ok(false)]);
    let (l1, l2) = (log.clone(), log.clone());
    fw.sensor("Problem", move || {
        scripted::<(), _>(&l1, vec![Ok(names(&["back"]))])
    })
    .planner("Plan", move || ListPlanner { log: l2.clone() });
    let xml = r#"
      <root BTCPP_format="4">
        <BehaviorTree ID="Main">
          <Sequence>
            <SensePlan>
              <Problem output="{problem}"/>
              <Plan problem="{problem}" plan="{plan}"/>
            </SensePlan>
            <ExecuteSeq plan="{plan}">
              <Act handles="back;go"/>
            </ExecuteSeq>
          </Sequence>
        </BehaviorTree>
      </root>"#;
    let mut tree = fw.build_xml(xml, "main.xml").unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(
        entries(&log),
        ["sense ()", "plan", "start back", "resume back"]
    );
    let elements: Vec<(String, Role)> = fw
        .elements(&tree)
        .into_iter()
        .map(|Element { path, role, .. }| (path, role))
        .collect();
    let expected = [
        ("Sequence/SensePlan", Role::SensePlan),
        ("Sequence/SensePlan/Problem", Role::Sensing),
        ("Sequence/SensePlan/Plan", Role::Planning),
        ("Sequence/ExecuteSeq", Role::PlanActSense),
        ("Sequence/ExecuteSeq/Act", Role::Acting),
    ];
    let expected: Vec<(String, Role)> = expected
        .iter()
        .map(|(p, r)| ((*p).to_owned(), *r))
        .collect();
    assert_eq!(elements, expected);
    assert_eq!(fw.role("Sequence"), None);
    // the document written back as XML builds again, routing included
    let written = classical_bt::xml::to_xml(tree.document());
    assert!(written.contains(r#"handles="back;go""#), "{written}");
    let again = fw.build_xml(&written, "written.xml").unwrap();
    assert_eq!(again.nodes(), tree.nodes());
    assert!(Role::PlanActSense.is_structure() && !Role::Acting.is_structure());
}

/// A policy graph as a POMDP solver outside the framework might return it: action indices,
/// and for each node its successor per observation index.
struct SolverPolicy {
    actions: Vec<&'static str>,
    node_action: Vec<usize>,
    successor: Vec<Vec<usize>>,
}

/// The task's glue: the framework executes the solver's own type through [`Plan`].
struct Executable(SolverPolicy);

impl Plan for Executable {
    type Operator = usize;
    type Observation = usize;
    type Step = usize;

    fn start(&self) -> Option<usize> {
        Some(0)
    }

    fn operator(&self, node: &usize) -> Option<&usize> {
        self.0.node_action.get(*node)
    }

    fn operator_name<'a>(&'a self, action: &'a usize) -> &'a str {
        self.0.actions.get(*action).copied().unwrap_or("unknown")
    }

    fn next(&self, node: &usize, observation: Option<&usize>) -> Next<usize> {
        let successors = &self.0.successor[*node];
        match observation {
            Some(z) => successors
                .get(*z)
                .map_or(Next::NoBranch, |n| Next::Step(*n)),
            None => successors.first().map_or(Next::Done, |n| Next::Step(*n)),
        }
    }
}

/// Executes action indices at once, logging them.
struct IndexActor(Log);

impl Actor for IndexActor {
    type Operator = usize;

    fn resume(&mut self, action: &usize) -> Act {
        self.0.borrow_mut().push(format!("act {action}"));
        Act::Success
    }
}

#[test]
fn a_planners_own_plan_type_is_executed_through_the_plan_trait() {
    let log = log();
    let mut fw = Framework::new();
    let (l1, l2) = (log.clone(), log.clone());
    fw.sensor("Hear", move || {
        scripted::<usize, _>(&l1, vec![Ok(0_usize), Ok(1)])
    })
    .actor("Open", move || IndexActor(l2.clone()))
    .plan_act_sense::<Executable>("RunPolicy");
    let root = plan_act_sense(
        "RunPolicy",
        "policy",
        [
            handling(NodeSpec::new("Hear"), &["listen"]),
            handling(NodeSpec::new("Open"), &["open"]),
        ],
    );
    let mut tree = fw.build(doc(root)).unwrap();
    let policy = SolverPolicy {
        actions: vec!["listen", "open"],
        node_action: vec![0, 1],
        successor: vec![vec![0, 1], vec![]],
    };
    tree.blackboard().set("policy", Executable(policy)).unwrap();
    let statuses: Vec<Status> = (0..3).map(|_| tree.tick_once().unwrap()).collect();
    assert_eq!(
        statuses,
        [Status::Running, Status::Running, Status::Success]
    );
    assert_eq!(entries(&log), ["sense 0", "sense 0", "act 1"]);
}

#[test]
fn plan_act_sense_takes_a_periodic_sense_plans_new_plan_after_the_running_step() {
    let log = log();
    let clock = Rc::new(ManualClock::new());
    let mut fw = pas_framework(&log, vec![Ok(true)]);
    fw.factory_mut().set_clock(clock.clone());
    let model = NodeModel::new("TickAll", NodeKind::Control, vec![]);
    fw.factory_mut().register(model, |_| Ok(Box::new(TickAll)));
    let (l1, l2) = (log.clone(), log.clone());
    let problems = vec![Ok(names(&["a", "b", "c"])), Ok(names(&["x", "y"]))];
    fw.sensor("Sense", move || scripted::<(), _>(&l1, problems.clone()))
        .planner("Plan", move || ListPlanner { log: l2.clone() });
    let sp =
        sense_plan(NodeSpec::new("Sense"), NodeSpec::new("Plan"), "plan").attr("replan", "100");
    let pas = plan_act_sense(
        "ExecuteSeq",
        "plan",
        [handling(NodeSpec::new("Act"), &["a", "b", "c", "x", "y"])],
    );
    let mut tree = fw
        .build(doc(NodeSpec::new("TickAll").child(sp).child(pas)))
        .unwrap();
    let mut statuses = Vec::new();
    for _ in 0..8 {
        statuses.push(tree.tick_once().unwrap());
        clock.advance(Duration::from_millis(40));
    }
    // plans at 0, 120 and 240 ms; the second arrives while `b` runs: `b` completes, then
    // the new plan starts from its first step; the third arrives while `y` runs, so the
    // execution starts over once more instead of succeeding
    assert_eq!(
        entries(&log),
        [
            "sense ()", "plan", "start a", "resume a", "start b", "sense ()", "plan", "resume b",
            "start x", "resume x", "sense ()", "plan", "start y", "resume y",
        ]
    );
    assert!(statuses.iter().all(|s| *s == Status::Running));
    assert_eq!(tree.blackboard().get::<u64>("plan.id").unwrap(), 3);
}

#[test]
fn a_prioritized_reactive_layer_is_written_in_xml() {
    let log = log();
    let mut fw = Framework::new();
    let (l1, l2, l3) = (log.clone(), log.clone(), log.clone());
    fw.condition("Bumped", move || {
        scripted::<(), Option<String>>(&l1, vec![Ok(None)])
    })
    .condition("Free", move || {
        scripted::<(), _>(&l2, vec![Ok(Some("cruise".to_owned()))])
    })
    .actor("Move", move || timed(&l3, 3));
    let xml = r#"
      <root BTCPP_format="4">
        <BehaviorTree ID="Main">
          <ReactiveFallback>
            <SenseAct>
              <Bumped output="{bump}"/>
              <Move operator="{bump}"/>
            </SenseAct>
            <SenseAct>
              <Free output="{cruise}"/>
              <Move operator="{cruise}"/>
            </SenseAct>
          </ReactiveFallback>
        </BehaviorTree>
      </root>"#;
    let mut tree = fw.build_xml(xml, "reactive.xml").unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(
        entries(&log),
        [
            "sense ()",
            "sense ()",
            "start cruise",
            "sense ()",
            "sense ()",
            "resume cruise"
        ]
    );
    let roles: Vec<Role> = fw.elements(&tree).iter().map(|e| e.role).collect();
    use Role::{Acting, Condition, SenseAct};
    assert_eq!(
        roles,
        [SenseAct, Condition, Acting, SenseAct, Condition, Acting]
    );
}
