//! `harness bench sweep`: the cost of the report's sweep, as episodes per CPU-second of each
//! task and variant (each episode's own thread CPU time, which a busy machine disturbs far less than
//! wall time) and the wall time of a whole report (`harness report` into a folder of its
//! own, so the committed `reports/` is left alone).

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::Context;
use clap::{Args, Subcommand};
use rayon::prelude::*;
use tasks::runner::{RunOptions, run as run_episode};
use tasks::{Approach, TaskId};

use super::eval::Seeds;
use super::report::{DEFAULT_SEEDS, ReportArgs};
use crate::report::episodes;

/// Benchmarks.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Episodes per CPU-second per task and variant, and the wall time of the report.
    Sweep(SweepArgs),
}

/// Arguments of `harness bench sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The seeds whose episodes (every approach) are timed per task and variant, a
    /// half-open range.
    #[arg(long, default_value_t = Seeds(0..5))]
    pub seeds: Seeds,
    /// Episodes run at once (default: the number of CPUs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Time only the episodes, not the report.
    #[arg(long)]
    pub no_report: bool,
    /// The seeds of the timed report (default: the committed report's).
    #[arg(long, default_value_t = Seeds(DEFAULT_SEEDS))]
    pub report_seeds: Seeds,
    /// Where the timed report is written (default: `target/harness/bench-report` in the
    /// workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs a benchmark.
pub fn run(command: BenchCommand) -> anyhow::Result<ExitCode> {
    match command {
        BenchCommand::Sweep(args) => sweep(args),
    }
}

/// The CPU time of the calling thread.
fn thread_cpu_time() -> anyhow::Result<Duration> {
    let t = nix::time::clock_gettime(nix::time::ClockId::CLOCK_THREAD_CPUTIME_ID)
        .context("reading the thread's CPU time")?;
    Ok(Duration::new(t.tv_sec() as u64, t.tv_nsec() as u32))
}

fn sweep(args: SweepArgs) -> anyhow::Result<ExitCode> {
    crate::sources::check_build_root()?;
    episodes::check_seeds(&args.seeds.0)?;
    let jobs = episodes::job_count(args.jobs)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("starting the worker threads")?;
    let mut all = Vec::new();
    for task in TaskId::all() {
        for approach in Approach::ALL {
            all.extend(args.seeds.0.clone().map(|seed| (task, approach, seed)));
        }
    }
    let times = pool.install(|| {
        all.par_iter()
            .map(|&(task, approach, seed)| {
                let started = thread_cpu_time()?;
                run_episode(task, approach, seed, &RunOptions::default()).with_context(|| {
                    let task = episodes::task_args(task);
                    format!("run {task} --approach {approach} --seed {seed}")
                })?;
                Ok((task, thread_cpu_time()?.saturating_sub(started)))
            })
            .collect::<anyhow::Result<Vec<(TaskId, Duration)>>>()
    })?;
    let mut total = (0, Duration::ZERO);
    for task in TaskId::all() {
        let mine: Vec<Duration> = times
            .iter()
            .filter(|(t, _)| *t == task)
            .map(|(_, d)| *d)
            .collect();
        let cpu: Duration = mine.iter().sum();
        total = (total.0 + mine.len(), total.1 + cpu);
        println!(
            "task={task} episodes={} cpu_seconds={:.2} cpu_seconds_per_episode={:.3} \
             episodes_per_cpu_second={:.2}",
            mine.len(),
            cpu.as_secs_f64(),
            cpu.as_secs_f64() / mine.len() as f64,
            mine.len() as f64 / cpu.as_secs_f64()
        );
    }
    println!(
        "all episodes={} cpu_seconds={:.2} episodes_per_cpu_second={:.2}",
        total.0,
        total.1.as_secs_f64(),
        total.0 as f64 / total.1.as_secs_f64()
    );
    if !args.no_report {
        let out = args
            .out
            .unwrap_or_else(|| PathBuf::from("target/harness/bench-report"));
        let started = Instant::now();
        super::report::run(ReportArgs {
            out: Some(out.clone()),
            seeds: args.report_seeds.clone(),
            jobs: args.jobs,
            records: Some(PathBuf::from("target/harness/bench-records.jsonl")),
            ..ReportArgs::default()
        })?;
        println!(
            "report seeds={}..{} episodes={} wall_seconds={:.1}",
            args.report_seeds.0.start,
            args.report_seeds.0.end,
            (args.report_seeds.0.end - args.report_seeds.0.start) as usize
                * TaskId::all().len()
                * Approach::ALL.len(),
            started.elapsed().as_secs_f64()
        );
    }
    Ok(ExitCode::SUCCESS)
}
