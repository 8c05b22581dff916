//! Loading trees: every kind of bad input is a typed error with file, line and column;
//! supported XML round-trips through the writer.

use classical_bt::{Factory, LoadErrorKind, NodeSpec, TreeDocument, input_port, output_port, xml};

fn wrap(body: &str) -> String {
    format!(
        "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    {body}\n  </BehaviorTree>\n</root>\n"
    )
}

fn load_err(xml: &str) -> classical_bt::LoadError {
    let mut factory = Factory::new();
    factory.register_simple_action(
        "Add",
        vec![input_port::<f64>("a"), output_port::<f64>("sum")],
        |_| Ok(classical_bt::Status::Success),
    );
    factory.build_from_xml(xml, "tree.xml").unwrap_err()
}

#[test]
fn malformed_xml_names_file_line_and_column() {
    let err = load_err(
        "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n  </BehaviorTree>\n</root>",
    );
    assert!(matches!(err.kind, LoadErrorKind::Xml(_)), "{err}");
    assert_eq!(err.position.source, "tree.xml");
    assert_eq!(err.position.line, 4, "{err}");
    assert!(err.to_string().starts_with("tree.xml:4:"), "{err}");
}

#[test]
fn unknown_node_type_is_located() {
    let err = load_err(&wrap("<Sequence>\n      <Fly/>\n    </Sequence>"));
    assert_eq!(err.kind, LoadErrorKind::UnknownNodeType("Fly".into()));
    assert_eq!((err.position.line, err.position.column), (4, 7), "{err}");
}

#[test]
fn unknown_and_missing_ports_and_bad_values_are_errors() {
    let err = load_err(&wrap("<Add a=\"1\" b=\"2\"/>"));
    assert!(
        matches!(&err.kind, LoadErrorKind::UnknownPort { port, .. } if port == "b"),
        "{err}"
    );
    let err = load_err(&wrap("<Add/>"));
    assert!(
        matches!(&err.kind, LoadErrorKind::MissingPort { port, .. } if port == "a"),
        "{err}"
    );
    let err = load_err(&wrap("<Add a=\"one\"/>"));
    assert!(
        matches!(&err.kind, LoadErrorKind::BadValue { port, .. } if port == "a"),
        "{err}"
    );
    let err = load_err(&wrap("<Add a=\"1\" sum=\"3\"/>"));
    assert!(
        matches!(&err.kind, LoadErrorKind::BadValue { port, .. } if port == "sum"),
        "{err}"
    );
    let err = load_err(&wrap("<Repeat num_cycles=\"x\"><AlwaysSuccess/></Repeat>"));
    assert_eq!(err.position.line, 3);
    assert!(err.to_string().contains("num_cycles"), "{err}");
}

#[test]
fn entry_used_with_two_types_is_an_error() {
    let err = load_err(&wrap(
        "<Sequence><Add a=\"1\" sum=\"{x}\"/><Repeat num_cycles=\"{x}\"><AlwaysSuccess/></Repeat></Sequence>",
    ));
    assert!(
        matches!(err.kind, LoadErrorKind::EntryTypeConflict { .. }),
        "{err}"
    );
}

#[test]
fn subtree_errors_unknown_and_recursive() {
    let err = load_err(&wrap("<SubTree ID=\"Nope\"/>"));
    assert_eq!(err.kind, LoadErrorKind::UnknownSubtree("Nope".into()));
    let xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">\n<BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n<BehaviorTree ID=\"B\"><Sequence><SubTree ID=\"A\"/></Sequence></BehaviorTree>\n</root>";
    let err = load_err(xml);
    assert!(
        matches!(&err.kind, LoadErrorKind::RecursiveSubtree(chain) if chain == "A -> B -> A"),
        "{err}"
    );
    assert_eq!(err.position.line, 3);
    let err = load_err(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"X\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>",
    );
    assert_eq!(err.kind, LoadErrorKind::UnknownSubtree("X".into()));
}

