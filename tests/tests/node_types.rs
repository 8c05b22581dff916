//! The reuse analysis against run time: for every task
//! and both behavior-tree approaches, the framework node types the analyzer counts as
//! instantiated from the source (`node_types` of the implementation's report, under the
//! workspace's `reuse.toml`) are exactly the framework types of the nodes in the trees the
//! implementation builds when it runs (`classical_bt::BuildWatch`, `Tree::rust_types`).
//! A node type counted but never built inflates F; one built but not counted deflates it.
//! The topic-service approach has no trees, and `topic_service` lists no node's entities,
//! so its components are not cross-checked here. A node with pre/post-condition attributes
//! is built inside `classical_bt`'s condition wrapper, which `Tree::rust_types` lists in
//! its place: no implementation uses such attributes yet, and one that does will show its
//! wrapped node's type as counted but not built here unless it is also built unwrapped.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use analysis::reuse::{Config, Report, analyze};
use classical_bt::BuildWatch;
use tasks::runner::{RunOptions, run};
use tasks::{Approach, Task};

/// Any seed builds the same tree.
const SEED: u64 = 1;

fn config_file() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests crate is inside the workspace")
        .join("reuse.toml")
}

/// A type name without its generic arguments: the path the analyzer reports.
fn without_arguments(type_name: &str) -> &str {
    type_name.split('<').next().unwrap_or(type_name)
}

/// The framework types of the nodes of every tree the implementation builds in one
/// episode.
fn built_node_types(task: Task, approach: Approach, frameworks: &[&str]) -> BTreeSet<String> {
    let watch = BuildWatch::start();
    let result = run(task, approach, SEED, &RunOptions::default());
    result.unwrap_or_else(|e| panic!("{task} under {approach} does not run: {e}"));
    let trees = watch.trees();
    assert!(!trees.is_empty(), "{task} under {approach} built no tree");
    trees
        .iter()
        .flatten()
        .map(|t| without_arguments(t))
        .filter(|t| frameworks.iter().any(|f| t.starts_with(&format!("{f}::"))))
        .map(str::to_owned)
        .collect()
}

fn counted_node_types(report: &Report, task: Task, approach: Approach) -> BTreeSet<String> {
    let implementation = report
        .implementation(&task.to_string(), &approach.to_string())
        .unwrap_or_else(|| panic!("reuse.toml does not measure {task} under {approach}"));
    implementation.node_types.iter().cloned().collect()
}

#[test]
fn the_node_types_counted_from_the_source_are_those_the_trees_are_built_of() {
    let config = Config::load(&config_file()).expect("the workspace's reuse.toml loads");
    let report = analyze(&config);
    let tasks = Task::ALL;
    let mut mismatches = Vec::new();
    for task in tasks {
        for approach in [Approach::ClassicalBt, Approach::StructuralBt] {
            let frameworks: Vec<&str> = config
                .approach(&approach.to_string())
                .unwrap_or_else(|| panic!("reuse.toml has no approach {approach}"))
                .frameworks
                .iter()
                .map(|f| f.get_ref().as_str())
                .collect();
            let built = built_node_types(task, approach, &frameworks);
            assert!(
                !built.is_empty(),
                "{task} under {approach}: no framework node"
            );
            let counted = counted_node_types(&report, task, approach);
            if built != counted {
                mismatches.push(format!(
                    "{task} under {approach}:\n  counted, never built: {:?}\n  built, not counted: {:?}",
                    counted.difference(&built).collect::<Vec<_>>(),
                    built.difference(&counted).collect::<Vec<_>>(),
                ));
            }
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

#[test]
fn type_names_lose_their_generic_arguments_only() {
    assert_eq!(
        without_arguments("structural_bt::structures::plan_act_sense::PlanActSense<a::B<c::D>>"),
        "structural_bt::structures::plan_act_sense::PlanActSense"
    );
    assert_eq!(
        without_arguments("classical_bt::decorators::repeat::Repeat"),
        "classical_bt::decorators::repeat::Repeat"
    );
}
