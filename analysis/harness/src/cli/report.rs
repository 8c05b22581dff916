//! `harness report` (and `harness` with no arguments): regenerates `reports/` from the
//! sweep and the reuse analysis (see [`crate::report`]), then compares the reuse figures
//! with the baseline; only `--update-baseline` rewrites it.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use clap::Args;

use super::eval::Seeds;
use crate::report::{self, Options, baseline::Baseline};

/// Arguments of `harness report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The reuse analyzer's configuration; its folder is the workspace root.
    #[arg(long, default_value = "reuse.toml")]
    pub config: PathBuf,
    /// The report's folder (default: `reports` in the workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The seeds of the sweep, a half-open range.
    #[arg(long, default_value = "0..20")]
    pub seeds: Seeds,
    /// Episodes run at once (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Rewrite the baseline (`baseline.json` in the report's folder) with these figures.
    #[arg(long)]
    pub update_baseline: bool,
}

impl Default for ReportArgs {
    fn default() -> Self {
        ReportArgs {
            config: PathBuf::from("reuse.toml"),
            out: None,
            seeds: Seeds(0..20),
            jobs: None,
            update_baseline: false,
        }
    }
}

/// Regenerates the report.
pub fn run(args: ReportArgs) -> anyhow::Result<ExitCode> {
    let started = Instant::now();
    anyhow::ensure!(
        args.config.is_file(),
        "{} not found: run the harness from the workspace root or pass --config",
        args.config.display()
    );
    let root = args.config.parent().map(PathBuf::from).unwrap_or_default();
    let out = args.out.unwrap_or_else(|| root.join("reports"));
    let options = Options {
        config: args.config,
        seeds: args.seeds.0,
        jobs: args.jobs,
    };
    let results = report::compute(&options)?;
    report::write(&results, &out)?;
    let current = Baseline::of(&results.figures);
    let path = out.join("baseline.json");
    if args.update_baseline {
        std::fs::write(&path, current.to_json())
            .with_context(|| format!("cannot write {}", path.display()))?;
        eprintln!("baseline rewritten: {}", path.display());
    } else if path.exists() {
        let changes = report::baseline::compare(&Baseline::load(&path)?, &current);
        if changes.is_empty() {
            eprintln!("reuse figures match {}", path.display());
        } else {
            eprintln!(
                "the reuse figures differ from {} (`harness check` fails; `harness report --update-baseline` accepts them):",
                path.display()
            );
            for change in changes {
                eprintln!("  {change}");
            }
        }
    }
    eprintln!(
        "report written to {} in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}
