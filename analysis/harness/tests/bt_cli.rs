//! `harness bt trace|bench|dot` as researchers and our checks use them.

use std::io::Write;

mod common;

use common::{harness, scratch_path, stdout};

fn temp_tree(name: &str, body: &str) -> std::path::PathBuf {
    let path = scratch_path("bt_cli", name);
    let mut f = std::fs::File::create(&path).unwrap();
    write!(
        f,
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n{body}\n</BehaviorTree>\n</root>\n"
    )
    .unwrap();
    path
}

#[test]
fn trace_prints_the_documented_example_exactly() {
    let out = harness(&[
        "bt",
        "trace",
        "tests/bt_trees/reactive_example.xml",
        "--ticks",
        "3",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        stdout(&out),
        "tick 1: C:S A:R -> RUNNING\ntick 2: C:S A:R -> RUNNING\ntick 3: C:F ~A -> FAILURE\n"
    );
}

#[test]
fn trace_uses_a_virtual_clock_of_dt_seconds_per_tick() {
    let out = harness(&["bt", "trace", "tests/bt_trees/timeout.xml", "--ticks", "4"]);
    assert_eq!(
        stdout(&out),
        "tick 1: Slow:R -> RUNNING\ntick 2: Slow:R -> RUNNING\ntick 3: Slow:R -> RUNNING\ntick 4: ~Slow -> FAILURE\n"
    );
    let out = harness(&[
        "bt",
        "trace",
        "tests/bt_trees/timeout.xml",
        "--ticks",
        "2",
        "--dt",
        "0.3",
    ]);
    assert_eq!(
        stdout(&out),
        "tick 1: Slow:R -> RUNNING\ntick 2: ~Slow -> FAILURE\n"
    );
}

#[test]
fn trace_prints_the_entries_named_on_root_as_behaviortree_cpp_does() {
    // A conformance case whose committed trace BehaviorTree.CPP 4.8.2 itself printed,
    // entries included: the harness must print the same lines.
    let case = "../../baselines/classical_bt/tests/conformance/script_concat";
    let out = harness(&["bt", "trace", &format!("{case}.xml"), "--ticks", "10"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let expected = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("{case}.trace")),
    )
    .unwrap();
    assert!(expected.contains(" | log="), "the case prints entries");
    assert_eq!(stdout(&out), expected);
}

#[test]
fn a_traced_entry_without_a_value_prints_a_dash() {
    let path = scratch_path("bt_cli", "entries.xml");
    std::fs::write(
        &path,
        "<root BTCPP_format=\"4\" trace_entries=\"n missing\">\n<BehaviorTree ID=\"Main\">\n\
         <Sequence><Script code=\"n := 2.5\"/><TestAction name=\"A\" outcomes=\"R,S\"/></Sequence>\n\
         </BehaviorTree>\n</root>\n",
    )
    .unwrap();
    let out = harness(&["bt", "trace", path.to_str().unwrap(), "--ticks", "2"]);
    assert_eq!(
        stdout(&out),
        "tick 1: A:R -> RUNNING | n=2.500000 missing=-\ntick 2: A:S -> SUCCESS | n=2.500000 missing=-\n"
    );
}

#[test]
fn a_tick_without_events_prints_an_empty_event_list() {
    let path = temp_tree("empty.xml", "<AlwaysSuccess/>");
    let out = harness(&["bt", "trace", path.to_str().unwrap(), "--ticks", "2"]);
    assert_eq!(stdout(&out), "tick 1: -> SUCCESS\ntick 2: -> SUCCESS\n");
}

#[test]
fn trace_errors_go_to_stderr_with_a_non_zero_exit() {
    let cases = [
        (
            "unknown.xml",
            "<Sequence><Fly name=\"x\"/></Sequence>",
            "unknown node type `Fly`",
        ),
        (
            "letter.xml",
            "<TestCondition name=\"C\" outcomes=\"S,R\"/>",
            "bad outcome `R`",
        ),
        (
            "dup.xml",
            "<Sequence><TestAction name=\"A\" outcomes=\"S\"/><TestAction name=\"A\" outcomes=\"F\"/></Sequence>",
            "named `A`",
        ),
    ];
    for (file, body, message) in cases {
        let path = temp_tree(file, body);
        let out = harness(&["bt", "trace", path.to_str().unwrap(), "--ticks", "1"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{file} should fail");
        assert!(err.contains(message), "{file}: {err}");
        assert!(
            err.contains(file),
            "{file}: the error names the file: {err}"
        );
        assert!(out.stdout.is_empty(), "{file}: nothing on stdout");
    }
    let out = harness(&["bt", "trace", "/no/such.xml", "--ticks", "1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("/no/such.xml"));
}

#[test]
fn bench_prints_its_figures_as_the_last_line() {
    let path = temp_tree(
        "bench.xml",
        "<Sequence><AlwaysSuccess/><AlwaysSuccess/><Inverter><AlwaysFailure/></Inverter></Sequence>",
    );
    let out = harness(&["bt", "bench", path.to_str().unwrap(), "--ticks", "20000"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = stdout(&out);
    let last = text.lines().last().unwrap();
    let fields: Vec<(&str, &str)> = last
        .split(' ')
        .map(|kv| kv.split_once('=').unwrap())
        .collect();
    assert_eq!(fields[0], ("nodes", "5"));
    assert_eq!(fields[1].0, "ns_per_tick");
    assert_eq!(fields[2].0, "ns_per_node_tick");
    let per_tick: f64 = fields[1].1.parse().unwrap();
    let per_node: f64 = fields[2].1.parse().unwrap();
    assert!(per_tick > 0.0);
    assert!((per_tick / 5.0 - per_node).abs() < 0.01 * per_tick.max(1.0));
}

#[test]
fn dot_prints_a_digraph() {
    let out = harness(&["bt", "dot", "tests/bt_trees/reactive_example.xml"]);
    assert!(out.status.success());
    let text = stdout(&out);
    assert!(text.starts_with("digraph behavior_tree {"), "{text}");
    assert!(
        text.contains("n0 -> n1;") && text.contains("n0 -> n2;"),
        "{text}"
    );
}
