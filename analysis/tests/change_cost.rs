//! The change costs on the `change` fixture workspace (`tests/fixtures/change`), a change
//! from task a to task b whose every figure is counted by hand below, and a workspace
//! without changes (`tests/fixtures/basic`). Line numbers refer to the fixture files.

use std::path::{Path, PathBuf};

use analysis::reuse::report::{Churn, NeededItem};
use analysis::reuse::{Report, analyze_file, render};

fn fixture(name: &str) -> Report {
    let path: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
        .join("reuse.toml");
    analyze_file(&path).expect("the fixture config loads")
}

fn item(path: &str, lines: usize) -> NeededItem {
    NeededItem {
        path: path.to_string(),
        lines,
    }
}

#[test]
fn the_diff_of_a_change_counted_by_hand() {
    let report = fixture("change");
    let change = report.change("a", "b").expect("the change is measured");
    assert_eq!(change.description, "sequence to fallback");
    // task b has no `plain` implementation: bt alone is measured
    assert_eq!(change.implementations.len(), 1);
    let bt = &change.implementations[0];
    assert_eq!(bt.approach, "bt");
    // Lines. a/bt.rs has 5 code lines outside its test module (3, 6-9), b/bt.rs 8 (3, 6, 8-10,
    // 13-15; the comment on line 7 is none); they share `let root = Sequence::new();` and a
    // `}`: +6 -3. b/helper.rs is new: +1. a/bt.xml has 5 code lines, b/bt.xml 7 (its comment
    // is none), sharing root, BehaviorTree and their closing tags: +3 (Fallback, its closing
    // tag, the named Sequence) -1 (`<Sequence/>`).
    assert_eq!(
        bt.lines,
        Churn {
            added: 10,
            deleted: 4
        }
    );
    // Tokens. a/bt.rs has 24 outside its tests, every one of them kept, in order, in
    // b/bt.rs's 68: +44. b/helper.rs: `pub const ONE : i32 = 1 ;` +8. The trees: a's 5
    // (root, BTCPP_format, BehaviorTree, ID, Sequence) are all in b's 7, which add Fallback
    // and the name attribute: +2.
    assert_eq!(
        bt.tokens,
        Churn {
            added: 54,
            deleted: 0
        }
    );
    // bt.rs and bt.xml changed, helper.rs is new.
    assert_eq!(bt.files_touched, 3);
    // Elements: root and BehaviorTree stay; `Sequence` goes, Fallback and the Sequence with
    // a name come.
    assert_eq!(
        bt.xml_elements,
        Churn {
            added: 2,
            deleted: 1
        }
    );
    // Outside the implementation: task b reaches Fallback (1 line) and its `new` (3), the
    // skill `double` (3) and its own domain constant (1); Sequence and the shared constant A
    // both ends reach.
    assert_eq!(
        bt.needed.framework,
        [item("fw::Fallback", 1), item("fw::Fallback::new", 3)]
    );
    assert_eq!(bt.needed.skills, [item("plan::skills::double", 3)]);
    assert!(bt.needed.solvers.is_empty());
    assert_eq!(bt.needed.domain, [item("tasks::b::domain::B", 1)]);
}

#[test]
fn the_diff_runs_on_the_lines_and_tokens_g_counts() {
    let report = fixture("change");
    let (a, b) = (
        report.implementation("a", "bt").unwrap(),
        report.implementation("b", "bt").unwrap(),
    );
    let cost = &report.change("a", "b").unwrap().implementations[0];
    // what the diff keeps of `from`, and adds, is `to`: both in G's lines and tokens
    assert_eq!(
        a.lines.glue - cost.lines.deleted + cost.lines.added,
        b.lines.glue
    );
    assert_eq!(
        a.tokens.glue - cost.tokens.deleted + cost.tokens.added,
        b.tokens.glue
    );
    assert_eq!((a.lines.glue, b.lines.glue), (10, 16));
}

#[test]
fn a_workspace_without_changes_has_no_change_costs() {
    let report = fixture("basic");
    assert!(report.changes.is_empty());
    assert!(!report.tasks.is_empty());
    assert!(!render::text(&report).contains("Change costs"));
    assert!(report.to_json().contains("\"changes\": []"));
    let with = fixture("change");
    let text = render::text(&with);
    assert!(
        text.lines()
            .any(|l| l.starts_with("a -> b") && l.contains("+10/-4") && l.contains("+54/-0")),
        "{text}"
    );
}
