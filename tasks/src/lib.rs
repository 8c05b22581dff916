//! The experiment's robot tasks (paper section 6.1), each a scenario with its three
//! implementations side by side, and the runner that plays an episode.
//!
//! - [`interface`]: the contract between the runner and an implementation (the only code
//!   the implementations share besides each task's `domain.rs`, [`common`], `planning` and
//!   `sim`).
//! - [`common`]: task code several tasks' domains and implementations share.
//! - [`scenario`]: what the runner needs of a task's scenario.
//! - [`runner`]: one episode of a task with one approach ([`runner::run`]).
//! - `tN_*/`: one folder per task: `mod.rs` the scenario, `domain.rs` the models the three
//!   implementations share, then `topic_service.rs`, `classical_bt.rs` (with its tree XML)
//!   and `structural_bt.rs`; a task's variants ([`variant`]) in subfolders
//!   (`t3_exploration/online/`, `t4_chasing/greedy/`), the same four files each.
//!
//! ```no_run
//! use tasks::runner::{RunOptions, run};
//! use tasks::{Approach, Task};
//!
//! let result = run(Task::T1, Approach::StructuralBt, 7, &RunOptions::default()).unwrap();
//! println!("{}", result.to_json());
//! ```
#![deny(missing_docs)]

pub mod common;
pub mod interface;
pub mod runner;
pub mod scenario;
pub mod t1_navigation;
pub mod t2_searching;
pub mod t3_exploration;
pub mod t4_chasing;
pub mod t5_patrol;
pub mod variant;

use std::fmt;
use std::str::FromStr;

use interface::{EventLog, Launch, NodesImplementation, TreeImplementation, TreeSetup};
use runner::RunError;
use scenario::{Scenario, SetupError};
pub use variant::{TaskId, Variant};

/// The tasks: the paper's four and the hybrid paradigm's fifth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Task {
    /// Target navigation (hierarchical).
    T1,
    /// Target searching (reactive).
    T2,
    /// Target exploration (offline probabilistic).
    T3,
    /// Target chasing (online probabilistic).
    T4,
    /// Patrol with interruptions (hybrid).
    T5,
}

impl Task {
    /// All tasks, in order.
    pub const ALL: [Task; 5] = [Task::T1, Task::T2, Task::T3, Task::T4, Task::T5];
    /// The tasks the paper evaluated (section 6.1), which its figures compare with.
    pub const PAPER: [Task; 4] = [Task::T1, Task::T2, Task::T3, Task::T4];
}

/// The three approaches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Approach {
    /// ROS 2-style nodes, topics, services and actions (`topic_service`).
    TopicService,
    /// One behavior tree of stock nodes with task-written leaves (`classical_bt`).
    ClassicalBt,
    /// Compositions of S-P, P-A/S and S-A structures (`structural_bt`).
    StructuralBt,
}

impl Approach {
    /// All approaches, in order.
    pub const ALL: [Approach; 3] = [
        Approach::TopicService,
        Approach::ClassicalBt,
        Approach::StructuralBt,
    ];
}

/// An unknown task or approach name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} {name:?} (expected one of: {expected})")]
pub struct UnknownName {
    /// `task` or `approach`.
    pub what: &'static str,
    /// The name given.
    pub name: String,
    /// The names accepted.
    pub expected: &'static str,
}

impl fmt::Display for Task {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Task::T1 => "t1",
            Task::T2 => "t2",
            Task::T3 => "t3",
            Task::T4 => "t4",
            Task::T5 => "t5",
        })
    }
}

impl FromStr for Task {
    type Err = UnknownName;

    fn from_str(s: &str) -> Result<Task, UnknownName> {
        Task::ALL
            .into_iter()
            .find(|t| t.to_string() == s)
            .ok_or_else(|| UnknownName {
                what: "task",
                name: s.to_owned(),
                expected: "t1, t2, t3, t4, t5",
            })
    }
}

impl fmt::Display for Approach {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Approach::TopicService => "topic-service",
            Approach::ClassicalBt => "classical-bt",
            Approach::StructuralBt => "structural-bt",
        })
    }
}

impl FromStr for Approach {
    type Err = UnknownName;

    fn from_str(s: &str) -> Result<Approach, UnknownName> {
        Approach::ALL
            .into_iter()
            .find(|a| a.to_string() == s)
            .ok_or_else(|| UnknownName {
                what: "approach",
                name: s.to_owned(),
                expected: "topic-service, classical-bt, structural-bt",
            })
    }
}

/// The scenario of `task` for `seed`.
pub fn scenario(task: Task, seed: u64) -> Result<Box<dyn Scenario>, RunError> {
    match task {
        Task::T1 => Ok(Box::new(t1_navigation::Navigation::new(seed)?)),
        Task::T2 => Ok(Box::new(t2_searching::Searching::new(seed)?)),
        Task::T3 => Ok(Box::new(t3_exploration::Exploration::new(seed)?)),
        Task::T4 => Ok(Box::new(t4_chasing::Chasing::new(seed)?)),
        Task::T5 => Ok(Box::new(t5_patrol::Patrol::new(seed)?)),
    }
}

