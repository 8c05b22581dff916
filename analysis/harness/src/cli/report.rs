//! `harness report` (and `harness` with no arguments): regenerates `reports/` from the
//! sweep and the reuse analysis (see [`crate::report`]), then compares the reuse figures
//! with the baseline; only `--update-baseline` rewrites it.
//!
//! Everything that can fail before the sweep is checked before it: the analysis of
//! `reuse.toml`, the framework changes file, the output folder and the baseline. The
//! sweep's records are written as soon as it ends, so a failure after it loses nothing:
//! `report --from-records FILE...` makes the report from them (or from the records of
//! `eval --shard K/N` runs) without running the episodes again.
//!
//! The folder is written whole or not at all, and one report at a time
//! ([`crate::report::output`]). Without `--out` the report goes to the committed
//! `reports/`, so only over [`DEFAULT_SEEDS`]; a report over other seeds needs `--out`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use clap::Args;

use super::eval::Seeds;
use crate::output_file;
use crate::report::episodes::{self, Shard};
use crate::report::output::ReportDir;
use crate::report::{self, baseline::Baseline};
use crate::sources::{self, Stamp};

/// Where the sweep's records are kept, relative to the workspace root.
const RECORDS: &str = "target/harness/report-records.jsonl";

/// The seeds of the committed report (`cargo run --release`); a report over other seeds
/// must name its own `--out`, so it never replaces the committed one.
pub const DEFAULT_SEEDS: std::ops::Range<u64> = 0..50;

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
    #[arg(long, default_value_t = Seeds(DEFAULT_SEEDS))]
    pub seeds: Seeds,
    /// Episodes run at once (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Where the sweep's episode records are written as soon as the sweep ends, before
    /// the report (default: `target/harness/report-records.jsonl` in the workspace root),
    /// so that a failure after the sweep loses none of it.
    #[arg(long, value_name = "FILE")]
    pub records: Option<PathBuf>,
    /// Make the report from these records files (a report's `--records`, or the shards of
    /// `eval --shard K/N --records`) instead of running the sweep.
    #[arg(long, value_name = "FILE", num_args = 1.., conflicts_with_all = ["seeds", "jobs", "records"])]
    pub from_records: Vec<PathBuf>,
    /// Rewrite the baseline (`baseline.json` in the report's folder) with these figures.
    #[arg(long)]
    pub update_baseline: bool,
}

impl Default for ReportArgs {
    fn default() -> Self {
        ReportArgs {
            config: PathBuf::from("reuse.toml"),
            out: None,
            seeds: Seeds(DEFAULT_SEEDS),
            jobs: None,
            records: None,
            from_records: Vec::new(),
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
    let committed = args.out.is_none();
    let out = args.out.unwrap_or_else(|| root.join("reports"));
    let refuse_other_seeds = |seeds: &std::ops::Range<u64>| {
        anyhow::ensure!(
            !committed || *seeds == DEFAULT_SEEDS,
            "a report over seeds {}..{} would replace the committed report over {}..{} in {}: \
             pass --out DIR",
            seeds.start,
            seeds.end,
            DEFAULT_SEEDS.start,
            DEFAULT_SEEDS.end,
            out.display()
        );
        Ok(())
    };
    sources::check(&root)?;
    if args.from_records.is_empty() {
        refuse_other_seeds(&args.seeds.0)?;
    }
    anyhow::ensure!(
        !out.exists() || out.is_dir(),
        "--out {} is not a folder",
        out.display()
    );
    let baseline_path = out.join("baseline.json");
    let baseline = if !args.update_baseline && baseline_path.exists() {
        Some(Baseline::load(&baseline_path)?)
    } else {
        None
    };
    let inputs = report::Inputs::load(&args.config)?;
    let dir = ReportDir::lock(&out)?;
    let stamp = Stamp::current(&root);
    let (plan, episodes, kept) = if args.from_records.is_empty() {
        let records = match args.records {
            Some(path) => path,
            None => {
                let path = root.join(RECORDS);
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)
                        .with_context(|| format!("cannot create {}", parent.display()))?;
                }
                path
            }
        };
        output_file::check_path("--records", &records)?;
        let plan = report::plan(args.seeds.0);
        let episodes = report::sweep(&plan, args.jobs)?;
        episodes::write_records(&records, &plan, Shard::ALL, &stamp, &episodes)?;
        (plan, episodes, Some(records))
    } else {
        let (plan, made_by, episodes) = episodes::merge_records(&args.from_records)?;
        refuse_other_seeds(&plan.seeds)?;
        anyhow::ensure!(
            made_by.sources == stamp.sources,
            "the records were made by a build of other sources (digest {}, commit {}) than this \
             binary's ({}); a report describes the sources it runs",
            made_by.sources,
            made_by.commit,
            stamp.sources
        );
        let whole = report::plan(plan.seeds.clone());
        anyhow::ensure!(
            plan.tasks == whole.tasks && plan.approaches == whole.approaches,
            "the records are of a sweep over tasks {:?} and approaches {:?}; the report needs \
             every task ({:?}) and every approach ({:?})",
            plan.tasks,
            plan.approaches,
            whole.tasks,
            whole.approaches
        );
        (plan, episodes, None)
    };
    let results = report::Results::new(plan, episodes, inputs);
    let after_sweep = |err: anyhow::Error| match &kept {
        Some(records) => err.context(format!(
            "the sweep's episodes are kept in {0}: `harness report --from-records {0}` \
             finishes the report without running them again",
            records.display()
        )),
        None => err,
    };
    report::write(&results, dir.staging()).map_err(after_sweep)?;
    let current = Baseline::of(&results.figures);
    if args.update_baseline {
        let path = dir.staging().join("baseline.json");
        std::fs::write(&path, current.to_json())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    dir.commit().map_err(after_sweep)?;
    if args.update_baseline {
        eprintln!("baseline rewritten: {}", baseline_path.display());
    } else if let Some(expected) = baseline {
        let changes = report::baseline::compare(&expected, &current);
        if changes.is_empty() {
            eprintln!("reuse figures match {}", baseline_path.display());
        } else {
            eprintln!(
                "the reuse figures differ from {} (`harness check` fails; `harness report --update-baseline` accepts them):",
                baseline_path.display()
            );
            for change in changes {
                eprintln!("  {change}");
            }
        }
    } else {
        eprintln!(
            "no baseline in {}: the reuse figures were not compared (`harness check --baseline FILE` compares them)",
            out.display()
        );
    }
    eprintln!(
        "report written to {} in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}
