//! What the task tests share: an episode of a task (or of a variant of one), the three
//! approaches' episodes of one seed, and where the other two approaches' decisions part from the classical-bt
//! implementation's ([`tasks::parting`], the rule the report's decision agreement uses).

use tasks::runner::{RunOptions, RunResult, run};
use tasks::{Approach, TaskId};

/// The episode of `task` with `approach` on `seed`.
pub fn episode(
    task: impl Into<TaskId>,
    approach: Approach,
    seed: u64,
    options: &RunOptions,
) -> RunResult {
    run(task, approach, seed, options).expect("the episode runs")
}

/// The episodes of the three approaches on `seed`, in [`Approach::ALL`] order.
pub fn the_three(task: impl Into<TaskId>, seed: u64) -> [RunResult; 3] {
    let task = task.into();
    Approach::ALL.map(|approach| episode(task, approach, seed, &RunOptions::default()))
}

/// Where the topic-service and the structural-bt implementations' decisions (in this order)
/// part from the classical-bt implementation's, `None` where they are the same.
pub fn partings(
    task: impl Into<TaskId>,
    [topic, classical, structural]: &[RunResult; 3],
) -> [Option<f64>; 2] {
    let task = task.into();
    [topic, structural]
        .map(|other| tasks::parting(task, other.approach, &classical.decisions, &other.decisions))
}
