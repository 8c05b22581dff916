//! The scripting language, the Script, ScriptCondition and Precondition nodes, the
//! pre/post-condition attributes and `_autoremap`: results, typing, and the errors of bad
//! scripts (at load time with file, line and column, or at tick time naming the script
//! and the entry).

use classical_bt::{BtErrorKind, Factory, LoadErrorKind, Status, Tree, input_port};

fn wrap(body: &str) -> String {
    format!(
        "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    {body}\n  </BehaviorTree>\n</root>"
    )
}

fn build(body: &str) -> Tree {
    let mut factory = Factory::new();
    factory.register_simple_condition("IsPositive", vec![input_port::<i32>("n")], |ctx| {
        Ok(ctx.input::<i32>("n")? > 0)
    });
    factory.build_from_xml(&wrap(body), "tree.xml").unwrap()
}

fn text(tree: &mut Tree, key: &str) -> String {
    tree.blackboard()
        .value_text(key)
        .unwrap_or_else(|| "-".into())
}

#[test]
fn scripts_compute_with_behaviortree_cpp_types() {
    let mut tree = build(
        "<Script code=\"a := 3; b := a * 2.5; c := a == 3 ? 'yes' : 'no'; d := 'n=' .. a; \
         e := 7 / 2; f := 0x0F &amp; 6; g := 1 &lt; a &lt; 5; a += 1; h := true; \
         i := 2 - 3 - 4\"/>",
    );
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    let got: Vec<String> = ["a", "b", "c", "d", "e", "f", "g", "h", "i"]
        .iter()
        .map(|k| text(&mut tree, k))
        .collect();
    assert_eq!(
        got,
        [
            "4", "7.500000", "yes", "n=3", "3.500000", "6.000000", "1.000000", "1", "3.000000"
        ]
    );
}

#[test]
fn script_condition_and_precondition_decide_by_the_script() {
    let mut tree = build(
        "<Sequence><Script code=\"x := 5\"/>\
         <ScriptCondition code=\"x &gt; 4 &amp;&amp; x != 6\"/>\
         <Precondition if=\"x == 6\" else=\"SUCCESS\"><AlwaysFailure/></Precondition>\
         <Script code=\"x = 6\"/></Sequence>",
    );
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(text(&mut tree, "x"), "6");
    let mut tree = build("<Precondition if=\"1 &gt; 2\"><AlwaysSuccess/></Precondition>");
    assert_eq!(tree.tick_once().unwrap(), Status::Failure);
}

#[test]
fn entries_keep_the_type_of_their_port_or_first_assignment() {
    let mut tree = build(
        "<Sequence><Script code=\"n := 4\"/><IsPositive n=\"{n}\"/>\
         <Script code=\"n = 2.5\"/></Sequence>",
    );
    let err = tree.tick_once().unwrap_err();
    let BtErrorKind::Script { script, message } = &err.kind else {
        panic!("not a script error: {err}");
    };
    assert_eq!(script, "n = 2.5");
    assert!(
        message.contains("`n`") && message.contains("i32"),
        "{message}"
    );
    assert_eq!(tree.blackboard().get::<i32>("n").unwrap(), 4);

    let mut tree = build("<Script code=\"s := 'text'; s = 3\"/>");
    let err = tree.tick_once().unwrap_err();
    assert!(err.to_string().contains("entry `s`"), "{err}");
}

#[test]
fn undefined_entries_are_tick_errors_naming_script_and_entry() {
    let mut tree = build("<Script code=\"y := missing + 1\"/>");
    let err = tree.tick_once().unwrap_err().to_string();
    assert!(
        err.contains("missing + 1") && err.contains("`missing`"),
        "{err}"
    );
    let mut tree = build("<Script code=\"y = 1\"/>");
    let err = tree.tick_once().unwrap_err().to_string();
    assert!(err.contains("use `:=`"), "{err}");
    let mut tree = build("<ScriptCondition code=\"3\"/>");
    let err = tree.tick_once().unwrap_err().to_string();
    assert!(err.contains("not a boolean"), "{err}");
}

#[test]
fn syntax_errors_name_file_line_column_and_position_in_the_script() {
    let cases = [
        ("x := (1 + 2", 12, "expected `)`"),
        ("x := 1 % 2", 8, "unexpected character `%`"),
        ("x := 1 + 2 &amp; 3", 12, "cannot be mixed"),
        ("x := 'a' .. -1", 13, "cannot be mixed"),
        ("x := 1;", 7, "trailing `;`"),
        ("x := 3a", 7, "invalid suffix"),
        ("", 1, "empty script"),
        ("a = b = 1", 7, "cannot be chained"),
        ("3 := 4", 1, "must be a blackboard entry"),
    ];
    let deep = format!("x := {}1{}", "(".repeat(5000), ")".repeat(5000));
    let minus = format!("x := {}1", "-".repeat(150));
    let long = format!("x := 1{}", " + 1".repeat(5000));
    for (code, column, message) in cases {
        let xml = wrap(&format!(
            "<Sequence>\n      <Script name=\"s\" code=\"{code}\"/></Sequence>"
        ));
        let err = Factory::new().build_from_xml(&xml, "tree.xml").unwrap_err();
        assert_eq!(err.position.source, "tree.xml");
        assert_eq!(
            (err.position.line, err.position.column),
            (4, 24),
            "{code}: {err}"
        );
        let LoadErrorKind::Script {
            attribute,
            column: at,
            message: m,
            ..
        } = &err.kind
        else {
            panic!("{code}: not a script error: {err}");
        };
        assert_eq!(attribute, "code");
        assert_eq!(*at, column, "{code}: {err}");
        assert!(m.contains(message), "{code}: {m}");
    }
    let deep_paren = format!("x := {}1{}", "(".repeat(300), ")".repeat(300));
    for (code, message) in [
        (deep, "tokens"),
        (deep_paren, "levels deep"),
        (long, "tokens"),
    ] {
        let err = Factory::new()
            .build_from_xml(&wrap(&format!("<Script code=\"{code}\"/>")), "t.xml")
            .unwrap_err();
        assert!(err.to_string().contains(message), "{err}");
    }
    let mut tree = build(&format!("<Script code=\"{minus}\"/>"));
    tree.tick_once().unwrap();
    assert_eq!(text(&mut tree, "x"), "1.000000");
    let err = Factory::new()
        .build_from_xml(&wrap("<AlwaysSuccess _failureIf=\"x ==\"/>"), "t.xml")
        .unwrap_err();
    assert!(
        err.to_string()
            .starts_with("t.xml:3:20: attribute `_failureIf`"),
        "{err}"
    );
}

