//! The implementations' tree files checked against the node models their runs use, for
//! `harness reuse` and `harness check`: each behavior-tree implementation that the reuse
//! configuration lists tree files for is built as the runner builds it, a
//! `classical_bt::BuildWatch` takes the node models of the factory that built its tree, and
//! each of those files is built from disk by a factory with the same models (stubs in place
//! of the task's own nodes). An unknown node ID, a missing or unknown port, a literal its
//! port cannot take and a cyclic SubTree are reported with the file and line; so is a file
//! that cannot be read.

use std::cell::RefCell;
use std::process::ExitCode;
use std::rc::Rc;

use anyhow::{Context, anyhow};

use analysis::reuse::Config;
use classical_bt::{BuildWatch, Factory, ManualClock, NodeModel};
use sim::Sim;
use tasks::interface::{EventLog, Robot, TreeSetup};
use tasks::{Approach, TaskId};

/// The seed the implementations are built for: their factories do not depend on it.
const SEED: u64 = 0;

/// Every problem in the tree files of `config`'s implementations, one message each
/// (`file:line:column: what`); empty when all of them build with their runs' node models.
/// A variant's `[[task]]` (`t3-online`) is checked like a task's. Implementations of a
/// task or approach this binary does not run are not checked (they
/// have no run to take node models from). Fails when an implementation with tree files
/// cannot be built.
pub fn problems(config: &Config) -> anyhow::Result<Vec<String>> {
    let mut problems = Vec::new();
    for task_config in &config.tasks {
        for implementation in &task_config.implementations {
            if implementation.trees.is_empty() {
                continue;
            }
            // Only the tasks and approaches this binary runs have node models; another
            // workspace's implementations (the analyzer's fixtures) have none to check.
            let (Ok(task), Ok(approach)) = (
                task_config.id.parse::<TaskId>(),
                implementation.approach.get_ref().parse::<Approach>(),
            ) else {
                continue;
            };
            let factory = stub_factory(&models_of(task, approach)?);
            for file in &implementation.trees {
                let path = config.root.join(file);
                match std::fs::read_to_string(&path) {
                    Ok(text) => {
                        let name = file.display().to_string();
                        if let Err(error) = factory.build_from_xml(&text, &name) {
                            problems.push(error.to_string());
                        }
                    }
                    Err(error) => problems.push(format!("{}: {error}", path.display())),
                }
            }
        }
    }
    Ok(problems)
}

/// Prints `problems` on stderr; failure when there is one.
pub fn fail_on(problems: &[String]) -> ExitCode {
    if problems.is_empty() {
        return ExitCode::SUCCESS;
    }
    eprintln!(
        "{} tree file problem(s), with the node models the implementations run with:",
        problems.len()
    );
    for problem in problems {
        eprintln!("  {problem}");
    }
    ExitCode::FAILURE
}

/// The node models of the factory that built the tree of `task` under `approach` (the
/// last tree, if it built several), built as the runner builds it.
fn models_of(task: TaskId, approach: Approach) -> anyhow::Result<Vec<NodeModel>> {
    let what = || format!("building {task} under {approach} for its node models");
    let mut scenario = tasks::scenario(task.task(), SEED).with_context(what)?;
    let sim = Sim::new(scenario.world().clone(), scenario.config()).with_context(what)?;
    scenario.observe(&sim);
    let robot: Robot = Rc::new(RefCell::new(sim));
    let setup = TreeSetup::new(
        scenario.knowledge(),
        robot,
        EventLog::default(),
        ManualClock::new(),
    );
    let watch = BuildWatch::start();
    tasks::build_bt(task, approach, &setup)
        .map_err(|reason| anyhow!(reason))
        .with_context(what)?;
    watch
        .models()
        .pop()
        .ok_or_else(|| anyhow!("{task} under {approach} built no tree"))
}

/// A factory with the built-in nodes and a stub for every other node type of `models`.
fn stub_factory(models: &[NodeModel]) -> Factory {
    let mut factory = Factory::new();
    for model in models {
        if factory.model(&model.id).is_none() {
            factory.register_stub(model.clone());
        }
    }
    factory
}
