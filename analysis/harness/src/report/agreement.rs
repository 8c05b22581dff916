//! Decision agreement: per task (and variant), on how many of the sweep's seeds the three implementations
//! take the same decisions, and where they first part on the others. Success rates cannot
//! say whether the three do the same job (they are at their ceiling); the decision traces
//! can.
//!
//! Each episode record keeps its whole decision trace ([`Episode::decisions`], the runner's
//! `TimedDecision`s, not the digest the episode JSON shows for a long trace), so an
//! in-process sweep and `report --from-records` over merged shards compute the same table.
//! The classical-bt implementation is the reference: an approach agrees with it on a seed
//! when [`tasks::parting`] finds none: the same decisions in the same order with times
//! within [`tasks::decision_lag`] (one control period, or the bounded lag
//! that task names for a framework-inherent reason); a seed counts as identical when both
//! other approaches agree. On a seed that parts, the first divergence is the earlier of the
//! two approaches' parting times.

use serde::Serialize;
use tasks::{Approach, TaskId};

use super::episodes::{Episode, Plan};

/// Where an approach's decisions first part from the reference's on a seed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Parting {
    /// The seed.
    pub seed: u64,
    /// The approach that parts first (the earlier time).
    pub approach: String,
    /// The simulated time of the first divergence, seconds.
    pub time: f64,
}

/// One task's agreement over the sweep's seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AgreementRow {
    /// Task id.
    pub task: String,
    /// The seeds on which all three approaches ran.
    pub seeds: usize,
    /// The seeds on which the three decision sequences are identical.
    pub identical: usize,
    /// `identical / seeds` (0 without seeds).
    pub share: f64,
    /// The seeds that part, with their first divergence.
    pub parted: Vec<Parting>,
}

/// The reference approach the others are compared with.
const REFERENCE: Approach = Approach::ClassicalBt;

/// The agreement rows of the plan's tasks (those the plan runs all three approaches of), in
/// plan order, from the episode records.
pub fn rows(plan: &Plan, records: &[Episode]) -> Vec<AgreementRow> {
    let find = |task: &str, approach: Approach, seed: u64| {
        let approach = approach.to_string();
        records
            .iter()
            .find(|r| r.id() == task && r.approach == approach && r.seed == seed)
    };
    let mut out = Vec::new();
    for name in &plan.tasks {
        let Ok(task) = name.parse::<TaskId>() else {
            continue;
        };
        let (mut seeds, mut parted) = (0, Vec::new());
        for seed in plan.seeds.clone() {
            let Some(reference) = find(name, REFERENCE, seed) else {
                continue;
            };
            let others: Option<Vec<(Approach, &Episode)>> = Approach::ALL
                .into_iter()
                .filter(|&a| a != REFERENCE)
                .map(|a| find(name, a, seed).map(|e| (a, e)))
                .collect();
            let Some(others) = others else {
                continue;
            };
            seeds += 1;
            let first = others
                .iter()
                .filter_map(|(approach, episode)| {
                    tasks::parting(task, *approach, &reference.decisions, &episode.decisions)
                        .map(|time| (time, approach))
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((time, approach)) = first {
                parted.push(Parting {
                    seed,
                    approach: approach.to_string(),
                    time,
                });
            }
        }
        if seeds == 0 {
            continue;
        }
        let identical = seeds - parted.len();
        out.push(AgreementRow {
            task: name.clone(),
            seeds,
            identical,
            share: identical as f64 / seeds as f64,
            parted,
        });
    }
    out
}

/// The lags beyond one control period the plan's tasks allow an approach
/// ([`tasks::decision_lag`], which says why), as `approach lag s in task`.
pub fn named_lags(plan: &Plan) -> Vec<String> {
    let tasks = plan.tasks.iter().filter_map(|t| t.parse::<TaskId>().ok());
    tasks
        .flat_map(|task| Approach::ALL.map(|approach| (task, approach)))
        .filter(|&(task, approach)| {
            tasks::decision_lag(task, approach) > tasks::decision_lag(task, REFERENCE)
        })
        .map(|(task, approach)| {
            let lag = tasks::decision_lag(task, approach);
            format!("{approach} {lag:.1} s in {task}")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use tasks::interface::Decision;
    use tasks::runner::TimedDecision;

    use super::*;

    fn episode(approach: Approach, seed: u64, times: &[f64]) -> Episode {
        Episode {
            task: "t2".to_owned(),
            variant: None,
            approach: approach.to_string(),
            seed,
            success: true,
            reason: None,
            sim_time: 10.0,
            collisions: 0,
            metrics: serde_json::json!({}),
            decisions: times
                .iter()
                .map(|&time| TimedDecision {
                    time,
                    decision: Decision::Rule {
                        rule: "search".to_owned(),
                        fired: true,
                    },
                })
                .collect(),
        }
    }

    #[test]
    fn a_seed_is_identical_only_when_both_others_agree_with_the_reference() {
        let plan = Plan::new(&[tasks::Task::T2], &Approach::ALL, 0..3);
        let mut records = Vec::new();
        for seed in 0..3 {
            records.push(episode(Approach::ClassicalBt, seed, &[0.0, 5.0]));
            records.push(episode(Approach::StructuralBt, seed, &[0.0, 5.0]));
        }
        // Seed 0 agrees within a control period; seed 1 comes 1 s late at 5 s; seed 2 misses
        // its second decision.
        records.push(episode(Approach::TopicService, 0, &[0.0, 5.05]));
        records.push(episode(Approach::TopicService, 1, &[0.0, 6.0]));
        records.push(episode(Approach::TopicService, 2, &[0.0]));
        let rows = rows(&plan, &records);
        assert_eq!(rows.len(), 1);
        let row = &rows[0];
        assert_eq!((row.seeds, row.identical), (3, 1));
        assert!((row.share - 1.0 / 3.0).abs() < 1e-12);
        let parted: Vec<(u64, f64)> = row.parted.iter().map(|p| (p.seed, p.time)).collect();
        assert_eq!(parted, [(1, 5.0), (2, 5.0)]);
        assert!(row.parted.iter().all(|p| p.approach == "topic-service"));
    }

    #[test]
    fn the_named_lags_are_those_beyond_a_control_period() {
        let plan = Plan::new(&tasks::Task::ALL, &Approach::ALL, 0..1);
        assert_eq!(
            named_lags(&plan),
            ["structural-bt 1.5 s in t1", "structural-bt 2.5 s in t3"]
        );
    }

    #[test]
    fn a_seed_without_all_three_records_is_left_out() {
        let plan = Plan::new(&[tasks::Task::T2], &Approach::ALL, 0..2);
        let records = vec![
            episode(Approach::ClassicalBt, 0, &[1.0]),
            episode(Approach::TopicService, 0, &[1.0]),
        ];
        assert!(rows(&plan, &records).is_empty());
    }
}
