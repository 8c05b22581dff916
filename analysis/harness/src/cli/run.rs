//! `harness run`: one episode of a task (or of a variant of one, `--variant`) with one
//! approach; prints a summary line, then the
//! result as one JSON object on the last line (a failed episode is a result, not an error:
//! the exit code is non-zero only when the episode could not be run). `--record` writes the MCAP recording and
//! `--plot` the episode's plot, and for task 3 `--policy-graph` its contingent plan in DOT;
//! each file appears complete or not at all.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, bail};
use clap::Args;
use tasks::runner::{RunOptions, run as run_episode};
use tasks::{Approach, Task, TaskId};
use topic_service::{DdsOptions, Transport};

use super::ros::TransportArg;
use crate::output_file::{OutputFile, distinct};

/// Arguments of `harness run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The task: t1, t2, t3, t4 or t5.
    #[arg(long)]
    pub task: Task,
    /// A variant of the task: `online` (t3) or `greedy` (t4).
    #[arg(long)]
    pub variant: Option<String>,
    /// The approach: topic-service, classical-bt or structural-bt.
    #[arg(long)]
    pub approach: Approach,
    /// The episode's seed.
    #[arg(long)]
    pub seed: u64,
    /// The topic-service approach's transport (`dds` runs paced at real time on loopback).
    #[arg(long, value_enum, default_value_t = TransportArg::Inproc)]
    pub transport: TransportArg,
    /// The DDS domain id (0-232), for `--transport dds`.
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u16).range(0..=232))]
    pub domain: u16,
    /// Write the episode's MCAP recording here.
    #[arg(long, value_name = "FILE.mcap")]
    pub record: Option<PathBuf>,
    /// Draw the episode (map, path, targets) here, PNG or SVG by the extension.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Task 3 only: write the policy graph its implementations execute here, in DOT.
    #[arg(long, value_name = "FILE.dot")]
    pub policy_graph: Option<PathBuf>,
}

/// Runs one episode.
pub fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let transport = match args.transport {
        TransportArg::Inproc => Transport::InProcess,
        TransportArg::Dds => Transport::Dds(DdsOptions::loopback(args.domain)),
    };
    if let Some(plot) = &args.plot
        && !matches!(
            plot.extension().and_then(|e| e.to_str()),
            Some("png" | "svg")
        )
    {
        bail!("the plot {} must end in .png or .svg", plot.display());
    }
    let id = TaskId::of(args.task, args.variant.as_deref())?;
    if args.policy_graph.is_some() && id != TaskId::Task(Task::T3) {
        bail!("--policy-graph is for task t3 (the offline plan), not {id}");
    }
    crate::sources::check_build_root()?;
    distinct(&[
        ("--record", args.record.as_deref()),
        ("--plot", args.plot.as_deref()),
        ("--policy-graph", args.policy_graph.as_deref()),
    ])?;
    let policy_graph = args
        .policy_graph
        .as_deref()
        .map(OutputFile::new)
        .transpose()?;
    let record = args.record.as_deref().map(OutputFile::new).transpose()?;
    let plot = args.plot.as_deref().map(OutputFile::new).transpose()?;
    let options = RunOptions {
        transport,
        record: record.is_some(),
        trace: plot.is_some(),
        ..RunOptions::default()
    };
    let result = run_episode(id, args.approach, args.seed, &options).with_context(|| {
        format!(
            "run {} --approach {} --seed {}",
            crate::report::episodes::task_args(id),
            args.approach,
            args.seed
        )
    })?;
    if let (Some(output), Some(bytes)) = (record, &result.recording) {
        output.write(bytes)?;
    }
    if let (Some(output), Some(trace)) = (plot, &result.trace) {
        let title = format!(
            "{} {} seed {}: {}",
            result.id(),
            result.approach,
            result.seed,
            if result.success { "success" } else { "failure" }
        );
        sim::plot::plot(&result.world, Some(trace), &title, output.partial())?;
        output.commit()?;
    }
    if let Some(output) = policy_graph {
        let knowledge = tasks::scenario(args.task, args.seed)?.knowledge();
        let plan = tasks::t3_exploration::domain::ContingentPlan::solve(
            &knowledge.map,
            &knowledge.params.camera,
        )?;
        output.write(plan.graph.to_dot().as_bytes())?;
    }
    outln!(
        "{} {} seed {}: {} after {:.1} s simulated, {} collision(s)",
        result.id(),
        result.approach,
        result.seed,
        match &result.reason {
            None => "success".to_owned(),
            Some(reason) => format!("failure ({reason})"),
        },
        result.sim_time,
        result.collisions
    )?;
    outln!("{}", result.to_json())?;
    Ok(ExitCode::SUCCESS)
}
