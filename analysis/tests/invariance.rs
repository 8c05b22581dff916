//! Refactors that change no behaviour change no figure: the fixture workspaces of
//! `tests/fixtures/invariance/` each apply one refactor to the framework of `base/` (its
//! task code is shared), and every figure of the marginal rule (F, G, D, T, L, I, the
//! tokens, each component's frequency and C_k, the sets' C) stays as it was. Inlining a
//! helper removes lines, and the test says how many; the module rule's C, which moves with
//! the code, is shown to move where it does.

use std::path::{Path, PathBuf};

use analysis::reuse::analyze_file;
use analysis::reuse::report::ImplementationReport;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/invariance")
        .join(name)
        .join("reuse.toml")
}

fn measured(name: &str) -> ImplementationReport {
    let report = analyze_file(&fixture(name)).expect("the fixture config loads");
    let warnings: Vec<String> = report
        .diagnostics
        .iter()
        .filter(|d| d.severity == analysis::reuse::diagnostics::Severity::Warning)
        .map(|d| d.to_string())
        .collect();
    assert!(warnings.is_empty(), "{name}: {warnings:#?}");
    report.implementation("t1", "bt").unwrap().clone()
}

/// Every figure the marginal rule gives, by name.
fn figures(i: &ImplementationReport) -> Vec<(String, usize)> {
    let mut out = vec![
        ("F".to_string(), i.lines.framework),
        ("G".to_string(), i.lines.glue),
        ("D".to_string(), i.lines.domain),
        ("T".to_string(), i.lines.skills),
        ("L".to_string(), i.lines.solvers),
        ("I".to_string(), i.lines.interface),
        ("G tokens".to_string(), i.tokens.glue),
        ("D tokens".to_string(), i.tokens.domain),
        ("C (Table 1)".to_string(), i.component_lines.table1),
        ("C (all)".to_string(), i.component_lines.all),
    ];
    for c in &i.components {
        out.push((format!("frequency of {}", c.name), c.frequency as usize));
        out.push((format!("C_k of {}", c.name), c.lines));
    }
    out
}

fn module_rule(i: &ImplementationReport, component: &str) -> usize {
    i.components
        .iter()
        .find(|c| c.name == component)
        .unwrap()
        .module_lines
}

#[test]
fn the_base_figures_are_counted_by_hand() {
    let base = measured("base");
    // F: engine.rs Status 5 + Node 3 + run 8 = 16 (run is called by the task); the
    // controls: Sequence 3 + new 3 + shell 2 + tick 3 + shell 2 + tick_in_order 9 = 22,
    // Fallback 3 + new 3 + shell 2 + tick 3 + shell 2 = 13; topic.rs: Bus 5 + new 3 +
    // create_publisher 6 + messages 3 + register 5 + shell 2 = 24, Publisher 4 + publish 3
    // + shell 2 = 9. F = 16 + 22 + 13 + 24 + 9 = 84.
    assert_eq!(base.lines.framework, 84);
    // C_k: without Sequence's two instances (the calls of Sequence::new) nothing reaches
    // the type, its constructor and its tick (13 lines); the Fallback still reaches
    // tick_in_order. Fallback's likewise. Without both, tick_in_order goes too: 13 + 13 + 9.
    let c = |name: &str| base.components.iter().find(|c| c.name == name).unwrap();
    assert_eq!((c("Sequence").frequency, c("Sequence").lines), (2, 13));
    assert_eq!((c("Fallback").frequency, c("Fallback").lines), (1, 13));
    assert_eq!(base.component_lines.table1, 35);
    // Topic: the call of create_publisher brings it and register (6 + 5); the task names
    // the Publisher type and calls publish, which it reaches without the call.
    assert_eq!((c("Topic").frequency, c("Topic").lines), (1, 11));
    assert_eq!(base.component_lines.all, 46);
    // the module rule counts the modules: Sequence's holds the shared tick
    assert_eq!(module_rule(&base, "Sequence"), 22);
}

fn same_figures(variant: &str) {
    let (base, other) = (measured("base"), measured(variant));
    assert_eq!(figures(&base), figures(&other), "{variant}");
}

#[test]
fn moving_a_components_code_into_a_helper_module_changes_no_figure() {
    same_figures("helper_module");
    // the module rule loses the helper from Topic's C
    let (base, other) = (measured("base"), measured("helper_module"));
    assert_eq!(
        module_rule(&base, "Topic") - module_rule(&other, "Topic"),
        5
    );
}

#[test]
fn splitting_a_file_changes_no_figure() {
    same_figures("file_split");
}

#[test]
fn renaming_a_module_changes_no_figure() {
    same_figures("module_renamed");
}

#[test]
fn merging_two_modules_changes_no_figure() {
    same_figures("modules_merged");
    // the module rule, configured by the merged items, loses the shared tick
    let (base, other) = (measured("base"), measured("modules_merged"));
    assert_eq!(
        module_rule(&base, "Sequence") - module_rule(&other, "Sequence"),
        9
    );
}

#[test]
fn moving_the_shared_tick_into_in_order_changes_no_figure() {
    same_figures("in_order");
    // as classical_bt's move did, the module rule loses the tick from Sequence's C
    let (base, other) = (measured("base"), measured("in_order"));
    assert_eq!(
        module_rule(&base, "Sequence") - module_rule(&other, "Sequence"),
        9
    );
    assert_eq!(base.component_lines.table1, other.component_lines.table1);
}

#[test]
fn inlining_a_private_helper_removes_its_own_lines_only() {
    let (base, other) = (measured("base"), measured("helper_inlined"));
    // `register` was 5 lines (its signature, 3 of body, the closing brace) and its call one
    // line of create_publisher; inlined, the 3 body lines replace the call: F, Topic's C_k
    // and C (all) lose 5 + 1 - 3 = 3 lines. Nothing else moves.
    let mut expected = figures(&base);
    for (name, value) in &mut expected {
        if ["F", "C_k of Topic", "C (all)"].contains(&name.as_str()) {
            *value -= 3;
        }
    }
    assert_eq!(figures(&other), expected);
}