/// Reference figures of the episode of `task` and `seed` that no implementation computes,
/// set beside an implementation's metrics by the report: for task 4 the greedy chase's
/// catch time on the same seed (`greedy_time_to_catch`, from [`t4_chasing::driver`], `null`
/// when the greedy chase does not catch the target); an empty object for the other tasks
/// (task 1's optimal tour is in its scenario's own metrics).
pub fn reference_metrics(task: Task, seed: u64) -> Result<serde_json::Value, SetupError> {
    Ok(match task {
        Task::T4 => {
            let greedy = t4_chasing::driver::drive(seed, t4_chasing::driver::Chooser::Greedy)?;
            serde_json::json!({ "greedy_time_to_catch": greedy.time_to_catch })
        }
        Task::T1 | Task::T2 | Task::T3 | Task::T5 => serde_json::json!({}),
    })
}

/// How many seconds the `i`-th decision of `approach` may lie from the `i`-th decision of
/// the classical-bt implementation of `task` for the two to count as the same decision (the
/// equivalence tests and the report's decision agreement use it): one control period, but
/// for the structural-bt implementations of the tasks whose P-A/S structure executes a
/// sequence of operators (t1's tour, t3's policy graph). A P-A/S structure executes one plan
/// step per tick, so it starts each operator, and each stage of one, on the tick after its
/// predecessor succeeded, where the classical tree and the topic-service dispatcher start it
/// in the same period; the lag adds up along the plan (and a t3 look that starts later can
/// wait for its look period's next frame). Over seeds 0..50 it stays under 1.2 s in t1 and
/// 2.2 s in t3 (docs/results.md, issue 25), bounded here by 1.5 s and 2.5 s. In t4 the
/// structure takes one step per move, as the classical tree does, and in t2 there is none.
/// A variant's decisions may lag as its task's: t3-online's structural-bt implementation
/// starts each operator's stages a tick apart too, and its online paradigm senses and
/// plans an operator on the tick after its predecessor ended (2.2 s at most over seeds
/// 0..50, docs/results.md, issue 29, "variants").
pub fn decision_lag(task: impl Into<TaskId>, approach: Approach) -> f64 {
    match (task.into().task(), approach) {
        (Task::T1, Approach::StructuralBt) => 1.5,
        (Task::T3, Approach::StructuralBt) => 2.5,
        _ => 1.0 / sim::ModelParams::default().control_rate,
    }
}

/// Where the decisions of `approach` on an episode of `task` first part from those of the
/// classical-bt implementation on the same seed ([`runner::divergence`] within
/// [`decision_lag`]), `None` when they are the same decisions.
pub fn parting(
    task: impl Into<TaskId>,
    approach: Approach,
    classical: &[runner::TimedDecision],
    decisions: &[runner::TimedDecision],
) -> Option<f64> {
    let lag = decision_lag(task, approach);
    runner::divergence(classical, decisions, |_| lag)
}

/// Builds a behavior-tree implementation of `task` from `setup`, as the runner does (the
/// harness builds them to check their tree files against the node models of their
/// factories).
pub fn build_bt(
    task: impl Into<TaskId>,
    approach: Approach,
    setup: &TreeSetup,
) -> Result<TreeImplementation, String> {
    let task = match task.into() {
        TaskId::Task(task) => task,
        TaskId::Variant(variant) => return variant::build_bt(variant, approach, setup),
    };
    match (task, approach) {
        (Task::T1, Approach::ClassicalBt) => t1_navigation::classical_bt::build(setup),
        (Task::T1, Approach::StructuralBt) => t1_navigation::structural_bt::build(setup),
        (Task::T2, Approach::ClassicalBt) => t2_searching::classical_bt::build(setup),
        (Task::T2, Approach::StructuralBt) => t2_searching::structural_bt::build(setup),
        (Task::T3, Approach::ClassicalBt) => t3_exploration::classical_bt::build(setup),
        (Task::T3, Approach::StructuralBt) => t3_exploration::structural_bt::build(setup),
        (Task::T4, Approach::ClassicalBt) => t4_chasing::classical_bt::build(setup),
        (Task::T4, Approach::StructuralBt) => t4_chasing::structural_bt::build(setup),
        (Task::T5, Approach::ClassicalBt) => t5_patrol::classical_bt::build(setup),
        (Task::T5, Approach::StructuralBt) => t5_patrol::structural_bt::build(setup),
        (_, Approach::TopicService) => Err(format!("{approach} is not a behavior-tree approach")),
    }
}

/// Launches the topic-service implementation of `task` in the launch's executor.
fn build_ros(
    task: impl Into<TaskId>,
    launch: &Launch,
    log: EventLog,
) -> Result<NodesImplementation, String> {
    let task = match task.into() {
        TaskId::Task(task) => task,
        TaskId::Variant(variant) => return variant::build_ros(variant, launch, log),
    };
    match task {
        Task::T1 => t1_navigation::topic_service::launch(launch, log),
        Task::T2 => t2_searching::topic_service::launch(launch, log),
        Task::T3 => t3_exploration::topic_service::launch(launch, log),
        Task::T4 => t4_chasing::topic_service::launch(launch, log),
        Task::T5 => t5_patrol::topic_service::launch(launch, log),
    }
}
