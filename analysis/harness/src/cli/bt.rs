//! `harness bt ...`: behavior-tree tools (reference traces, tick benchmark, DOT export,
//! checking a project's trees offline, node models for Groot2).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::rc::Rc;
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use classical_bt::check::check_files;
use classical_bt::project::tree_files;
use classical_bt::scripted::{
    ScriptLog, duplicate_scripted_name, entries_suffix, register_scripted_leaves, trace_line,
    traced_entries,
};
use classical_bt::{Factory, ManualClock, Tree, xml};

/// Behavior-tree tools for BehaviorTree.CPP v4 XML files.
#[derive(Debug, Subcommand)]
pub enum BtCommand {
    /// Ticks a tree of scripted leaves and prints one line per tick, in the format of
    /// BehaviorTree.CPP's reference trace (with the root blackboard entries that the
    /// `trace_entries` attribute of `<root>` names, after each tick).
    Trace(TraceArgs),
    /// Ticks a tree of built-in nodes N times and prints the time per tick.
    Bench(BenchArgs),
    /// Prints the tree as Graphviz DOT.
    Dot(DotArgs),
    /// Loads and builds a project's trees offline: every file is registered in one
    /// factory, then every tree each file defines is built; prints per file whether it
    /// loaded and built, with each problem at file:line:column, and exits non-zero when a
    /// file fails.
    Check(CheckArgs),
    /// Prints the `<TreeNodesModel>` (for Groot2) of the scripted test leaves and of a stub
    /// for every other node type the given files use.
    Model(ModelArgs),
}

/// Arguments of `bt check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The tree files of the project (BehaviorTree.CPP v4 XML), registered in this order; a
    /// folder stands for its `*.xml` files, sorted.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Stubs every node type the factory (built-in nodes and the scripted test leaves)
    /// lacks, from the files' `<TreeNodesModel>`, or from its uses when no model describes
    /// it.
    #[arg(long)]
    pub stub_unknown: bool,
}

/// Arguments of `bt model`.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Tree files whose other node types get a stub model (from their `<TreeNodesModel>`,
    /// or from their uses).
    pub files: Vec<PathBuf>,
}

/// Arguments of `bt trace`.
#[derive(Debug, Args)]
pub struct TraceArgs {
    /// The tree (XML); `TestAction` and `TestCondition` leaves take `name` and `outcomes`;
    /// `trace_entries="KEY ..."` on `<root>` adds ` | KEY=VALUE ...` to every line.
    pub tree: PathBuf,
    /// Number of root ticks.
    #[arg(long)]
    pub ticks: usize,
    /// Seconds the virtual clock advances per tick (for Timeout and Delay).
    #[arg(long, default_value_t = 0.1)]
    pub dt: f64,
}

/// Arguments of `bt bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The tree (XML, built-in nodes only).
    pub tree: PathBuf,
    /// Number of root ticks to time.
    #[arg(long)]
    pub ticks: u64,
}

/// Arguments of `bt dot`.
#[derive(Debug, Args)]
pub struct DotArgs {
    /// The tree (XML).
    pub tree: PathBuf,
}

fn load(factory: &Factory, path: &Path) -> anyhow::Result<Tree> {
    Ok(factory.build_from_file(path)?)
}

/// Runs a `bt` subcommand.
pub fn run(command: BtCommand) -> anyhow::Result<ExitCode> {
    match command {
        BtCommand::Trace(args) => trace(&args),
        BtCommand::Bench(args) => bench(&args),
        BtCommand::Dot(args) => {
            let mut factory = Factory::new();
            register_scripted_leaves(&mut factory, &ScriptLog::default());
            out!("{}", xml::to_dot(&load(&factory, &args.tree)?))?;
            Ok(ExitCode::SUCCESS)
        }
        BtCommand::Check(args) => check(&args),
        BtCommand::Model(args) => model(&args),
    }
}

