//! Variants of a task: the same scenario solved by another planner or paradigm, each its own
//! three implementations in a folder of the task it varies (`tN_*/<variant>/`), derived
//! from that task's implementations with the smallest change that makes the switch (what
//! the change-cost measure counts). A [`Variant`] names one; a [`TaskId`] names what an
//! episode runs: a task, or a variant of one (`t3`, `t3-online`).

use std::fmt;
use std::str::FromStr;

use crate::interface::{EventLog, Launch, NodesImplementation, TreeImplementation, TreeSetup};
use crate::{Approach, Task, t3_exploration, t4_chasing};

/// The variants, each of one task.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Variant {
    /// Task 3 planned online: DESPOT on the exploration POMDP, replanning after each
    /// operator, instead of the offline policy graph (`t3_exploration/online/`).
    Online,
    /// Task 4 with the greedy chase rule in place of DESPOT (`t4_chasing/greedy/`).
    Greedy,
}

impl Variant {
    /// All variants, in order.
    pub const ALL: [Variant; 2] = [Variant::Online, Variant::Greedy];

    /// The task it varies.
    pub fn task(self) -> Task {
        match self {
            Variant::Online => Task::T3,
            Variant::Greedy => Task::T4,
        }
    }

    /// Its name on the command line (`--variant online`).
    pub fn name(self) -> &'static str {
        match self {
            Variant::Online => "online",
            Variant::Greedy => "greedy",
        }
    }

    /// The variant of `task` called `name`; an unknown name, or a variant of another task,
    /// is an error naming the variants `task` has.
    pub fn of(task: Task, name: &str) -> Result<Variant, UnknownVariant> {
        Variant::ALL
            .into_iter()
            .find(|v| v.task() == task && v.name() == name)
            .ok_or_else(|| UnknownVariant {
                task,
                name: name.to_owned(),
            })
    }
}

/// A variant name that `task` does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("task {task} has no variant {name:?} ({})", valid(*task))]
pub struct UnknownVariant {
    /// The task.
    pub task: Task,
    /// The name given.
    pub name: String,
}

/// The variants `task` has, as the error message names them.
fn valid(task: Task) -> String {
    let names: Vec<String> = Variant::ALL
        .into_iter()
        .filter(|v| v.task() == task)
        .map(|v| format!("{:?}", v.name()))
        .collect();
    match names.as_slice() {
        [] => "it has none".to_owned(),
        _ => format!("expected one of: {}", names.join(", ")),
    }
}

/// What an episode runs: a task's own implementations or a variant's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum TaskId {
    /// The task itself.
    Task(Task),
    /// A variant of a task.
    Variant(Variant),
}

impl TaskId {
    /// Every task, then every variant.
    pub fn all() -> Vec<TaskId> {
        let tasks = Task::ALL.into_iter().map(TaskId::Task);
        tasks.chain(Variant::ALL.map(TaskId::Variant)).collect()
    }

    /// The task (the one a variant varies): its scenario is the episode's.
    pub fn task(self) -> Task {
        match self {
            TaskId::Task(task) => task,
            TaskId::Variant(variant) => variant.task(),
        }
    }

    /// The variant, if it is one.
    pub fn variant(self) -> Option<Variant> {
        match self {
            TaskId::Task(_) => None,
            TaskId::Variant(variant) => Some(variant),
        }
    }

    /// The id of `task` with the variant named `variant` (none: the task itself).
    pub fn of(task: Task, variant: Option<&str>) -> Result<TaskId, UnknownVariant> {
        match variant {
            None => Ok(TaskId::Task(task)),
            Some(name) => Variant::of(task, name).map(TaskId::Variant),
        }
    }
}

impl From<Task> for TaskId {
    fn from(task: Task) -> TaskId {
        TaskId::Task(task)
    }
}

impl From<Variant> for TaskId {
    fn from(variant: Variant) -> TaskId {
        TaskId::Variant(variant)
    }
}

/// `t3`, or `t3-online` for a variant (the id of its `[[task]]` in `reuse.toml`).
impl fmt::Display for TaskId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TaskId::Task(task) => write!(f, "{task}"),
            TaskId::Variant(variant) => write!(f, "{}-{}", variant.task(), variant.name()),
        }
    }
}

/// An id that names no task or variant.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum UnknownTaskId {
    /// The task part is unknown.
    #[error(transparent)]
    Task(#[from] crate::UnknownName),
    /// The task has no such variant.
    #[error(transparent)]
    Variant(#[from] UnknownVariant),
}

impl FromStr for TaskId {
    type Err = UnknownTaskId;

    fn from_str(s: &str) -> Result<TaskId, UnknownTaskId> {
        let (task, variant) = match s.split_once('-') {
            Some((task, variant)) => (task, Some(variant)),
            None => (s, None),
        };
        Ok(TaskId::of(task.parse()?, variant)?)
    }
}

/// Builds a behavior-tree implementation of `variant` from `setup` (see [`crate::build_bt`]).
pub fn build_bt(
    variant: Variant,
    approach: Approach,
    setup: &TreeSetup,
) -> Result<TreeImplementation, String> {
    match (variant, approach) {
        (Variant::Online, Approach::ClassicalBt) => {
            t3_exploration::online::classical_bt::build(setup)
        }
        (Variant::Online, Approach::StructuralBt) => {
            t3_exploration::online::structural_bt::build(setup)
        }
        (Variant::Greedy, Approach::ClassicalBt) => t4_chasing::greedy::classical_bt::build(setup),
        (Variant::Greedy, Approach::StructuralBt) => {
            t4_chasing::greedy::structural_bt::build(setup)
        }
        (_, Approach::TopicService) => Err(format!("{approach} is not a behavior-tree approach")),
    }
}

/// Launches the topic-service implementation of `variant` in the launch's executor.
pub fn build_ros(
    variant: Variant,
    launch: &Launch,
    log: EventLog,
) -> Result<NodesImplementation, String> {
    match variant {
        Variant::Online => t3_exploration::online::topic_service::launch(launch, log),
        Variant::Greedy => t4_chasing::greedy::topic_service::launch(launch, log),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_and_name_the_valid_variants() {
        for id in TaskId::all() {
            assert_eq!(id.to_string().parse::<TaskId>(), Ok(id));
        }
        assert_eq!(TaskId::Variant(Variant::Online).to_string(), "t3-online");
        assert_eq!(TaskId::Variant(Variant::Greedy).task(), Task::T4);
        let wrong = Variant::of(Task::T4, "online").unwrap_err().to_string();
        assert!(wrong.contains("expected one of: \"greedy\""), "{wrong}");
        let none = Variant::of(Task::T1, "online").unwrap_err().to_string();
        assert!(
            none.contains("task t1 has no variant") && none.contains("none"),
            "{none}"
        );
        assert!("t9-online".parse::<TaskId>().is_err());
        assert!("t3-offline".parse::<TaskId>().is_err());
    }
}
