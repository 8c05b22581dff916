//! The paper's published figures the report sets beside ours: Table 1 (the reused
//! components and LOC reuse ratio per task and approach, and each approach's average).

use tasks::{Approach, Task};

/// The tasks the paper evaluated: the figures set beside the paper's (averages, the
/// differences, the count of tasks covered) are taken over these alone; any other task or
/// variant appears in the per-task tables only. This is the one place that says which.
pub const TASKS: &[Task] = &Task::PAPER;

/// Whether `task` (a task id) is one the paper evaluated.
pub fn evaluated(task: &str) -> bool {
    TASKS.iter().any(|t| t.to_string() == task)
}

/// One approach's column of the paper's Table 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperApproach {
    /// The approach id of this workspace that stands for the paper's approach.
    pub approach: &'static str,
    /// The paper's name for it.
    pub paper_name: &'static str,
    /// Per task t1..t4: the components the paper counted and its LOC reuse ratio.
    pub tasks: [(&'static str, f64); 4],
    /// The paper's average over the four tasks.
    pub average: f64,
}

/// The paper's Table 1, one entry per approach.
pub const TABLE1: [PaperApproach; 3] = [
    PaperApproach {
        approach: "topic-service",
        paper_name: "ROS",
        tasks: [
            ("T/S", 0.238),
            ("T/S", 0.163),
            ("T/S", 0.169),
            ("T/S", 0.172),
        ],
        average: 0.186,
    },
    PaperApproach {
        approach: "classical-bt",
        paper_name: "Classical BT",
        tasks: [
            ("Seq", 0.281),
            ("Seq, Fal", 0.392),
            ("Seq", 0.293),
            ("Seq, Fal", 0.183),
        ],
        average: 0.287,
    },
    PaperApproach {
        approach: "structural-bt",
        paper_name: "Structural-BT",
        tasks: [
            ("S-P, P-A/S", 0.916),
            ("S-A", 0.781),
            ("S-P, P-A/S", 0.628),
            ("S-P", 0.446),
        ],
        average: 0.693,
    },
];

/// The paper's entry of `approach` on task `task` (`t1`..`t4`).
pub fn table1(approach: &str, task: &str) -> Option<(&'static str, f64)> {
    let index: usize = task.strip_prefix('t')?.parse().ok()?;
    let column = TABLE1.iter().find(|p| p.approach == approach)?;
    column.tasks.get(index.checked_sub(1)?).copied()
}

/// The paper's column of `approach`.
pub fn column(approach: &str) -> Option<&'static PaperApproach> {
    TABLE1.iter().find(|p| p.approach == approach)
}

/// The paper's LOC reuse ratio of `approach` on `task`.
pub fn ratio(task: Task, approach: Approach) -> Option<f64> {
    table1(&approach.to_string(), &task.to_string()).map(|(_, ratio)| ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn averages_are_the_means_of_the_tasks() {
        for column in TABLE1 {
            let mean: f64 = column.tasks.iter().map(|t| t.1).sum::<f64>() / 4.0;
            assert!(
                (mean - column.average).abs() < 0.001,
                "{}",
                column.paper_name
            );
        }
        assert_eq!(table1("classical-bt", "t2"), Some(("Seq, Fal", 0.392)));
        assert_eq!(table1("classical-bt", "t5"), None);
        assert_eq!(table1("demo", "t1"), None);
        assert!(
            TASKS
                .iter()
                .all(|t| table1("classical-bt", &t.to_string()).is_some())
        );
        assert!(evaluated("t1"));
        assert!(!evaluated("t3-online"));
    }
}
