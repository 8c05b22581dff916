//! Command-line interface: one module per subcommand group, dispatched from [`Command`];
//! with no subcommand the harness regenerates the report (`harness report`).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod bench;
mod bt;
mod check;
mod eval;
mod pomdp;
mod report;
mod reuse;
mod ros;
mod run;
mod sim;

/// Measures how much robot software a behavior-tree framework lets you reuse. With no
/// subcommand it regenerates the report (`harness report` with its defaults).
#[derive(Debug, Parser)]
#[command(name = "harness", version)]
pub struct Cli {
    /// What to do (default: `report`).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommand groups of the harness.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Benchmarks: the sweep's episodes per CPU-second per task and the report's wall time.
    #[command(subcommand)]
    Bench(bench::BenchCommand),
    /// Behavior-tree tools: reference traces, tick benchmark, DOT export.
    #[command(subcommand)]
    Bt(bt::BtCommand),
    /// Recomputes the reuse figures and fails if they moved from reports/baseline.json.
    Check(check::CheckArgs),
    /// Runs a sweep of seeds over tasks and approaches and tabulates the success rates.
    Eval(eval::EvalArgs),
    /// POMDP planners: offline solve of a .pomdp file, online-planner benchmarks.
    #[command(subcommand)]
    Pomdp(pomdp::PomdpCommand),
    /// Regenerates reports/: the sweep, the reuse analysis, REPORT.md and its data (the
    /// default command).
    Report(report::ReportArgs),
    /// Reuse analysis of the task implementations (reads sources only).
    Reuse(reuse::ReuseArgs),
    /// ROS 2-style tools: the bridge-and-wander demo over either transport.
    #[command(subcommand)]
    Ros(ros::RosCommand),
    /// Runs one episode of a task with one approach.
    Run(run::RunArgs),
    /// The simulated robot: draw a world, benchmark, record an episode, model parameters.
    #[command(subcommand)]
    Sim(sim::SimCommand),
}

impl Cli {
    /// The subcommand given, or the report with its defaults.
    pub fn command(self) -> Command {
        self.command
            .unwrap_or_else(|| Command::Report(report::ReportArgs::default()))
    }
}

impl Command {
    /// Runs the subcommand; its exit code on success, an error to print otherwise.
    pub fn run(self) -> anyhow::Result<ExitCode> {
        match self {
            Command::Bench(command) => bench::run(command),
            Command::Bt(command) => bt::run(command),
            Command::Check(args) => check::run(args),
            Command::Eval(args) => eval::run(args),
            Command::Pomdp(command) => pomdp::run(command),
            Command::Report(args) => report::run(args),
            Command::Reuse(args) => reuse::run(args),
            Command::Ros(command) => ros::run(command),
            Command::Run(args) => run::run(args),
            Command::Sim(command) => sim::run(command),
        }
    }
}
