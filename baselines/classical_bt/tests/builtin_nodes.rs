//! The built-in nodes against the default `BehaviorTreeFactory` of BehaviorTree.CPP 4.8.2
//! itself (PyPI behaviortreepy 0.1.4 in the shared test venv): every name of
//! [`BUILTIN_NODES`] is a node type BehaviorTree.CPP registers by default, and the
//! BehaviorTree.CPP nodes that classical_bt refuses as unsupported are ones its factory
//! does not register by default.

use std::io::Write as _;
use std::process::{Command, Stdio};

use classical_bt::{BUILTIN_NODES, Factory, LoadErrorKind};

/// Prints `NAME registered` or `NAME unknown` for each name read from stdin.
const PROBE: &str = r#"
import sys
import behaviortreepy as bt

for name in sys.stdin.read().split():
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="Main"><{name}/></BehaviorTree></root>'
    try:
        bt.BehaviorTreeFactory().create_tree_from_text(xml)
        known = True
    except Exception as e:  # a known node without its children or ports fails otherwise
        known = "Node not recognized" not in str(e)
    print(name, "registered" if known else "unknown")
"#;

/// The BehaviorTree.CPP v4 nodes that the crate docs list as not provided.
const NOT_PROVIDED: &[&str] = &["ManualSelector", "SubTreePlus", "PopFromQueue", "TryCatch"];

#[test]
fn builtin_nodes_are_behaviortree_cpp_defaults_and_refused_ones_are_not() {
    let python = test_support::pyvenv::python_with(&["behaviortreepy==0.1.4"])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut child = Command::new(python)
        .args(["-c", PROBE])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python starts");
    let names: Vec<&str> = BUILTIN_NODES.iter().chain(NOT_PROVIDED).copied().collect();
    let mut input = child.stdin.take().expect("stdin is piped");
    writeln!(input, "{}", names.join(" ")).expect("the probe reads its input");
    drop(input);
    let output = child.wait_with_output().expect("the probe finishes");
    assert!(output.status.success(), "the probe failed");
    let answers = String::from_utf8(output.stdout).expect("utf-8 output");
    let answers: Vec<&str> = answers.lines().collect();
    assert_eq!(answers.len(), names.len(), "one answer per name");
    for (name, answer) in names.iter().zip(answers) {
        let expected = if NOT_PROVIDED.contains(name) {
            "unknown"
        } else {
            "registered"
        };
        assert_eq!(answer, format!("{name} {expected}"));
    }
    for name in NOT_PROVIDED {
        let xml = format!(
            "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><{name}/></BehaviorTree></root>"
        );
        let err = Factory::new().build_from_xml(&xml, "t.xml").unwrap_err();
        assert!(
            matches!(err.kind, LoadErrorKind::Unsupported(_)),
            "{name}: {err}"
        );
    }
}
