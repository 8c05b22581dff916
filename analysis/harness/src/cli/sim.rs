//! `harness sim ...`: the simulated robot's tools: draw a world, benchmark the real-time
//! factor, record a demo episode, print the exported model parameters.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::{Args, Subcommand};

use crate::output_file::{OutputFile, distinct};
use sim::bench::{self, command_pattern};
use sim::{ModelParams, Recorder, RobotInterface, Sim, SimConfig, Trace, World};

/// Simulator tools.
#[derive(Debug, Subcommand)]
pub enum SimCommand {
    /// Draws a world (walls, areas, objects, obstacles' paths) as PNG or SVG.
    Show(ShowArgs),
    /// Simulates some seconds under a fixed command pattern (360-beam laser at 10 Hz, the
    /// world's moving obstacles) and prints the real-time factor of the fastest of
    /// `--repeat` runs as the last line; with `--record`, also the recording overhead
    /// (from the fastest recorded run against the fastest plain one, and from the time
    /// measured inside the recorder's calls).
    Bench(BenchArgs),
    /// Records an episode under the fixed command pattern to MCAP, optionally with a plot.
    Record(RecordArgs),
    /// Prints the sensor and target models' parameters as JSON.
    Params,
}

/// Arguments of `sim show`.
#[derive(Debug, Args)]
pub struct ShowArgs {
    /// A built-in world (`t1` .. `t4`) or a world file (`.toml`).
    #[arg(long)]
    pub world: String,
    /// Output file, `.png` or `.svg`.
    #[arg(long)]
    pub out: PathBuf,
}

/// Arguments of `sim bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A built-in world (`t1` .. `t4`) or a world file (`.toml`).
    #[arg(long, default_value = "t2")]
    pub world: String,
    /// Simulated seconds.
    #[arg(long, default_value_t = 600.0)]
    pub seconds: f64,
    /// The episode seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Also measure the run with MCAP recording (in memory) and print the overhead.
    #[arg(long)]
    pub record: bool,
    /// Runs of each kind; the fastest counts (the machine is shared, so the others may
    /// include other people's load).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeat: u32,
}

/// Arguments of `sim record`.
#[derive(Debug, Args)]
pub struct RecordArgs {
    /// A built-in world (`t1` .. `t4`) or a world file (`.toml`).
    #[arg(long, default_value = "t2")]
    pub world: String,
    /// Simulated seconds.
    #[arg(long, default_value_t = 60.0)]
    pub seconds: f64,
    /// The episode seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The MCAP file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Also plot the episode to this `.png` or `.svg` file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Runs a `sim` subcommand.
pub fn run(command: SimCommand) -> anyhow::Result<ExitCode> {
    match command {
        SimCommand::Show(args) => show(&args),
        SimCommand::Bench(args) => run_bench(&args),
        SimCommand::Record(args) => record(&args),
        SimCommand::Params => {
            outln!("{}", ModelParams::default().to_json())?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn load_world(name: &str) -> anyhow::Result<World> {
    if name.ends_with(".toml") {
        World::load(Path::new(name)).with_context(|| format!("loading world file {name}"))
    } else {
        World::builtin(name).with_context(|| format!("loading world {name}"))
    }
}

/// The longest simulated time `sim bench` and `sim record` accept, seconds (a day).
const MAX_SECONDS: f64 = 86_400.0;

/// Checks a `--seconds` value: finite, positive and at most [`MAX_SECONDS`].
fn check_seconds(seconds: f64) -> anyhow::Result<()> {
    anyhow::ensure!(
        seconds > 0.0 && seconds <= MAX_SECONDS,
        "--seconds must be a positive number of seconds, at most {MAX_SECONDS}, got {seconds}"
    );
    Ok(())
}

fn show(args: &ShowArgs) -> anyhow::Result<ExitCode> {
    let out = OutputFile::new(&args.out)?;
    let world = load_world(&args.world)?;
    let title = format!("world {}: {}", world.name, world.description);
    sim::plot::plot(&world, None, &title, out.partial())
        .with_context(|| format!("drawing {}", args.out.display()))?;
    out.commit()?;
    outln!("wrote {}", args.out.display())?;
    Ok(ExitCode::SUCCESS)
}

fn run_bench(args: &BenchArgs) -> anyhow::Result<ExitCode> {
    check_seconds(args.seconds)?;
    let world = load_world(&args.world)?;
    let fastest = |best: Option<bench::BenchResult>, run: bench::BenchResult| match best {
        Some(b) if b.wall_seconds <= run.wall_seconds => Some(b),
        _ => Some(run),
    };
    let (mut plain, mut recorded) = (None, None);
    for _ in 0..args.repeat {
        let run =
            bench::run(&world, args.seconds, args.seed, false).context("running the benchmark")?;
        plain = fastest(plain, run);
        if args.record {
            let run = bench::run(&world, args.seconds, args.seed, true)
                .context("running the benchmark with recording")?;
            recorded = fastest(recorded, run);
        }
    }
    let plain = plain.expect("at least one run");
    if let Some(recorded) = recorded {
        outln!(
            "recording: wall_seconds={:.4} bytes={} overhead_percent={:.1} recorder_seconds={:.4} recorder_percent={:.1}",
            recorded.wall_seconds,
            recorded.recorded_bytes,
            100.0 * (recorded.wall_seconds - plain.wall_seconds) / plain.wall_seconds,
            recorded.recorder_seconds,
            recorded.recorder_percent()
        )?;
    }
    outln!(
        "sim_seconds={} wall_seconds={:.4} real_time_factor={:.1}",
        plain.sim_seconds,
        plain.wall_seconds,
        plain.real_time_factor()
    )?;
    Ok(ExitCode::SUCCESS)
}

fn record(args: &RecordArgs) -> anyhow::Result<ExitCode> {
    check_seconds(args.seconds)?;
    distinct(&[("--out", Some(&args.out)), ("--plot", args.plot.as_deref())])?;
    let out = OutputFile::new(&args.out)?;
    let plot = args.plot.as_deref().map(OutputFile::new).transpose()?;
    let world = load_world(&args.world)?;
    let mut sim =
        Sim::new(world, SimConfig::with_seed(args.seed)).context("setting up the episode")?;
    let mut recorder = Recorder::create(out.partial())
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut trace = Trace::default();
    trace.capture(&sim);
    let periods = (args.seconds * sim.params().control_rate).ceil() as u64;
    for k in 0..periods {
        let cmd = command_pattern(k);
        sim.command(cmd);
        recorder.record_command(sim.time(), cmd)?;
        for _ in 0..sim.params().steps_per_control() {
            sim.step();
            recorder.record_step(&sim)?;
            trace.capture(&sim);
        }
    }
    recorder
        .finish()
        .with_context(|| format!("finishing {}", args.out.display()))?;
    out.commit()?;
    if let Some(plot) = plot {
        let title = format!(
            "world {}, seed {}, {} s",
            sim.world().name,
            args.seed,
            sim.time()
        );
        sim::plot::plot(sim.world(), Some(&trace), &title, plot.partial())
            .with_context(|| format!("drawing {}", plot.path().display()))?;
        plot.commit()?;
    }
    outln!(
        "wrote {} ({} s, {} collisions)",
        args.out.display(),
        sim.time(),
        sim.collisions()
    )?;
    Ok(ExitCode::SUCCESS)
}
