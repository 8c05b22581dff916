//! `harness pomdp`: solve a `.pomdp` file offline (bounds and policy graph), and benchmark
//! the online planner on Tiger, Tag and LaserTag.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{Context, bail};
use clap::{Args, Subcommand, ValueEnum};
use planning::solvers::pomdp::bench::{BenchConfig, Benchmark, run_benchmark};
use planning::solvers::pomdp::despot::{DespotConfig, SearchBudget};
use planning::solvers::pomdp::model::DiscreteModel;
use planning::solvers::pomdp::parse::parse_pomdp;
use planning::solvers::pomdp::particles::FilterConfig;
use planning::solvers::pomdp::point_based::{Progress, SolverConfig, solve_observed};
use planning::solvers::pomdp::policy_graph::{GraphConfig, PolicyGraph};
use planning::solvers::pomdp::simulate::summarize;

/// POMDP planners.
#[derive(Debug, Subcommand)]
pub enum PomdpCommand {
    /// Solve a Cassandra `.pomdp` file with the offline point-based solver.
    Solve(SolveArgs),
    /// Run the online planner (DESPOT) on a built-in benchmark.
    Bench(BenchArgs),
}

/// Arguments of `pomdp solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// The `.pomdp` file.
    pub file: PathBuf,
    /// Stop when upper minus lower bound at the initial belief is at most this.
    #[arg(long, default_value_t = 1e-3)]
    pub precision: f64,
    /// Give up (an error) after this many sampling trials.
    #[arg(long, default_value_t = SolverConfig::default().max_trials)]
    pub max_trials: usize,
    /// Write the policy graph in DOT to this file.
    #[arg(long)]
    pub policy_graph: Option<PathBuf>,
    /// Print the bounds, the sizes and the process's CPU time every this many trials.
    #[arg(long)]
    pub progress: Option<usize>,
}

/// A built-in benchmark problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Problem {
    /// Tiger.
    Tiger,
    /// Tag (29 cells).
    Tag,
    /// LaserTag (7 x 11 grid, 8 obstacles).
    Lasertag,
}

/// Arguments of `pomdp bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The problem.
    pub problem: Problem,
    /// Number of episodes.
    #[arg(long)]
    pub episodes: usize,
    /// Search time per step in seconds.
    #[arg(
        long,
        required_unless_present = "simulations",
        conflicts_with = "simulations"
    )]
    pub time_per_step: Option<f64>,
    /// Count `--time-per-step` in the planning thread's CPU time instead of wall-clock
    /// time (the same effort on an idle core, fair when the machine is busy).
    #[arg(long)]
    pub cpu_time: bool,
    /// Fixed number of search trials per step (deterministic runs).
    #[arg(long)]
    pub simulations: Option<usize>,
    /// Seed of the episodes (world, belief and planner streams).
    #[arg(long)]
    pub seed: u64,
    /// Steps per episode at most.
    #[arg(long, default_value_t = 100)]
    pub max_steps: usize,
    /// Number of DESPOT scenarios.
    #[arg(long, default_value_t = 500)]
    pub scenarios: usize,
    /// Number of belief particles.
    #[arg(long, default_value_t = 5000)]
    pub particles: usize,
    /// Steps of a default-policy rollout at most (then a lower-bound tail value)
    /// [default: the problem's: lasertag 20, the others full length].
    #[arg(long)]
    pub rollout_depth: Option<usize>,
    /// Particles a new node's default-policy value is estimated from at most.
    #[arg(long)]
    pub rollout_particles: Option<usize>,
    /// DESPOT's regularization constant lambda (0: none) [default: the problem's:
    /// tiger 0, tag 0.01, lasertag 0.3].
    #[arg(long)]
    pub lambda: Option<f64>,
    /// Episodes run in parallel.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

/// Runs a `pomdp` subcommand.
pub fn run(command: PomdpCommand) -> anyhow::Result<ExitCode> {
    match command {
        PomdpCommand::Solve(args) => run_solve(&args),
        PomdpCommand::Bench(args) => run_bench(&args),
    }
}