#[test]
fn unsupported_features_are_rejected_by_name() {
    for body in [
        "<Script code=\"{code}\"/>",
        "<ManualSelector><AlwaysSuccess/></ManualSelector>",
    ] {
        let err = load_err(&wrap(body));
        assert!(err.to_string().contains("unsupported"), "{body}: {err}");
    }
    let err = load_err(
        "<root BTCPP_format=\"3\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>",
    );
    assert!(matches!(err.kind, LoadErrorKind::Unsupported(_)), "{err}");
}

#[test]
fn child_counts_are_checked() {
    let err = load_err(&wrap("<Inverter/>"));
    assert!(
        matches!(err.kind, LoadErrorKind::ChildCount { found: 0, .. }),
        "{err}"
    );
    let err = load_err(&wrap("<IfThenElse><AlwaysSuccess/></IfThenElse>"));
    assert!(
        matches!(err.kind, LoadErrorKind::ChildCount { found: 1, .. }),
        "{err}"
    );
    let err = load_err(&wrap("<AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess>"));
    assert!(
        matches!(err.kind, LoadErrorKind::ChildCount { found: 1, .. }),
        "{err}"
    );
    let err = load_err(&wrap("<Sequence/>"));
    assert!(
        matches!(err.kind, LoadErrorKind::ChildCount { found: 0, .. }),
        "{err}"
    );
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    let err = Factory::new()
        .build_from_file(std::path::Path::new("/no/such/tree.xml"))
        .unwrap_err();
    assert!(matches!(err.kind, LoadErrorKind::Io(_)));
    assert!(err.to_string().contains("/no/such/tree.xml"));
}

#[test]
fn xml_round_trips_through_the_writer() {
    let text = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n\
        <BehaviorTree ID=\"Main\"><ReactiveSequence name=\"top\">\
        <Repeat num_cycles=\"2\"><AlwaysSuccess/></Repeat>\
        <SubTree ID=\"Sub\" goal=\"{target}\" speed=\"0.5\"/>\
        <Action ID=\"AlwaysFailure\" name=\"a &amp; b\"/></ReactiveSequence></BehaviorTree>\n\
        <BehaviorTree ID=\"Sub\"><Inverter><AlwaysFailure/></Inverter></BehaviorTree></root>";
    let doc = xml::parse_document(text, "<string>").unwrap();
    let written = xml::to_xml(&doc);
    let again = xml::parse_document(&written, "<string>").unwrap();
    let strip = |d: &TreeDocument| {
        fn spec(s: &NodeSpec) -> NodeSpec {
            NodeSpec {
                line: 0,
                column: 0,
                attribute_positions: Vec::new(),
                children: s.children.iter().map(spec).collect(),
                ..s.clone()
            }
        }
        d.trees
            .iter()
            .map(|t| (t.id.clone(), spec(&t.root)))
            .collect::<Vec<_>>()
    };
    assert_eq!(strip(&doc), strip(&again));
    assert_eq!(again.main_tree.as_deref(), Some("Main"));
    assert!(written.contains("name=\"a &amp; b\""));
    assert!(Factory::new().build_from_xml(&written, "w").is_ok());
}

#[test]
fn dot_export_has_one_node_per_tree_node_and_edges_in_order() {
    let tree = Factory::new()
        .build_from_xml(
            &wrap("<Sequence name=\"s\"><AlwaysSuccess/><Inverter><AlwaysFailure/></Inverter></Sequence>"),
            "t",
        )
        .unwrap();
    let dot = xml::to_dot(&tree);
    assert!(dot.starts_with("digraph behavior_tree {"));
    assert_eq!(dot.matches("[label=").count(), 4);
    assert!(dot.contains("n0 [label=\"Sequence\\ns\""));
    let e1 = dot.find("n0 -> n1;").unwrap();
    let e2 = dot.find("n0 -> n2;").unwrap();
    assert!(e1 < e2);
    assert!(dot.contains("n2 -> n3;"));
}
