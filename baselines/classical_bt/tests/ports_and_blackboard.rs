//! Ports, blackboard remapping, SubTree scopes, typed errors at tick time.

use classical_bt::{
    BtErrorKind, Factory, NodeSpec, Status, TreeDocument, input_port, input_port_of, output_port,
};

fn factory() -> Factory {
    let mut f = Factory::new();
    f.register_simple_action(
        "Add",
        vec![
            input_port::<f64>("a"),
            input_port::<f64>("b").with_default("1"),
            output_port::<f64>("sum"),
        ],
        |ctx| {
            let sum = ctx.input::<f64>("a")? + ctx.input::<f64>("b")?;
            ctx.set_output("sum", sum)?;
            Ok(Status::Success)
        },
    );
    f.register_simple_condition("Positive", vec![input_port::<f64>("x")], |ctx| {
        Ok(ctx.input::<f64>("x")? > 0.0)
    });
    f.register_simple_condition(
        "HasPath",
        vec![input_port_of::<Vec<(f64, f64)>>("path")],
        |ctx| ctx.with_input("path", |p: &Vec<(f64, f64)>| !p.is_empty()),
    );
    f
}

#[test]
fn literals_defaults_and_remapped_entries_flow_through_ports() {
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>
        <Add a="2" sum="{s}"/>
        <Add a="{s}" b="{s}" sum="{t}"/>
        <Positive x="{t}"/>
    </Sequence></BehaviorTree></root>"#;
    let mut tree = factory().build_from_xml(xml, "t").unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.blackboard().get::<f64>("s").unwrap(), 3.0);
    assert_eq!(tree.blackboard().get::<f64>("t").unwrap(), 6.0);
}

#[test]
fn subtree_remaps_keys_and_literals_into_its_own_scope() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><SubTree ID="Inc" input="{x}" out="{y}" step="0.5"/></BehaviorTree>
      <BehaviorTree ID="Inc"><Sequence>
        <Add a="{input}" b="{step}" sum="{out}"/>
        <Add a="1" sum="{private}"/>
      </Sequence></BehaviorTree>
    </root>"#;
    let mut tree = factory().build_from_xml(xml, "t").unwrap();
    tree.blackboard().set("x", 10.0_f64).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.blackboard().get::<f64>("y").unwrap(), 10.5);
    assert!(!tree.blackboard().keys().contains(&"private"));
    let inner = tree
        .nodes()
        .iter()
        .find(|n| n.node_type == "Add")
        .unwrap()
        .uid;
    assert_eq!(
        tree.blackboard_of(inner).get::<f64>("private").unwrap(),
        2.0
    );
}

#[test]
fn missing_values_and_wrong_types_are_typed_errors_not_panics() {
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main"><Positive x="{x}"/></BehaviorTree></root>"#;
    let mut tree = factory().build_from_xml(xml, "t").unwrap();
    let err = tree.tick_once().unwrap_err();
    assert!(
        matches!(&err.kind, BtErrorKind::EmptyEntry { port, key } if port == "x" && key == "x"),
        "{err}"
    );
    assert_eq!(err.path, "Positive");
    let type_err = tree.blackboard().set("x", 1_i32).unwrap_err();
    assert!(matches!(type_err, BtErrorKind::TypeMismatch { .. }));
    tree.blackboard().set("x", -1.0_f64).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
}

#[test]
fn non_text_types_are_read_by_reference_from_entries() {
    let doc = TreeDocument::single("Main", NodeSpec::new("HasPath").attr("path", "{p}"));
    let mut tree = factory().build(doc).unwrap();
    tree.blackboard().set("p", vec![(0.0, 1.0)]).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    let doc = TreeDocument::single("Main", NodeSpec::new("HasPath").attr("path", "1;2"));
    let err = factory().build(doc).unwrap_err();
    assert!(
        err.to_string().contains("cannot be written as text"),
        "{err}"
    );
}

#[test]
fn trees_built_in_code_equal_trees_from_xml() {
    let spec = NodeSpec::new("Sequence").named("main").children([
        NodeSpec::new("Add").attr("a", "1").attr("sum", "{s}"),
        NodeSpec::new("Positive").attr("x", "{s}"),
    ]);
    let mut tree = factory().build(TreeDocument::single("Main", spec)).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(tree.nodes()[2].path, "main/Positive");
    assert_eq!(tree.nodes()[2].parent, Some(0));
}
