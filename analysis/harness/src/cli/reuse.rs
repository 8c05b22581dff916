//! `harness reuse`: runs the reuse analyzer on a configuration and prints its tables (the
//! configured changes' costs among them), or the JSON document (schema in
//! `docs/reuse-config.md`); fails, after printing them, when a tree
//! file of an implementation does not build with its run's node models
//! (`crate::tree_models`).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;

use analysis::reuse;

/// Options of `harness reuse`.
#[derive(Debug, Args)]
pub struct ReuseArgs {
    /// The configuration file.
    #[arg(long, default_value = "reuse.toml")]
    pub config: PathBuf,
    /// Print one JSON document instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Runs the analysis, and the check of the tree files beside it.
pub fn run(args: ReuseArgs) -> anyhow::Result<ExitCode> {
    let config = reuse::Config::load(&args.config)
        .with_context(|| format!("reuse analysis of {}", args.config.display()))?;
    let (report, problems) = std::thread::scope(|scope| {
        let trees = scope.spawn(|| crate::tree_models::problems(&config));
        let report = reuse::analyze(&config);
        (report, trees.join().expect("the tree check does not panic"))
    });
    if args.json {
        outln!("{}", report.to_json())?;
    } else {
        out!("{}", reuse::render::text(&report))?;
    }
    Ok(crate::tree_models::fail_on(&problems?))
}
