//! Conformance with BehaviorTree.CPP: every `tests/conformance/NAME.xml` is ticked 10
//! times with scripted leaves, and the trace must equal the committed `NAME.trace`, which
//! BehaviorTree.CPP 4.8.2 itself produced through `tests/conformance/btcpp_trace.py` (the
//! folder's README has the command that regenerates them all). A case whose `<root>` has
//! `trace_entries="KEY ..."` also prints those blackboard entries after each tick. Files
//! that cases include are in `tests/conformance/included/`. No Python runs here.

use std::path::Path;

use classical_bt::Factory;
use classical_bt::scripted::{
    ScriptLog, entries_suffix, register_scripted_leaves, trace_line, traced_entries,
};

fn trace(xml: &str, path: &Path, ticks: usize) -> String {
    let log = ScriptLog::default();
    let mut factory = Factory::new();
    register_scripted_leaves(&mut factory, &log);
    let mut tree = factory.build_from_file(path).unwrap();
    let keys = traced_entries(xml);
    let mut out = String::new();
    for k in 1..=ticks {
        log.borrow_mut().clear();
        let status = tree.tick_once().unwrap();
        out.push_str(&trace_line(k, &log.borrow(), status));
        out.push_str(&entries_suffix(&mut tree, &keys));
        out.push('\n');
    }
    out
}

#[test]
fn traces_match_behaviortree_cpp() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/conformance");
    let mut cases = 0;
    let mut mismatches = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(&dir).unwrap().flatten().collect();
    entries.sort_by_key(|e| e.path());
    for entry in entries {
        let path = entry.path();
        if path.extension().is_none_or(|e| e != "xml") {
            continue;
        }
        cases += 1;
        let xml = std::fs::read_to_string(&path).unwrap();
        let expected = std::fs::read_to_string(path.with_extension("trace")).unwrap();
        let got = trace(&xml, &path, 10);
        if got != expected {
            mismatches.push(format!(
                "{}:\n--- BehaviorTree.CPP\n{expected}--- classical_bt\n{got}",
                path.display()
            ));
        }
    }
    assert!(cases >= 80, "conformance cases missing: found {cases}");
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}
