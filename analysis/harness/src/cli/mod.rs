//! Command-line interface: one module per subcommand group, dispatched from [`Command`].

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod bt;
mod eval;
mod pomdp;
mod reuse;
mod ros;
mod run;
mod sim;

/// Measures how much robot software a behavior-tree framework lets you reuse.
#[derive(Debug, Parser)]
#[command(name = "harness", version, arg_required_else_help = true)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommand groups of the harness.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Behavior-tree tools: reference traces, tick benchmark, DOT export.
    #[command(subcommand)]
    Bt(bt::BtCommand),
    /// Runs a sweep of seeds over tasks and approaches and tabulates the success rates.
    Eval(eval::EvalArgs),
    /// POMDP planners: offline solve of a .pomdp file, online-planner benchmarks.
    #[command(subcommand)]
    Pomdp(pomdp::PomdpCommand),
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

impl Command {
    /// Runs the subcommand; its exit code on success, an error to print otherwise.
    pub fn run(self) -> anyhow::Result<ExitCode> {
        match self {
            Command::Bt(command) => bt::run(command),
            Command::Eval(args) => eval::run(args),
            Command::Pomdp(command) => pomdp::run(command),
            Command::Reuse(args) => reuse::run(args),
            Command::Ros(command) => ros::run(command),
            Command::Run(args) => run::run(args),
            Command::Sim(command) => sim::run(command),
        }
    }
}