/// The files, with each folder replaced by its `*.xml` files in name order.
fn expand(paths: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            files.extend(tree_files(path)?);
        } else {
            files.push(path.clone());
        }
    }
    Ok(files)
}

fn check(args: &CheckArgs) -> anyhow::Result<ExitCode> {
    let files = expand(&args.files)?;
    let mut factory = Factory::new();
    register_scripted_leaves(&mut factory, &ScriptLog::default());
    let reports = check_files(&mut factory, &files, args.stub_unknown);
    let mut failed = 0;
    for report in &reports {
        for warning in &report.warnings {
            outln!("{warning}")?;
        }
        match &report.error {
            None => outln!(
                "ok {} ({} trees: {})",
                report.file.display(),
                report.trees.len(),
                report.trees.join(", ")
            )?,
            Some(error) => {
                failed += 1;
                outln!("FAILED {error}")?;
            }
        }
    }
    outln!(
        "{} of {} files loaded and built",
        reports.len() - failed,
        reports.len()
    )?;
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

fn model(args: &ModelArgs) -> anyhow::Result<ExitCode> {
    let mut factory = Factory::new();
    register_scripted_leaves(&mut factory, &ScriptLog::default());
    let mut docs = Vec::new();
    for file in expand(&args.files)? {
        let text = std::fs::read_to_string(&file)
            .with_context(|| format!("cannot read {}", file.display()))?;
        docs.push(xml::parse_document(&text, &file.display().to_string())?);
    }
    factory.register_stubs(&docs);
    out!("{}", factory.tree_nodes_model())?;
    Ok(ExitCode::SUCCESS)
}

fn trace(args: &TraceArgs) -> anyhow::Result<ExitCode> {
    // The virtual clock must reach dt * ticks without overflowing a Duration.
    let dt = Duration::try_from_secs_f64(args.dt)
        .ok()
        .filter(|_| Duration::try_from_secs_f64(args.dt * args.ticks as f64).is_ok())
        .with_context(|| {
            format!(
                "--dt must be a non-negative number of seconds small enough that {} ticks \
                 of it fit in a duration (about 5.8e11 years), got {}",
                args.ticks, args.dt
            )
        })?;
    let clock = ManualClock::new();
    let log = ScriptLog::default();
    let mut factory = Factory::new();
    factory.set_clock(Rc::new(clock.clone()));
    register_scripted_leaves(&mut factory, &log);
    let xml = std::fs::read_to_string(&args.tree)
        .with_context(|| format!("cannot read {}", args.tree.display()))?;
    let mut tree = factory.build_from_file(&args.tree)?;
    let keys = traced_entries(&xml);
    if let Some(name) = duplicate_scripted_name(&tree) {
        bail!(
            "{}: two scripted leaves are named `{name}`; names must be unique",
            args.tree.display()
        );
    }
    for k in 1..=args.ticks {
        log.borrow_mut().clear();
        let status = tree
            .tick_once()
            .with_context(|| format!("{}: tick {k}", args.tree.display()))?;
        let entries = entries_suffix(&mut tree, &keys);
        outln!("{}{entries}", trace_line(k, &log.borrow(), status))?;
        clock.advance(dt);
    }
    Ok(ExitCode::SUCCESS)
}

fn bench(args: &BenchArgs) -> anyhow::Result<ExitCode> {
    if args.ticks == 0 {
        bail!("--ticks must be at least 1");
    }
    let mut tree = load(&Factory::new(), &args.tree)?;
    for _ in 0..args.ticks.min(1000) {
        tree.tick_once()?;
    }
    let start = Instant::now();
    for _ in 0..args.ticks {
        tree.tick_once()?;
    }
    let ns_per_tick = start.elapsed().as_nanos() as f64 / args.ticks as f64;
    let nodes = tree.len();
    outln!(
        "nodes={nodes} ns_per_tick={ns_per_tick:.1} ns_per_node_tick={:.3}",
        ns_per_tick / nodes as f64
    )?;
    Ok(ExitCode::SUCCESS)
}