fn run_solve(args: &SolveArgs) -> anyhow::Result<ExitCode> {
    if !(args.precision > 0.0 && args.precision.is_finite()) {
        bail!(
            "--precision must be a positive finite number, got {}",
            args.precision
        );
    }
    if args.max_trials == 0 {
        bail!("--max-trials must be at least 1");
    }
    if args.progress == Some(0) {
        bail!("--progress must be at least 1");
    }
    let path = &args.file;
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let model = parse_pomdp(&text).with_context(|| format!("parsing {}", path.display()))?;
    let discount = DiscreteModel::discount(&model);
    if !(0.0..1.0).contains(&discount) {
        bail!(
            "{}: discount {discount}: the point-based solver plans over an infinite horizon, \
             which needs a discount in [0, 1) (the file gives no horizon)",
            path.display()
        );
    }
    outln!(
        "states={} actions={} observations={} discount={}",
        model.num_states(),
        model.num_actions(),
        model.num_observations(),
        discount
    )?;
    let config = SolverConfig {
        precision: args.precision,
        max_trials: args.max_trials,
        ..SolverConfig::default()
    };
    let every = args.progress.unwrap_or(usize::MAX);
    // A progress line that cannot be written (a closed pipe, a full disk) ends the command
    // with its error once the solver returns.
    let mut unwritten = None;
    let report = |p: &Progress| {
        if unwritten.is_none() && p.trials.is_multiple_of(every) {
            unwritten = outln!(
                "progress trials={} lower={} upper={} alpha_vectors={} upper_points={} \
                 beliefs={} cpu_s={:.3}",
                p.trials,
                p.lower,
                p.upper,
                p.alpha_vectors,
                p.upper_points,
                p.beliefs,
                process_cpu_seconds()
            )
            .err();
        }
    };
    let solution = solve_observed(&model, &config, report)
        .with_context(|| format!("solving {}", path.display()))?;
    if let Some(e) = unwritten {
        return Err(e);
    }
    outln!(
        "trials={} alpha_vectors={} upper_points={} elapsed_s={:.3} cpu_s={:.3}",
        solution.trials,
        solution.alphas.len(),
        solution.upper_points,
        solution.elapsed.as_secs_f64(),
        process_cpu_seconds(),
    )?;
    if let Some(out) = &args.policy_graph {
        let graph = PolicyGraph::extract(&model, &solution.alphas, &GraphConfig::default());
        std::fs::write(out, graph.to_dot())
            .with_context(|| format!("writing {}", out.display()))?;
        outln!(
            "policy_graph_nodes={} file={}",
            graph.nodes().len(),
            out.display()
        )?;
    }
    outln!(
        "value={} lower={} upper={}",
        solution.lower,
        solution.lower,
        solution.upper
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The CPU time this process has used, in seconds (0 where the system does not tell it).
fn process_cpu_seconds() -> f64 {
    nix::time::clock_gettime(nix::time::ClockId::CLOCK_PROCESS_CPUTIME_ID)
        .map_or(0.0, |t| std::time::Duration::from(t).as_secs_f64())
}

/// The longest search time per step `pomdp bench` accepts.
const MAX_TIME_PER_STEP: Duration = Duration::from_secs(3600);

fn run_bench(args: &BenchArgs) -> anyhow::Result<ExitCode> {
    if args.episodes == 0 {
        bail!("--episodes must be at least 1");
    }
    if args.cpu_time && args.time_per_step.is_none() {
        bail!("--cpu-time only applies to --time-per-step");
    }
    let budget = match (args.time_per_step, args.simulations) {
        (Some(t), _) => {
            let step = Duration::try_from_secs_f64(t)
                .ok()
                .filter(|d| !d.is_zero() && *d <= MAX_TIME_PER_STEP)
                .with_context(|| {
                    format!(
                        "--time-per-step must be a positive number of seconds, at most {}, got {t:?}",
                        MAX_TIME_PER_STEP.as_secs()
                    )
                })?;
            if args.cpu_time {
                SearchBudget::ThreadTime(step)
            } else {
                SearchBudget::Time(step)
            }
        }
        (None, Some(k)) if k > 0 => SearchBudget::Trials(k),
        _ => bail!("--simulations must be at least 1"),
    };
    let benchmark = match args.problem {
        Problem::Tiger => Benchmark::Tiger,
        Problem::Tag => Benchmark::Tag,
        Problem::Lasertag => Benchmark::LaserTag,
    };
    let settings = benchmark.settings();
    let lambda = args.lambda.unwrap_or(settings.lambda);
    if !(lambda >= 0.0 && lambda.is_finite()) {
        bail!("--lambda must be a finite number at least 0, got {lambda}");
    }
    if args.scenarios == 0 || args.particles == 0 || args.threads == 0 {
        bail!("--scenarios, --particles and --threads must be at least 1");
    }
    let defaults = DespotConfig::default();
    let despot = DespotConfig {
        scenarios: args.scenarios,
        budget,
        rollout_depth: args.rollout_depth.unwrap_or(settings.rollout_depth),
        rollout_particles: args.rollout_particles.unwrap_or(defaults.rollout_particles),
        lambda,
        ..defaults
    };
    let filter = FilterConfig {
        num_particles: args.particles,
        ..FilterConfig::default()
    };
    outln!(
        "problem={:?} episodes={} budget={budget:?} scenarios={} particles={} max_steps={} \
         seed={} threads={} rollout_depth={} rollout_particles={} lambda={}",
        args.problem,
        args.episodes,
        args.scenarios,
        args.particles,
        args.max_steps,
        args.seed,
        args.threads,
        limit(despot.rollout_depth),
        limit(despot.rollout_particles),
        despot.lambda
    )?;
    let config = BenchConfig {
        episodes: args.episodes,
        max_steps: args.max_steps,
        seed: args.seed,
        threads: args.threads,
        despot,
        filter,
    };
    let episodes = run_benchmark(benchmark, &config, |e, ep| {
        eprintln!(
            "episode {e}: discounted_reward={:.4} steps={}",
            ep.discounted_reward, ep.steps
        );
    })?;
    let summary = summarize(&episodes);
    let terminated = episodes.iter().filter(|e| e.terminated).count();
    outln!(
        "mean_steps={:.2} trials_per_step={:.1} terminated={terminated}",
        summary.mean_steps,
        summary.trials_per_step
    )?;
    outln!(
        "mean_discounted_reward={:.4} stderr={:.4} episodes={}",
        summary.mean,
        summary.stderr,
        summary.episodes
    )?;
    Ok(ExitCode::SUCCESS)
}

/// A cap for display: `full` when there is none.
fn limit(n: usize) -> String {
    if n == usize::MAX {
        "full".into()
    } else {
        n.to_string()
    }
}
