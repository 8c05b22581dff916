//! The tasks' own figures, from each episode's metrics JSON: per task and approach, every
//! numeric metric summarized over the successful episodes, and the comparisons the report
//! makes against a reference in the same record ([`COMPARISONS`]: task 1's tour length
//! against the optimal tour, task 4's catch time against the greedy chase).

use std::collections::BTreeSet;

use serde::Serialize;

use super::episodes::{Episode, Plan};

/// A task metric set against a reference figure of the same episode record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Comparison {
    /// The task id.
    pub task: &'static str,
    /// What it shows.
    pub label: &'static str,
    /// The metric key of the measured figure.
    pub value: &'static str,
    /// The metric key of the reference figure.
    pub reference: &'static str,
    /// What the reference is, so the ratio can be read.
    pub note: &'static str,
}

/// The comparisons the report makes.
pub const COMPARISONS: [Comparison; 2] = [
    Comparison {
        task: "t1",
        label: "path length against the optimal tour",
        value: "path_length",
        reference: "optimal_tour_length",
        note: "the reference is the optimal open tour's length on the scenario's grid \
               (8-connected moves between cell centres, no smoothing), and a target counts as \
               visited within the scenario's tolerance of it, so a driven path that follows smoothed paths can \
               be shorter than the reference (a ratio below 1)",
    },
    Comparison {
        task: "t4",
        label: "catch time against the greedy chase",
        value: "time_to_catch",
        reference: "greedy_time_to_catch",
        note: "the reference is the catch time of the greedy chase (drive to the belief's \
               most likely cell) on the same seed; below 1 the planner catches sooner",
    },
];

/// A summary of one numeric figure over episodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Episodes with the figure.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

impl Summary {
    /// The summary of `values`, `None` when empty.
    pub fn of(values: &[f64]) -> Option<Summary> {
        if values.is_empty() {
            return None;
        }
        Some(Summary {
            n: values.len(),
            mean: values.iter().sum::<f64>() / values.len() as f64,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        })
    }
}

/// One metric of one task and approach, over its successful episodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetricRow {
    /// Task id.
    pub task: String,
    /// Approach id.
    pub approach: String,
    /// The metric key.
    pub metric: String,
    /// Its summary.
    pub summary: Summary,
}

/// One comparison for one task and approach: the ratio value / reference per successful
/// episode, summarized.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Task id.
    pub task: String,
    /// Approach id.
    pub approach: String,
    /// What it shows.
    pub label: String,
    /// `value key / reference key`.
    pub ratio_of: String,
    /// The ratio's summary, `None` when no successful episode has both figures.
    pub summary: Option<Summary>,
    /// The ratio's median over the episodes, `None` as for the summary.
    pub median: Option<f64>,
    /// The 95% interval of the mean ratio over the episodes (normal approximation, mean
    /// plus or minus 1.96 standard errors), `None` with fewer than two episodes.
    pub interval: Option<(f64, f64)>,
    /// Episodes whose ratio is below 1.
    pub below_one: usize,
}

/// The median of `values`, `None` when empty.
fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(sorted[n / 2]),
        _ => Some((sorted[n / 2 - 1] + sorted[n / 2]) / 2.0),
    }
}

/// The 95% normal interval of the mean of `values`, `None` with fewer than two.
fn mean_interval(values: &[f64]) -> Option<(f64, f64)> {
    let n = values.len();
    if n < 2 {
        return None;
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let half = crate::interval::Z * (variance / n as f64).sqrt();
    Some((mean - half, mean + half))
}

/// The task metrics of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskMetrics {
    /// Every numeric metric per task and approach.
    pub metrics: Vec<MetricRow>,
    /// The comparisons of the plan's tasks.
    pub comparisons: Vec<ComparisonRow>,
}

fn number(e: &Episode, key: &str) -> Option<f64> {
    e.metrics.get(key)?.as_f64()
}

/// The task metrics of `records`, in the plan's order, metrics by name.
pub fn task_metrics(plan: &Plan, records: &[Episode]) -> TaskMetrics {
    let mut metrics = Vec::new();
    let mut comparisons = Vec::new();
    for task in &plan.tasks {
        for approach in &plan.approaches {
            let good: Vec<&Episode> = records
                .iter()
                .filter(|r| r.id() == *task && &r.approach == approach && r.success)
                .collect();
            let keys: BTreeSet<&str> = good
                .iter()
                .filter_map(|e| e.metrics.as_object())
                .flat_map(|m| m.iter())
                .filter(|(_, v)| v.is_number())
                .map(|(k, _)| k.as_str())
                .collect();
            for key in keys {
                let values: Vec<f64> = good.iter().filter_map(|e| number(e, key)).collect();
                if let Some(summary) = Summary::of(&values) {
                    metrics.push(MetricRow {
                        task: task.clone(),
                        approach: approach.clone(),
                        metric: key.to_string(),
                        summary,
                    });
                }
            }
            for c in COMPARISONS.iter().filter(|c| c.task == task) {
                let ratios: Vec<f64> = good
                    .iter()
                    .filter_map(|e| Some(number(e, c.value)? / number(e, c.reference)?))
                    .filter(|r| r.is_finite())
                    .collect();
                comparisons.push(ComparisonRow {
                    task: task.clone(),
                    approach: approach.clone(),
                    label: c.label.to_string(),
                    ratio_of: format!("{} / {}", c.value, c.reference),
                    summary: Summary::of(&ratios),
                    median: median(&ratios),
                    interval: mean_interval(&ratios),
                    below_one: ratios.iter().filter(|r| **r < 1.0).count(),
                });
            }
        }
    }
    TaskMetrics {
        metrics,
        comparisons,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_of_successful_episodes_are_summarized_and_compared() {
        let plan = Plan {
            tasks: vec!["t1".into()],
            approaches: vec!["structural-bt".into()],
            seeds: 0..3,
        };
        let episode = |seed, success, path: f64| Episode {
            task: "t1".into(),
            variant: None,
            approach: "structural-bt".into(),
            seed,
            success,
            reason: None,
            sim_time: 1.0,
            collisions: 0,
            metrics: serde_json::json!({
                "path_length": path,
                "optimal_tour_length": 10.0,
                "visit_order": ["a"],
            }),
            decisions: Vec::new(),
        };
        let m = task_metrics(
            &plan,
            &[
                episode(0, true, 11.0),
                episode(1, true, 13.0),
                episode(2, false, 50.0),
            ],
        );
        let keys: Vec<&str> = m.metrics.iter().map(|r| r.metric.as_str()).collect();
        assert_eq!(keys, ["optimal_tour_length", "path_length"]);
        assert_eq!(m.metrics[1].summary.mean, 12.0);
        let ratio = m.comparisons[0].summary.as_ref().unwrap();
        assert!((ratio.mean - 1.2).abs() < 1e-12 && (ratio.max - 1.3).abs() < 1e-12);
        let c = &m.comparisons[0];
        assert!((c.median.unwrap() - 1.2).abs() < 1e-12);
        // Ratios 1.1 and 1.3: standard error 0.1.
        let (lo, hi) = c.interval.unwrap();
        assert!((lo - (1.2 - 0.196)).abs() < 1e-3 && (hi - (1.2 + 0.196)).abs() < 1e-3);
        assert_eq!(c.below_one, 0);
    }

    #[test]
    fn medians_and_intervals_of_few_values() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0]), Some(2.5));
        assert_eq!(median(&[]), None);
        assert_eq!(mean_interval(&[1.0]), None);
        assert_eq!(mean_interval(&[2.0, 2.0]), Some((2.0, 2.0)));
    }
}
