//! What the conformance traces cannot show: errors of SKIPPED in the wrong place, the
//! blackboard nodes' typing, and queues and write counts seen from code.

use std::collections::VecDeque;

use classical_bt::scripted::{ScriptLog, register_scripted_leaves};
use classical_bt::{BtErrorKind, Factory, LoadErrorKind, Status, input_port, output_port};

fn wrap(body: &str) -> String {
    format!("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">{body}</BehaviorTree></root>")
}

fn factory() -> Factory {
    let mut f = Factory::new();
    register_scripted_leaves(&mut f, &ScriptLog::default());
    f.register_simple_action(
        "Store",
        vec![input_port::<i32>("n"), output_port::<i32>("out")],
        |ctx| {
            let n = ctx.input::<i32>("n")?;
            ctx.set_output("out", n)?;
            Ok(Status::Success)
        },
    );
    f.register_simple_condition("IsSeven", vec![input_port::<i32>("n")], |ctx| {
        Ok(ctx.input::<i32>("n")? == 7)
    });
    f
}

#[test]
fn a_skipped_condition_of_if_then_else_or_while_do_else_is_an_error() {
    for node in ["IfThenElse", "WhileDoElse"] {
        let body =
            format!("<{node}><TestCondition name=\"C\" outcomes=\"K\"/><AlwaysSuccess/></{node}>");
        let mut tree = factory().build_from_xml(&wrap(&body), "t").unwrap();
        let err = tree.tick_once().unwrap_err();
        assert!(matches!(err.kind, BtErrorKind::Logic(_)), "{node}: {err}");
        assert!(err.to_string().contains("skipped"), "{node}: {err}");
    }
}

#[test]
fn a_skipped_root_keeps_its_status_and_is_reported() {
    let body = "<Sequence><TestAction name=\"A\" outcomes=\"K\"/></Sequence>";
    let mut tree = factory().build_from_xml(&wrap(body), "t").unwrap();
    let changes = std::rc::Rc::new(std::cell::Cell::new(0));
    let sink = changes.clone();
    tree.set_observer(move |_| sink.set(sink.get() + 1));
    assert_eq!(tree.tick_once().unwrap(), Status::Skipped);
    assert_eq!(tree.status(), Status::Idle);
    assert_eq!(changes.get(), 0, "skipping changes no status");
}

#[test]
fn set_blackboard_parses_text_into_the_declared_type() {
    let body = "<Sequence><SetBlackboard value=\"7\" output_key=\"n\"/><IsSeven n=\"{n}\"/>\
                <SetBlackboard value=\"{n}\" output_key=\"copy\"/>\
                <Store n=\"{copy}\" out=\"{stored}\"/></Sequence>";
    let mut tree = factory().build_from_xml(&wrap(body), "t").unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.blackboard().get::<i32>("n").unwrap(), 7);
    assert_eq!(tree.blackboard().get::<i32>("stored").unwrap(), 7);

    let bad = "<Sequence><SetBlackboard value=\"seven\" output_key=\"n\"/><IsSeven n=\"{n}\"/></Sequence>";
    let mut tree = factory().build_from_xml(&wrap(bad), "t").unwrap();
    let err = tree.tick_once().unwrap_err();
    assert!(matches!(err.kind, BtErrorKind::BadValue { .. }), "{err}");
    assert!(err.to_string().contains("seven"), "{err}");
}

#[test]
fn set_blackboard_copies_only_what_it_can_clone() {
    #[derive(Debug)]
    struct Opaque;
    let mut f = factory();
    f.register_simple_action("MakeOpaque", vec![output_port::<Opaque>("out")], |ctx| {
        ctx.set_output("out", Opaque)?;
        Ok(Status::Success)
    });
    let body = "<Sequence><MakeOpaque out=\"{o}\"/><SetBlackboard value=\"{o}\" output_key=\"p\"/></Sequence>";
    let mut tree = f.build_from_xml(&wrap(body), "t").unwrap();
    let err = tree.tick_once().unwrap_err();
    assert!(err.to_string().contains("cannot copy `o`"), "{err}");
}

#[test]
fn write_counts_and_removal_are_visible_from_code() {
    let body = "<Sequence><SetBlackboard value=\"a\" output_key=\"k\"/><UnsetBlackboard key=\"{k}\"/></Sequence>";
    let mut tree = factory().build_from_xml(&wrap(body), "t").unwrap();
    assert_eq!(tree.blackboard().sequence_id("k"), Some(0));
    tree.blackboard().set("k", "x".to_owned()).unwrap();
    assert_eq!(tree.blackboard().sequence_id("k"), Some(1));
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.blackboard().sequence_id("k"), None, "removed");
    assert!(tree.blackboard().get::<String>("k").is_err());
    tree.blackboard().set("k", "y".to_owned()).unwrap();
    assert_eq!(
        tree.blackboard().sequence_id("k"),
        Some(1),
        "the count starts over"
    );
    assert_eq!(tree.blackboard().sequence_id("missing"), None);
}

#[test]
fn a_loop_consumes_a_queue_entry_that_code_refills() {
    let body = "<LoopInt queue=\"{q}\" value=\"{v}\"><Store n=\"{v}\" out=\"{last}\"/></LoopInt>";
    let mut tree = factory().build_from_xml(&wrap(body), "t").unwrap();
    assert_eq!(
        tree.tick_once().unwrap(),
        Status::Success,
        "no queue yet: if_empty"
    );
    tree.blackboard().set("q", VecDeque::from([4, 5])).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.blackboard().get::<i32>("last").unwrap(), 4);
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.blackboard().get::<i32>("last").unwrap(), 5);
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    let left = tree.blackboard().get::<VecDeque<i32>>("q").unwrap();
    assert!(left.is_empty(), "consumed in place: {left:?}");
}

#[test]
fn switch_needs_one_child_per_case_and_a_default() {
    let body = "<Switch3 variable=\"a\"><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></Switch3>";
    let err = factory().build_from_xml(&wrap(body), "t").unwrap_err();
    match err.kind {
        LoadErrorKind::ChildCount {
            expected, found, ..
        } => {
            assert_eq!(found, 3);
            assert!(expected.contains("four children"), "{expected}");
        }
        other => panic!("{other:?}"),
    }
    let bad = "<LoopInt queue=\"1;x\"><AlwaysSuccess/></LoopInt>";
    let err = factory().build_from_xml(&wrap(bad), "t").unwrap_err();
    assert!(matches!(err.kind, LoadErrorKind::BadValue { .. }), "{err}");
}
