//! The blackboard's reuse frequency counts scopes, not calls (`tests/fixtures/scopes`):
//! three calls of a scope method reach the tree's one scope, and a SubTree opens another,
//! while the same calls as constructor methods are two instances; the marginal rule leaves
//! out the same calls for both.

use std::path::Path;

use analysis::reuse::analyze_file;

#[test]
fn scope_methods_count_the_scope_once_and_each_subtree_opens_one_more() {
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/scopes/reuse.toml");
    let report = analyze_file(&config).expect("the fixture config loads");
    let bt = report.implementation("t", "bt").unwrap();
    let component = |name: &str| {
        let c = bt.components.iter().find(|c| c.name == name).unwrap();
        (c.frequency, c.lines)
    };
    let (scopes, scope_lines) = component("Scopes");
    let (calls, call_lines) = component("Calls");
    // one scope for the three calls, one for the SubTree; three calls
    assert_eq!((scopes, calls), (2, 3));
    // without the three calls, Tree::scope (3 lines, its impl shell 2) and the Scope it
    // returns (1) are no longer reached
    assert_eq!((scope_lines, call_lines), (6, 6));
}
