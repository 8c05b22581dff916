//! `harness bt check` and `harness bt model` on a BehaviorTree.CPP project, and the bad
//! inputs of `bt trace/dot` that must be clear errors (a nesting too deep, a `--dt` no
//! duration can hold).

mod common;

use common::{harness, scratch_path, stderr, stdout};

fn write(name: &str, text: &str) -> String {
    let path = scratch_path("bt_check_cli", name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn check_reports_each_file_and_fails_when_one_does() {
    let main = write(
        "main.xml",
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence _collapsed=\"true\">\
         <Move goal=\"{g}\"/><SubTree ID=\"Pick\"/></Sequence>\n</BehaviorTree>\n\
         <TreeNodesModel><Action ID=\"Move\"><input_port name=\"goal\"/></Action></TreeNodesModel>\n\
         </root>\n",
    );
    let pick = write(
        "pick.xml",
        "junk<root BTCPP_format=\"4\"><BehaviorTree ID=\"Pick\"><Grasp/></BehaviorTree></root>",
    );
    let bad = write(
        "bad.xml",
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Bad\">\n<Move goal=\"1\" typo=\"2\"/>\n\
         </BehaviorTree>\n</root>",
    );
    let out = harness(&["bt", "check", &main, &pick, "--stub-unknown"]);
    assert!(out.status.success(), "{}{}", stdout(&out), stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains(&format!("ok {main} (1 trees: Main)")),
        "{text}"
    );
    assert!(
        text.contains(&format!("{pick}:1:1: warning: text before")),
        "{text}"
    );
    assert!(text.ends_with("2 of 2 files loaded and built\n"), "{text}");

    let out = harness(&["bt", "check", &main, &pick]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stdout(&out).contains("unknown node type `Move`"),
        "{}",
        stdout(&out)
    );

    let out = harness(&["bt", "check", &main, &pick, &bad, "--stub-unknown"]);
    assert_eq!(out.status.code(), Some(1));
    let text = stdout(&out);
    assert!(
        text.contains(&format!(
            "FAILED {bad}:3:1: node type `Move` has no port `typo`"
        )),
        "{text}"
    );
    assert!(text.ends_with("2 of 3 files loaded and built\n"), "{text}");
}

#[test]
fn model_prints_a_tree_nodes_model_that_check_reads_back() {
    let uses = write(
        "uses.xml",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"U\"><Sequence><Wait sec=\"1\"/>\
         <Guard><AlwaysSuccess/></Guard></Sequence></BehaviorTree></root>",
    );
    let out = harness(&["bt", "model", &uses]);
    assert!(out.status.success(), "{}", stderr(&out));
    let model = stdout(&out);
    for part in [
        "<TreeNodesModel>",
        "<Action ID=\"TestAction\">",
        "<input_port name=\"outcomes\" type=\"std::string\">",
        "<Action ID=\"Wait\">",
        "<input_port name=\"sec\" type=\"BT::AnyTypeAllowed\"/>",
        "<Decorator ID=\"Guard\"/>",
    ] {
        assert!(model.contains(part), "{part} missing:\n{model}");
    }
    let model_file = write("model.xml", &model);
    let out = harness(&["bt", "check", &model_file]);
    assert!(out.status.success(), "{}", stdout(&out));
    assert!(stdout(&out).contains("(0 trees: )"), "{}", stdout(&out));
}

#[test]
fn too_deep_trees_and_huge_time_steps_are_clear_errors() {
    let deep = format!(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">{}<AlwaysSuccess/>{}</BehaviorTree></root>",
        "<Inverter>".repeat(12_000),
        "</Inverter>".repeat(12_000)
    );
    let deep = write("deep.xml", &deep);
    for args in [
        vec!["bt", "dot", &deep],
        vec!["bt", "trace", &deep, "--ticks", "1"],
        vec!["bt", "bench", &deep, "--ticks", "1"],
    ] {
        let out = harness(&args);
        assert!(!out.status.success(), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("nested more than 499 levels"),
            "{args:?}: {}",
            stderr(&out)
        );
    }
    let tree = write(
        "one.xml",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>",
    );
    for dt in ["1e300", "-1", "NaN", "1e18"] {
        let dt = format!("--dt={dt}");
        let out = harness(&["bt", "trace", &tree, "--ticks", "100", &dt]);
        assert!(!out.status.success(), "{dt}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("--dt must be"),
            "{dt}: {}",
            stderr(&out)
        );
    }
}
