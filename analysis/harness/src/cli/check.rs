//! `harness check`: recomputes the reuse figures and compares them with the baseline
//! (`reports/baseline.json`); fails, naming each figure, when a ratio moves by more than
//! 0.005, a count (G, G + D, I, C_k) or a reuse frequency changes, a change's cost changes
//! (naming the change, the approach and the figure), the ordering of approaches changes on a
//! task, or a task, approach, rule, component or change is on one side only; and fails, naming file and line,
//! when a tree file of an implementation does not build with its run's node models
//! (`crate::tree_models`). It never writes the baseline.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;

use crate::report::baseline::{self, Baseline};

/// Arguments of `harness check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The reuse analyzer's configuration.
    #[arg(long, default_value = "reuse.toml")]
    pub config: PathBuf,
    /// The baseline (default: `reports/baseline.json` in the configuration's folder).
    #[arg(long)]
    pub baseline: Option<PathBuf>,
}

/// Runs the check.
pub fn run(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let path = args.baseline.unwrap_or_else(|| {
        args.config
            .parent()
            .map(PathBuf::from)
            .unwrap_or_default()
            .join("reports/baseline.json")
    });
    let root = args.config.parent().map(PathBuf::from).unwrap_or_default();
    crate::sources::check_if_built_here(&root)?;
    let expected = Baseline::load(&path)?;
    let config = analysis::reuse::Config::load(&args.config)
        .with_context(|| format!("reuse analysis of {}", args.config.display()))?;
    let (figures, problems) = std::thread::scope(|scope| {
        let trees = scope.spawn(|| crate::tree_models::problems(&config));
        let figures = crate::report::reuse_figures(&args.config);
        (
            figures,
            trees.join().expect("the tree check does not panic"),
        )
    });
    let current = Baseline::of(&figures?);
    let problems = problems?;
    if !problems.is_empty() {
        return Ok(crate::tree_models::fail_on(&problems));
    }
    let changes = baseline::compare(&expected, &current);
    if changes.is_empty() {
        outln!(
            "reuse figures match {} ({} task(s))",
            path.display(),
            current.tasks.len()
        )?;
        return Ok(ExitCode::SUCCESS);
    }
    eprintln!(
        "{} change(s) from {} (rerun `harness report --update-baseline` if they are intended):",
        changes.len(),
        path.display()
    );
    for change in &changes {
        eprintln!("  {change}");
    }
    Ok(ExitCode::FAILURE)
}
