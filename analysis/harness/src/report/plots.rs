//! The report's charts (`reports/figures/`, SVG and PNG): fills the inputs of the
//! [`crate::charts`] drawing functions from the report's [`Results`] (reuse frequency, the
//! Table 1 rule and the headline per task and approach with the paper's values, lines by
//! category, success rates, the costs of the configured changes) and, for the trajectory plot of each task, runs the three
//! approaches once more on the sweep's first seed with the ground-truth trace kept (the
//! episodes are deterministic, so they are the sweep's own).

use std::path::Path;

use anyhow::Context;
use rayon::prelude::*;
use tasks::runner::{RunOptions, RunResult, run as run_episode};
use tasks::{Approach, Task};

use super::Results;
use crate::charts::change::{ChangeBar, ChangeChart, change_costs};
use crate::charts::frequency::{FrequencyChart, FrequencyPoint, reuse_frequency};
use crate::charts::loc::{LocBar, LocChart, loc_by_category};
use crate::charts::ratio::{RatioChart, RatioPoint, reuse_ratio};
use crate::charts::success::{SuccessChart, SuccessPoint, success_rates};
use crate::charts::trajectory::{TrajectoryEpisode, TrajectoryPlot, trajectories};

/// The reuse frequency chart's file stem.
pub const FREQUENCY: &str = "reuse_frequency";
/// The Table 1 rule's chart.
pub const TABLE1_RULE: &str = "reuse_ratio_table1";
/// The headline's chart.
pub const HEADLINE: &str = "reuse_ratio_headline";
/// The lines-by-category chart.
pub const LOC: &str = "loc_by_category";
/// The success rates chart.
pub const SUCCESS: &str = "success_rates";
/// The change-cost chart (drawn when changes are configured).
pub const CHANGES: &str = "change_costs";

/// The trajectory plot's file stem for `task`.
pub fn trajectory_stem(task: &str) -> String {
    format!("trajectories_{task}")
}

fn ids(task: &str, approach: &str) -> anyhow::Result<(Task, Approach)> {
    Ok((task.parse()?, approach.parse()?))
}

/// Writes every chart under `dir`, creating it.
pub fn write(results: &Results, dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let figures = &results.figures;
    let mut frequency = Vec::new();
    let mut loc = Vec::new();
    let mut table1 = Vec::new();
    let mut headline = Vec::new();
    for t in &figures.tasks {
        for i in &t.implementations {
            let (task, approach) = ids(&t.id, &i.approach)?;
            frequency.extend(i.components.iter().map(|c| FrequencyPoint {
                task,
                approach,
                component: c.name.clone(),
                frequency: c.frequency,
            }));
            loc.push(LocBar {
                task,
                approach,
                lines: i.lines,
                components: i.component_lines.table1,
            });
            table1.push(RatioPoint {
                task,
                approach,
                ours: i.rule("component"),
                paper: super::paper::ratio(task, approach),
            });
            headline.push(RatioPoint {
                task,
                approach,
                ours: i.rule("headline"),
                paper: None,
            });
        }
    }
    reuse_frequency(
        &FrequencyChart {
            title: "Reuse frequency: component instances per implementation".to_string(),
            points: frequency,
        },
        &dir.join(FREQUENCY),
    )?;
    reuse_ratio(
        &RatioChart {
            title: "The paper's Table 1 rule, ours and the paper's".to_string(),
            rule: "C / (C + G + D + T)".to_string(),
            points: table1,
        },
        &dir.join(TABLE1_RULE),
    )?;
    reuse_ratio(
        &RatioChart {
            title: "Reachability headline: every framework line reached".to_string(),
            rule: "F / (F + G + D + T)".to_string(),
            points: headline,
        },
        &dir.join(HEADLINE),
    )?;
    loc_by_category(
        &LocChart {
            title: "Code lines by category".to_string(),
            bars: loc,
        },
        &dir.join(LOC),
    )?;
    // The chart shows the tasks; the variants' rows are in the report's success table.
    let points = results
        .success
        .iter()
        .filter(|r| r.task.parse::<Task>().is_ok())
        .map(|r| {
            let (task, approach) = ids(&r.task, &r.approach)?;
            Ok(SuccessPoint {
                task,
                approach,
                successes: u32::try_from(r.successes)?,
                episodes: u32::try_from(r.episodes)?,
                low: r.ci_low,
                high: r.ci_high,
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    success_rates(
        &SuccessChart {
            title: format!(
                "Success rates over seeds {}..{}",
                results.plan.seeds.start, results.plan.seeds.end
            ),
            interval: "95% Wilson interval".to_string(),
            points,
        },
        &dir.join(SUCCESS),
    )?;
    let bars = figures
        .changes
        .iter()
        .flat_map(|change| {
            change.implementations.iter().map(|c| {
                Ok(ChangeBar {
                    change: change.label(),
                    approach: c.approach.parse()?,
                    lines: c.lines,
                    tokens: c.tokens,
                    files_touched: c.files_touched,
                })
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    if !bars.is_empty() {
        change_costs(
            &ChangeChart {
                title: "What a change costs: code added and deleted".to_string(),
                bars,
            },
            &dir.join(CHANGES),
        )?;
    }
    let seed = results.plan.seeds.start;
    // A variant's plot is drawn in its task's world, under the variant's id.
    for id in results.plan.task_list()? {
        let approaches = results.plan.approach_list()?;
        let runs: Vec<RunResult> = approaches
            .par_iter()
            .map(|&approach| {
                let options = RunOptions {
                    trace: true,
                    ..RunOptions::default()
                };
                run_episode(id, approach, seed, &options).with_context(|| {
                    let task = super::episodes::task_args(id);
                    format!("run {task} --approach {approach} --seed {seed}")
                })
            })
            .collect::<anyhow::Result<_>>()?;
        let episodes = runs
            .iter()
            .map(|r| {
                Ok(TrajectoryEpisode {
                    approach: r.approach,
                    success: r.success,
                    sim_time: r.sim_time,
                    trace: r.trace.as_ref().context("a traced run keeps its trace")?,
                })
            })
            .collect::<anyhow::Result<Vec<_>>>()?;
        let Some(first) = runs.first() else {
            continue;
        };
        trajectories(
            &TrajectoryPlot {
                task: id,
                seed,
                world: &first.world,
                episodes,
            },
            &dir.join(trajectory_stem(&id.to_string())),
        )?;
    }
    Ok(())
}