#[test]
fn registered_enums_are_constants_in_scripts() {
    let mut factory = Factory::new();
    factory.register_scripting_enum("RED", 1).unwrap();
    factory.register_scripting_enum("GREEN", 2).unwrap();
    assert!(factory.register_scripting_enum("RED", 3).is_err());
    let mut tree = factory
        .build_from_xml(
            &wrap("<Script code=\"c := GREEN; same := c == 2; named := 'RED' == RED\"/>"),
            "t",
        )
        .unwrap();
    tree.tick_once().unwrap();
    assert_eq!(text(&mut tree, "c"), "2.000000");
    assert_eq!(text(&mut tree, "same"), "1.000000");
    assert_eq!(text(&mut tree, "named"), "1.000000");
}

#[test]
fn pre_conditions_decide_before_the_node_and_post_conditions_run_after() {
    let mut tree = build(
        "<Sequence><Script code=\"n := 0; done := 0; failed := 0\"/>\
         <AlwaysSuccess _failureIf=\"n &gt; 1\" _onSuccess=\"done += 1\" _onFailure=\"failed += 1\" \
          _post=\"n += 1\"/></Sequence>",
    );
    let statuses: Vec<Status> = (0..3).map(|_| tree.tick_once().unwrap()).collect();
    assert_eq!(
        statuses,
        [Status::Success, Status::Success, Status::Success]
    );
    // The Script resets n each time, so the pre-condition never holds.
    assert_eq!(text(&mut tree, "done"), "1");
    let mut tree =
        build("<Sequence><AlwaysFailure _successIf=\"true\" _onSuccess=\"ok := 1\"/></Sequence>");
    assert_eq!(tree.tick_once().unwrap(), Status::Success);
    assert_eq!(text(&mut tree, "ok"), "1");
}

#[test]
fn autoremap_lets_a_subtree_use_the_parents_entries() {
    let xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\
        <BehaviorTree ID=\"Main\"><Sequence><Script code=\"x := 1\"/>\
        <SubTree ID=\"Sub\" _autoremap=\"true\" k=\"5\"/></Sequence></BehaviorTree>\
        <BehaviorTree ID=\"Sub\"><Script code=\"x += 1; y := 2; _private := 3; kk := k\"/></BehaviorTree>\
        </root>";
    let mut tree = Factory::new().build_from_xml(xml, "t").unwrap();
    tree.tick_once().unwrap();
    assert_eq!(text(&mut tree, "x"), "2");
    assert_eq!(text(&mut tree, "kk"), "5");
    assert_eq!(text(&mut tree, "y"), "2");
    assert_eq!(text(&mut tree, "_private"), "-");
    assert_eq!(text(&mut tree, "k"), "-");
}

#[test]
fn a_while_that_turns_false_halts_the_running_node_and_leaves_it_idle() {
    let mut factory = Factory::new();
    let log = classical_bt::scripted::ScriptLog::default();
    classical_bt::scripted::register_scripted_leaves(&mut factory, &log);
    let xml = wrap(
        "<ReactiveSequence><Script code=\"n := 1\" _skipIf=\"true\"/>\
         <TestAction name=\"Run\" outcomes=\"R\" _while=\"go == 1\" _onHalted=\"h := 1\"/>\
         </ReactiveSequence>",
    );
    let mut tree = factory.build_from_xml(&xml, "t").unwrap();
    tree.blackboard().set("go", 1_i64).unwrap();
    assert_eq!(tree.tick_once().unwrap(), Status::Running);
    assert_eq!(tree.node_status(2), Status::Running);
    tree.blackboard().set("go", 0_i64).unwrap();
    // Both children skipped: the ReactiveSequence is skipped too.
    assert_eq!(tree.tick_once().unwrap(), Status::Skipped);
    assert_eq!(tree.node_status(2), Status::Idle);
    assert_eq!(text(&mut tree, "h"), "1");
    let events = log.borrow();
    assert!(
        matches!(events.last(), Some(classical_bt::scripted::ScriptEvent::Halt(name)) if &**name == "Run"),
        "{events:?}"
    );
}
