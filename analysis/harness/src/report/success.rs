//! Success rates: per task (or variant) and approach, the episodes, successes, the rate with its Wilson
//! 95% interval ([`crate::interval`]), the mean simulated time, collisions and the failing
//! seeds, from episode records (so one run and merged shards give the same rows).

use serde::Serialize;

use super::episodes::{Episode, Plan};
use crate::interval::{rate, wilson};

/// A failing episode and why it failed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Failure {
    /// The seed.
    pub seed: u64,
    /// The reason the runner gave.
    pub reason: String,
    /// The command that replays it.
    pub command: String,
}

/// One row: a task and approach over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuccessRow {
    /// Task id (a variant's: `t3-online`).
    pub task: String,
    /// Approach id.
    pub approach: String,
    /// Episodes run.
    pub episodes: usize,
    /// Episodes that succeeded.
    pub successes: usize,
    /// `successes / episodes`.
    pub success_rate: f64,
    /// Lower end of the Wilson 95% interval.
    pub ci_low: f64,
    /// Upper end of the Wilson 95% interval.
    pub ci_high: f64,
    /// Mean simulated time over all episodes, seconds.
    pub mean_sim_time: f64,
    /// Collision events over all episodes.
    pub collisions: u64,
    /// Episodes with at least one collision.
    pub episodes_with_collision: usize,
    /// The seeds that failed.
    pub failed_seeds: Vec<u64>,
    /// The failing episodes with their reasons and replay commands.
    pub failures: Vec<Failure>,
}

/// The rows of `records` in the plan's task and approach order.
pub fn rows(plan: &Plan, records: &[Episode]) -> Vec<SuccessRow> {
    let mut out = Vec::new();
    for task in &plan.tasks {
        for approach in &plan.approaches {
            let mine: Vec<&Episode> = records
                .iter()
                .filter(|r| r.id() == *task && &r.approach == approach)
                .collect();
            out.push(row(task, approach, &mine));
        }
    }
    out
}

fn row(task: &str, approach: &str, results: &[&Episode]) -> SuccessRow {
    let n = results.len();
    let successes = results.iter().filter(|r| r.success).count();
    let (ci_low, ci_high) = wilson(successes, n);
    let failures: Vec<Failure> = results
        .iter()
        .filter(|r| !r.success)
        .map(|r| Failure {
            seed: r.seed,
            reason: r.reason.clone().unwrap_or_default(),
            command: r.run_command(),
        })
        .collect();
    let per_episode = |total: f64| if n == 0 { 0.0 } else { total / n as f64 };
    SuccessRow {
        task: task.to_string(),
        approach: approach.to_string(),
        episodes: n,
        successes,
        success_rate: rate(successes, n),
        ci_low,
        ci_high,
        mean_sim_time: per_episode(results.iter().map(|r| r.sim_time).sum()),
        collisions: results.iter().map(|r| u64::from(r.collisions)).sum(),
        episodes_with_collision: results.iter().filter(|r| r.collisions > 0).count(),
        failed_seeds: failures.iter().map(|f| f.seed).collect(),
        failures,
    }
}

/// The rows as the text table `harness eval` prints.
pub fn table(rows: &[SuccessRow]) -> String {
    let mut out = format!(
        "{:<9} {:<14} {:>8} {:>9} {:>7} {:>15} {:>10} {:>10} {:>10}  failed seeds\n",
        "task",
        "approach",
        "episodes",
        "successes",
        "rate",
        "95% CI",
        "mean time",
        "collisions",
        "with coll."
    );
    for r in rows {
        let seeds: Vec<String> = r.failed_seeds.iter().map(u64::to_string).collect();
        out.push_str(&format!(
            "{:<9} {:<14} {:>8} {:>9} {:>6.1}% {:>15} {:>9.1}s {:>10} {:>10}  {}\n",
            r.task,
            r.approach,
            r.episodes,
            r.successes,
            r.success_rate * 100.0,
            format!("[{:.1}, {:.1}]%", r.ci_low * 100.0, r.ci_high * 100.0),
            r.mean_sim_time,
            r.collisions,
            r.episodes_with_collision,
            seeds.join(" ")
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_follow_the_plan_and_name_failures() {
        let plan = Plan {
            tasks: vec!["t1".into()],
            approaches: vec!["classical-bt".into(), "topic-service".into()],
            seeds: 0..2,
        };
        let episode = |approach: &str, seed, success| Episode {
            task: "t1".into(),
            variant: None,
            approach: approach.into(),
            seed,
            success,
            reason: (!success).then(|| "time limit".to_string()),
            sim_time: 10.0 + seed as f64,
            collisions: 0,
            metrics: serde_json::json!({}),
            decisions: Vec::new(),
        };
        let records = [
            episode("topic-service", 0, true),
            episode("classical-bt", 1, false),
            episode("classical-bt", 0, true),
            episode("topic-service", 1, true),
        ];
        let rows = rows(&plan, &records);
        assert_eq!(rows[0].approach, "classical-bt");
        assert_eq!(rows[0].successes, 1);
        assert_eq!(rows[0].failed_seeds, vec![1]);
        assert_eq!(
            rows[0].failures[0].command,
            "cargo run --release -- run --task t1 --approach classical-bt --seed 1"
        );
        assert_eq!(rows[1].success_rate, 1.0);
        assert_eq!(rows[1].mean_sim_time, 10.5);
    }
}
