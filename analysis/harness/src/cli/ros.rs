//! `harness ros ...`: the topic-service framework's demo (the ROS bridge plus a wander
//! node on the simulated robot).

use std::process::ExitCode;

use ::sim::bridge::demo::{self, DemoConfig};
use anyhow::Context;
use clap::{Args, Subcommand, ValueEnum};
use topic_service::{DdsOptions, Transport};

/// ROS 2-style tools.
#[derive(Debug, Subcommand)]
pub enum RosCommand {
    /// Runs the ROS bridge and a wander node for some simulated seconds and prints the
    /// message count of every topic. Over DDS it runs in real time on loopback, so an
    /// outside ROS 2 peer on the same domain can subscribe to `/scan` meanwhile.
    Demo(DemoArgs),
}

/// Which transport the demo uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TransportArg {
    /// Deterministic in-process delivery, as fast as possible.
    Inproc,
    /// ROS 2 over DDS, loopback only, paced at real time.
    Dds,
}

/// Arguments of `ros demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// The transport.
    #[arg(long, value_enum, default_value_t = TransportArg::Inproc)]
    pub transport: TransportArg,
    /// The DDS domain id (0-232), for `--transport dds`.
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u16).range(0..=232))]
    pub domain: u16,
    /// Simulated seconds to run.
    #[arg(long, default_value_t = 10.0)]
    pub seconds: f64,
    /// The built-in world.
    #[arg(long, default_value = "t1")]
    pub world: String,
    /// The episode seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// Runs a `ros` subcommand.
pub fn run(command: RosCommand) -> anyhow::Result<ExitCode> {
    match command {
        RosCommand::Demo(args) => run_demo(&args),
    }
}

fn run_demo(args: &DemoArgs) -> anyhow::Result<ExitCode> {
    let transport = match args.transport {
        TransportArg::Inproc => Transport::InProcess,
        TransportArg::Dds => Transport::Dds(DdsOptions::loopback(args.domain)),
    };
    let config = DemoConfig {
        transport,
        seconds: args.seconds,
        world: args.world.clone(),
        seed: args.seed,
    };
    let report = demo::run(&config)
        .with_context(|| format!("ros demo in world {} ({:?})", args.world, args.transport))?;
    outln!(
        "ros demo: {:.1} s simulated in {:.2} s wall time, transport {:?}{}",
        report.sim_seconds,
        report.wall_seconds,
        args.transport,
        if args.transport == TransportArg::Dds {
            format!(" (domain {})", args.domain)
        } else {
            String::new()
        }
    )?;
    outln!("{:<22} {:>8}", "topic", "messages")?;
    for (topic, count) in &report.published {
        outln!("{topic:<22} {count:>8}")?;
    }
    outln!(
        "wander node: {} scans received, {} commands sent; bridge applied {}; robot travelled {:.2} m",
        report.wander.scans,
        report.wander.commands,
        report.commands_applied,
        report.distance
    )?;
    Ok(ExitCode::SUCCESS)
}
