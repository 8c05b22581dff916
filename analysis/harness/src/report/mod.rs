//! The report (`harness report`, what `cargo run --release` runs with no arguments): runs
//! the simulation sweep of every task and variant (all three approaches over the seeds,
//! in parallel) and the reuse analysis of `reuse.toml`, then writes `reports/REPORT.md`,
//! the data files under `reports/data/` ([`data`]), the charts under `reports/figures/`
//! ([`plots`]) and compares the reuse figures with
//! `reports/baseline.json` ([`baseline`]).
//!
//! The report covers every task of `tasks::Task::ALL`, and the sweep every variant
//! (`tasks::TaskId::all`); nothing here names a task except the paper's values ([`paper`]) and the task metrics set against a
//! reference ([`task_metrics::COMPARISONS`]).
//!
//! - [`episodes`], the sweep's plan, records and shards;
//! - [`success`], success rates with Wilson intervals;
//! - [`agreement`], the decision agreement of the three approaches per task;
//! - [`task_metrics`], the tasks' own figures;
//! - [`figures`], the analyzer's figures of the tasks and the changes;
//! - [`change_costs`], the changes' costs beside their ends' success and agreement;
//! - [`markdown`], the text of REPORT.md;
//! - [`output`], the report's folder written whole or not at all.

pub mod agreement;
pub mod baseline;
pub mod change_costs;
pub mod data;
pub mod episodes;
pub mod figures;
pub mod markdown;
pub mod output;
pub mod paper;
pub mod plots;
pub mod success;
pub mod task_metrics;

use std::path::Path;
use std::time::Instant;

use analysis::reuse::diagnostics::Kind;
use analysis::reuse::{self, Config};
use anyhow::Context;
use tasks::{Approach, Task};

use agreement::AgreementRow;
use episodes::{Episode, Plan};
use figures::ReuseFigures;
use success::SuccessRow;
use task_metrics::TaskMetrics;

/// The file of hand-kept framework changes the report quotes, relative to the workspace.
pub const FRAMEWORK_CHANGES: &str = "docs/framework-changes.md";

/// Everything the report shows.
#[derive(Debug, Clone)]
pub struct Results {
    /// The sweep.
    pub plan: Plan,
    /// Its episodes, in plan order.
    pub episodes: Vec<Episode>,
    /// Success rates per task and approach.
    pub success: Vec<SuccessRow>,
    /// Decision agreement per task.
    pub agreement: Vec<AgreementRow>,
    /// The tasks' own figures.
    pub task_metrics: TaskMetrics,
    /// The reuse figures of the tasks.
    pub figures: ReuseFigures,
    /// The text of [`FRAMEWORK_CHANGES`].
    pub framework_changes: String,
}

/// Loads `config` and computes the reuse figures of the tasks; fails, naming each file and
/// position, when a source or tree file the analysis needs is missing or does not parse
/// (its items would silently not count).
pub fn reuse_figures(config: &Path) -> anyhow::Result<ReuseFigures> {
    let config =
        Config::load(config).with_context(|| format!("reuse analysis of {}", config.display()))?;
    let report = reuse::analyze(&config);
    let unreadable: Vec<String> = report
        .diagnostics
        .iter()
        .filter(|d| {
            matches!(
                d.kind,
                Kind::MissingFile | Kind::ParseError | Kind::NotUtf8 | Kind::MissingModule
            )
        })
        .map(ToString::to_string)
        .collect();
    anyhow::ensure!(
        unreadable.is_empty(),
        "the reuse analysis could not read {} file(s) it measures:\n  {}",
        unreadable.len(),
        unreadable.join("\n  ")
    );
    let ids: Vec<String> = Task::ALL.iter().map(Task::to_string).collect();
    let variants: Vec<String> = tasks::Variant::ALL
        .iter()
        .map(|v| tasks::TaskId::Variant(*v).to_string())
        .collect();
    Ok(ReuseFigures::new(&report, &config, &ids, &variants))
}

/// What the report reads besides the episodes, loaded before the sweep so that a bad
/// configuration fails before any episode runs.
#[derive(Debug, Clone)]
pub struct Inputs {
    /// The reuse figures of the tasks.
    pub figures: ReuseFigures,
    /// The text of [`FRAMEWORK_CHANGES`].
    pub framework_changes: String,
}

impl Inputs {
    /// Runs the reuse analysis of `config` (its folder is the workspace root) and reads
    /// [`FRAMEWORK_CHANGES`] there; the analysis time goes to standard error.
    pub fn load(config: &Path) -> anyhow::Result<Inputs> {
        let root = config.parent().map(Path::to_path_buf).unwrap_or_default();
        let started = Instant::now();
        let figures = reuse_figures(config)?;
        eprintln!("reuse analysis: {:.1} s", started.elapsed().as_secs_f64());
        let changes_path = root.join(FRAMEWORK_CHANGES);
        let framework_changes = std::fs::read_to_string(&changes_path)
            .with_context(|| format!("cannot read {}", changes_path.display()))?;
        Ok(Inputs {
            figures,
            framework_changes,
        })
    }
}

/// The plan of the report's sweep: every task and variant, and every approach, over
/// `seeds`.
pub fn plan(seeds: std::ops::Range<u64>) -> Plan {
    Plan::new(&tasks::TaskId::all(), &Approach::ALL, seeds)
}

/// Runs `plan`'s episodes on `jobs` threads (all CPUs when `None`); the time goes to
/// standard error.
pub fn sweep(plan: &Plan, jobs: Option<usize>) -> anyhow::Result<Vec<Episode>> {
    let started = Instant::now();
    let episodes = episodes::run_all(&plan.episodes()?, jobs)?;
    eprintln!(
        "sweep: {} episodes in {:.1} s",
        episodes.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(episodes)
}

impl Results {
    /// Everything the report shows, from the sweep's episodes (in plan order) and the inputs.
    pub fn new(plan: Plan, episodes: Vec<Episode>, inputs: Inputs) -> Results {
        Results {
            success: success::rows(&plan, &episodes),
            agreement: agreement::rows(&plan, &episodes),
            task_metrics: task_metrics::task_metrics(&plan, &episodes),
            plan,
            episodes,
            figures: inputs.figures,
            framework_changes: inputs.framework_changes,
        }
    }
}

/// Writes REPORT.md, the data files and the charts under `out`.
pub fn write(results: &Results, out: &Path) -> anyhow::Result<()> {
    data::write(&out.join("data"), &data::files(results))?;
    plots::write(results, &out.join("figures"))?;
    let path = out.join("REPORT.md");
    std::fs::write(&path, markdown::report(results))
        .with_context(|| format!("cannot write {}", path.display()))
}
