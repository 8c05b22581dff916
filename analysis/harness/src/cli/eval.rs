//! `harness eval`: a sweep of seeds over tasks (and their variants) and approaches, run in parallel (each
//! episode is deterministic, so the number of jobs changes no result), with a progress bar
//! on standard error; then one table row per task and approach: episodes, successes, the
//! success rate with its Wilson 95% interval, the mean simulated time over all episodes,
//! collision events, episodes with a collision and the failing seeds. With `--json` the
//! last line is the same as a JSON array.
//!
//! A large sweep can be spread over machines: `eval --shard K/N --records FILE` runs every
//! N-th episode of the sweep from offset K and writes its per-episode records as JSON
//! lines; `eval merge FILE...` combines the shards' records into the same table and JSON
//! as one run of the whole sweep.

use std::ops::Range;
use std::path::PathBuf;
use std::process::ExitCode;
use std::str::FromStr;

use anyhow::bail;
use clap::{Args, Subcommand};
use tasks::{Approach, Task, TaskId};

use crate::output_file;
use crate::report::episodes::{self, Episode, Plan, Shard};
use crate::report::success;
use crate::sources::{self, Stamp};

/// A half-open range of seeds, `A..B`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Seeds(pub Range<u64>);

impl FromStr for Seeds {
    type Err = String;

    fn from_str(s: &str) -> Result<Seeds, String> {
        let (a, b) = s
            .split_once("..")
            .ok_or_else(|| format!("seed range {s:?} is not of the form A..B"))?;
        let parse = |v: &str| {
            v.trim()
                .parse::<u64>()
                .map_err(|e| format!("seed range {s:?}: {v:?} is not a seed ({e})"))
        };
        let (a, b) = (parse(a)?, parse(b)?);
        if a >= b {
            return Err(format!(
                "seed range {s:?} is empty (the range is half-open: {a}..{b} holds no seed)"
            ));
        }
        episodes::check_seeds(&(a..b)).map_err(|e| e.to_string())?;
        Ok(Seeds(a..b))
    }
}

impl std::fmt::Display for Seeds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}..{}", self.0.start, self.0.end)
    }
}

/// Arguments of `harness eval`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct EvalArgs {
    /// Merge the records of shards instead of running a sweep.
    #[command(subcommand)]
    pub merge: Option<EvalCommand>,
    /// Only this task (default: every implemented task and variant).
    #[arg(long)]
    pub task: Option<Task>,
    /// Only this variant of the task: `online` (t3) or `greedy` (t4).
    #[arg(long, requires = "task")]
    pub variant: Option<String>,
    /// Only this approach (default: all three).
    #[arg(long)]
    pub approach: Option<Approach>,
    /// The seeds, a half-open range: `0..50` is 50 seeds (at most 100000).
    #[arg(long, required = true)]
    pub seeds: Option<Seeds>,
    /// Episodes run at once (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run only every N-th episode of the sweep from offset K (K in 0..N).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Write the per-episode records here as JSON lines (for `eval merge`).
    #[arg(long, value_name = "FILE.jsonl")]
    pub records: Option<PathBuf>,
    /// Print the rows as a JSON array on the last line.
    #[arg(long)]
    pub json: bool,
}

/// The subcommand of `harness eval`.
#[derive(Debug, Subcommand)]
pub enum EvalCommand {
    /// Combines the records files of a sweep's shards into the table of the whole sweep.
    Merge(MergeArgs),
}

/// Arguments of `harness eval merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' records files (`eval --shard K/N --records FILE`).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print the rows as a JSON array on the last line.
    #[arg(long)]
    pub json: bool,
}

/// Runs the sweep, or merges shards.
pub fn run(args: EvalArgs) -> anyhow::Result<ExitCode> {
    if let Some(EvalCommand::Merge(merge)) = args.merge {
        let (plan, stamp, records) = episodes::merge_records(&merge.files)?;
        outln!(
            "{} episodes (seeds {}..{}) from {} file(s), commit {}, sources {}",
            records.len(),
            plan.seeds.start,
            plan.seeds.end,
            merge.files.len(),
            stamp.commit,
            stamp.sources
        )?;
        print_rows(&plan, &records, merge.json)?;
        return Ok(ExitCode::SUCCESS);
    }
    let Some(seeds) = args.seeds else {
        bail!("--seeds is required");
    };
    sources::check_build_root()?;
    if let Some(path) = &args.records {
        output_file::check_path("--records", path)?;
    }
    let tasks: Vec<TaskId> = match args.task {
        None => TaskId::all(),
        Some(task) => vec![TaskId::of(task, args.variant.as_deref())?],
    };
    let approaches: Vec<Approach> = args.approach.map_or(Approach::ALL.to_vec(), |a| vec![a]);
    let plan = Plan::new(&tasks, &approaches, seeds.0);
    let shard = args.shard.unwrap_or(Shard::ALL);
    let selected = shard.select(&plan.episodes()?);
    let started = std::time::Instant::now();
    let records = episodes::run_all(&selected, args.jobs)?;
    if let Some(path) = &args.records {
        let stamp = Stamp::current(&sources::build_root());
        episodes::write_records(path, &plan, shard, &stamp, &records)?;
    }
    let shard_note = if shard == Shard::ALL {
        String::new()
    } else {
        format!(", shard {}/{}", shard.index, shard.count)
    };
    outln!(
        "{} episodes (seeds {}..{}{shard_note}) in {:.1} s wall time",
        records.len(),
        plan.seeds.start,
        plan.seeds.end,
        started.elapsed().as_secs_f64()
    )?;
    print_rows(&plan, &records, args.json)?;
    Ok(ExitCode::SUCCESS)
}

/// Prints the table and, with `json`, the rows as a JSON array on the last line; rows with
/// no episode (possible in a shard) are left out.
fn print_rows(plan: &Plan, records: &[Episode], json: bool) -> anyhow::Result<()> {
    let rows: Vec<success::SuccessRow> = success::rows(plan, records)
        .into_iter()
        .filter(|r| r.episodes > 0)
        .collect();
    out!("{}", success::table(&rows))?;
    if json {
        outln!(
            "{}",
            serde_json::to_string(&rows).expect("the rows serialize")
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_ranges_are_half_open_and_never_empty() {
        assert_eq!("0..50".parse::<Seeds>(), Ok(Seeds(0..50)));
        assert!("5..5".parse::<Seeds>().unwrap_err().contains("empty"));
        assert!("9..3".parse::<Seeds>().is_err());
        assert!("7".parse::<Seeds>().unwrap_err().contains("A..B"));
        assert!("a..3".parse::<Seeds>().unwrap_err().contains("\"a\""));
        let err = "0..18446744073709551615".parse::<Seeds>().unwrap_err();
        assert!(err.contains("at most 100000"), "{err}");
    }
}
