//! `harness eval`: a sweep of seeds over tasks and approaches, run in parallel (each
//! episode is deterministic, so the number of jobs changes no result), with a progress bar
//! on standard error; then one table row per task and approach: episodes, successes, the
//! success rate with its Wilson 95% interval, the mean simulated time over all episodes,
//! collision events, episodes with a collision and the failing seeds. With `--json` the
//! last line is the same as a JSON array.

use std::ops::Range;
use std::process::ExitCode;
use std::str::FromStr;

use anyhow::{Context, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::{Value, json};
use tasks::runner::{RunOptions, RunResult, run as run_episode};
use tasks::{Approach, Task};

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
        Ok(Seeds(a..b))
    }
}

/// Arguments of `harness eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// Only this task (default: every implemented task).
    #[arg(long)]
    pub task: Option<Task>,
    /// Only this approach (default: all three).
    #[arg(long)]
    pub approach: Option<Approach>,
    /// The seeds, a half-open range: `0..50` is 50 seeds.
    #[arg(long)]
    pub seeds: Seeds,
    /// Episodes run at once (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Print the rows as a JSON array on the last line.
    #[arg(long)]
    pub json: bool,
}

/// The Wilson score interval of `successes` in `n` trials at 95% confidence.
fn wilson(successes: usize, n: usize) -> (f64, f64) {
    const Z: f64 = 1.959_963_984_540_054;
    let n = n as f64;
    let p = successes as f64 / n;
    let z2 = Z * Z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = Z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / (1.0 + z2 / n);
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// One row of the table: a task and approach over the seeds.
fn row(task: Task, approach: Approach, results: &[&RunResult]) -> Value {
    let n = results.len();
    let successes = results.iter().filter(|r| r.success).count();
    let (ci_low, ci_high) = wilson(successes, n);
    let failed: Vec<u64> = results
        .iter()
        .filter(|r| !r.success)
        .map(|r| r.seed)
        .collect();
    json!({
        "task": task.to_string(),
        "approach": approach.to_string(),
        "episodes": n,
        "successes": successes,
        "success_rate": successes as f64 / n as f64,
        "ci_low": ci_low,
        "ci_high": ci_high,
        "mean_sim_time": results.iter().map(|r| r.sim_time).sum::<f64>() / n as f64,
        "collisions": results.iter().map(|r| u64::from(r.collisions)).sum::<u64>(),
        "episodes_with_collision": results.iter().filter(|r| r.collisions > 0).count(),
        "failed_seeds": failed,
    })
}

/// Runs the sweep.
pub fn run(args: EvalArgs) -> anyhow::Result<ExitCode> {
    let tasks: Vec<Task> = match args.task {
        Some(task) if !task.is_implemented() => bail!("task {task} is not implemented yet"),
        Some(task) => vec![task],
        None => Task::ALL
            .into_iter()
            .filter(|t| t.is_implemented())
            .collect(),
    };
    let approaches: Vec<Approach> = args.approach.map_or(Approach::ALL.to_vec(), |a| vec![a]);
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1");
    }
    let episodes: Vec<(Task, Approach, u64)> = tasks
        .iter()
        .flat_map(|&t| approaches.iter().map(move |&a| (t, a)))
        .flat_map(|(t, a)| args.seeds.0.clone().map(move |s| (t, a, s)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let bar = ProgressBar::new(episodes.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} episodes, {elapsed} ({eta} left)")
            .context("progress bar template")?,
    );
    let started = std::time::Instant::now();
    let results: Vec<RunResult> = pool.install(|| {
        episodes
            .par_iter()
            .map(|&(task, approach, seed)| {
                let result = run_episode(task, approach, seed, &RunOptions::default())
                    .with_context(|| {
                        format!("run --task {task} --approach {approach} --seed {seed}")
                    });
                bar.inc(1);
                result
            })
            .collect::<anyhow::Result<_>>()
    })?;
    bar.finish_and_clear();
    let rows: Vec<Value> = tasks
        .iter()
        .flat_map(|&t| approaches.iter().map(move |&a| (t, a)))
        .map(|(t, a)| {
            let mine: Vec<&RunResult> = results
                .iter()
                .filter(|r| r.task == t && r.approach == a)
                .collect();
            row(t, a, &mine)
        })
        .collect();
    println!(
        "{} episodes (seeds {}..{}) in {:.1} s wall time",
        results.len(),
        args.seeds.0.start,
        args.seeds.0.end,
        started.elapsed().as_secs_f64()
    );
    println!(
        "{:<5} {:<14} {:>8} {:>9} {:>7} {:>15} {:>10} {:>10} {:>10}  failed seeds",
        "task",
        "approach",
        "episodes",
        "successes",
        "rate",
        "95% CI",
        "mean time",
        "collisions",
        "with coll."
    );
    for r in &rows {
        let number = |key: &str| r[key].as_f64().unwrap_or_default();
        let seeds: Vec<String> = r["failed_seeds"]
            .as_array()
            .map(|s| s.iter().map(Value::to_string).collect())
            .unwrap_or_default();
        println!(
            "{:<5} {:<14} {:>8} {:>9} {:>6.1}% {:>15} {:>9.1}s {:>10} {:>10}  {}",
            r["task"].as_str().unwrap_or_default(),
            r["approach"].as_str().unwrap_or_default(),
            number("episodes"),
            number("successes"),
            number("success_rate") * 100.0,
            format!(
                "[{:.1}, {:.1}]%",
                number("ci_low") * 100.0,
                number("ci_high") * 100.0
            ),
            number("mean_sim_time"),
            number("collisions"),
            number("episodes_with_collision"),
            seeds.join(" ")
        );
    }
    if args.json {
        println!("{}", Value::Array(rows));
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_the_textbook_values() {
        // 50 of 50: [92.9%, 100%]; 48 of 50: [86.5%, 98.9%] (Wilson 1927, z = 1.96).
        let (lo, hi) = wilson(50, 50);
        assert!(
            (lo - 0.9286).abs() < 5e-4 && (hi - 1.0).abs() < 1e-9,
            "{lo} {hi}"
        );
        let (lo, hi) = wilson(48, 50);
        assert!(
            (lo - 0.8654).abs() < 5e-4 && (hi - 0.9890).abs() < 5e-4,
            "{lo} {hi}"
        );
    }

    #[test]
    fn seed_ranges_are_half_open_and_never_empty() {
        assert_eq!("0..50".parse::<Seeds>(), Ok(Seeds(0..50)));
        assert!("5..5".parse::<Seeds>().unwrap_err().contains("empty"));
        assert!("9..3".parse::<Seeds>().is_err());
        assert!("7".parse::<Seeds>().unwrap_err().contains("A..B"));
        assert!("a..3".parse::<Seeds>().unwrap_err().contains("\"a\""));
    }
}
