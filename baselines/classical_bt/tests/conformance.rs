//! Conformance with BehaviorTree.CPP: every `tests/conformance/NAME.xml` is ticked 10
//! times with scripted leaves, and the trace must equal the committed `NAME.trace`, which
//! BehaviorTree.CPP 4.8.2 itself produced through `tests/conformance/btcpp_trace.py` (the
//! folder's README has the command that regenerates them all). No Python runs here.

use std::path::Path;

use classical_bt::Factory;
use classical_bt::scripted::{ScriptLog, register_scripted_leaves, trace_line};

fn trace(xml: &str, source: &str, ticks: usize) -> String {
    let log = ScriptLog::default();
    let mut factory = Factory::new();
    register_scripted_leaves(&mut factory, &log);
    let mut tree = factory.build_from_xml(xml, source).unwrap();
    let mut out = String::new();
    for k in 1..=ticks {
        log.borrow_mut().clear();
        let status = tree.tick_once().unwrap();
        out.push_str(&trace_line(k, &log.borrow(), status));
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
        let got = trace(&xml, &path.display().to_string(), 10);
        if got != expected {
            mismatches.push(format!(
                "{}:\n--- BehaviorTree.CPP\n{expected}--- classical_bt\n{got}",
                path.display()
            ));
        }
    }
    assert!(cases >= 51, "conformance cases missing: found {cases}");
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}
