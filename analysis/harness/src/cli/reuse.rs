//! `harness reuse`: runs the reuse analyzer on a configuration and prints its tables, or the
//! JSON document (schema in `docs/reuse-config.md`).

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

/// Runs the analysis.
pub fn run(args: ReuseArgs) -> anyhow::Result<ExitCode> {
    let report = reuse::analyze_file(&args.config)
        .with_context(|| format!("reuse analysis of {}", args.config.display()))?;
    if args.json {
        println!("{}", report.to_json());
    } else {
        print!("{}", reuse::render::text(&report));
    }
    Ok(ExitCode::SUCCESS)
}
