//! The contract between the runner and a task implementation, and nothing else: what an
//! implementation receives (the task's knowledge, a robot handle and a tree factory on the
//! runner's clock, or for the topic-service approach an executor and its launch
//! parameters, and in both cases the event log through which the runner records its
//! decisions and its tree's status changes or its topic traffic), and what it hands back:
//! a built tree with where its failure reason is and how it claims its outcome
//! ([`TreeImplementation`]), or its launched nodes with how they report their progress
//! ([`NodesImplementation`]). The runner owns the loop that ticks the tree or spins the
//! executor, as BehaviorTree.CPP's `tickWhileRunning` and ROS's `spin` keep theirs in the
//! framework: no implementation has one. What the launch and the recording do for every
//! implementation alike is here too: [`Launch::node`] creates a node with the launch
//! parameters, [`EventLog::decide`] records a [`Decision`], [`EventLog::observe_tree`]
//! and [`EventLog::tap`] attach the recording to a tree or an executor.

use std::any::Any;
use std::cell::RefCell;
use std::rc::Rc;

use classical_bt::{ManualClock, Tree};
use serde::{Deserialize, Serialize};
use serde_json::json;
use sim::{KnownMap, ModelParams, RobotInterface};
use topic_service::{Executor, Node, NodeOptions, ParameterValue};

/// What an implementation may know before it starts, the same for all three approaches.
#[derive(Debug, Clone, PartialEq)]
pub struct Knowledge {
    /// The map as the task allows it to be known (walls, areas, passages; the targets'
    /// positions only in task 1).
    pub map: KnownMap,
    /// The simulator's exported model parameters (robot, sensors, evasive target).
    pub params: ModelParams,
    /// The episode's seed, from which an implementation derives its own random streams.
    pub seed: u64,
}

/// The robot as a behavior-tree implementation sees it: the simulator behind the robot
/// interface only (never its ground truth), shared by every leaf that reads or drives it.
/// The runner advances the simulator between two steps of the implementation; a leaf
/// borrows the handle only while it reads or commands.
pub type Robot = Rc<RefCell<dyn RobotInterface>>;

/// What a topic-service implementation receives instead (as a ROS launch file gives its
/// nodes): the executor in which the simulator's bridge already publishes the sensors,
/// subscribes to `/cmd_vel` and latches the map (see `sim::bridge`), and the parameters
/// its nodes are launched with (the model parameters and the seed, see
/// `sim::bridge::map_server::launch_parameters`).
#[derive(Debug)]
pub struct Launch {
    /// The executor the implementation creates its nodes in and spins.
    pub executor: Executor,
    /// Parameter overrides for every node, by name.
    pub parameters: Vec<(String, ParameterValue)>,
}

impl Launch {
    /// Creates the node `name` in the executor with [`Launch::node_options`].
    pub fn node(&self, name: &str) -> Result<Node, String> {
        self.executor
            .create_node_with_options(name, self.node_options())
            .map_err(|e| format!("creating node {name}: {e}"))
    }

    /// The options every node is created with: the launch parameters as its parameter
    /// overrides, as a launch file's `parameters` entry gives them (the node declares the
    /// ones it reads).
    pub fn node_options(&self) -> NodeOptions {
        self.parameters
            .iter()
            .fold(NodeOptions::new(), |o, (k, v)| {
                o.parameter_override(k, v.clone())
            })
    }
}

/// What an implementation claims it achieved when it finishes; the runner judges the claim
/// against ground truth.
#[derive(Debug, Clone, PartialEq)]
pub enum Claim {
    /// Nothing beyond being done (the task's goal is judged from ground truth alone).
    Done,
    /// The targets visited, by name, in visiting order (task 1).
    VisitOrder(Vec<String>),
    /// The area declared to hold the target (task 3).
    Area(String),
}

/// Where an implementation stands after one control period.
#[derive(Debug, Clone, PartialEq)]
pub enum Progress {
    /// Still working: step again after the next control period.
    Running,
    /// Finished, claiming this outcome.
    Finished(Claim),
    /// Gave up, with the reason.
    Failed(String),
}

/// One decision of an implementation, in the schema all approaches share (the decision
/// trace): what an equivalence test compares approach against approach, and what the
/// recording keeps on its own channel (`/events/decisions`) with the simulated time of the
/// control period in which it was taken.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Decision {
    /// A plan was computed: which planner, and how many operators (or moves) it holds.
    Plan {
        /// The planner (`tour`, `policy`, `despot`).
        planner: String,
        /// The plan's size.
        size: usize,
    },
    /// An operator or goal was dispatched to the acting part, with its arguments.
    Dispatch {
        /// The operator's name.
        operator: String,
        /// Its arguments.
        args: serde_json::Value,
    },
    /// An operator or goal finished (a move or a declaration; a look's end is
    /// [`Decision::LookFinished`]).
    Finished {
        /// The operator's name.
        operator: String,
        /// Its arguments.
        args: serde_json::Value,
    },
    /// A reactive rule fired (took over the robot) or released it.
    Rule {
        /// The rule, by the name of the behaviour it runs.
        rule: String,
        /// Fired (`true`) or released (`false`).
        fired: bool,
    },
    /// A look (a sensing operator) started.
    LookStarted {
        /// Where, or what, it looks at.
        look: String,
    },
    /// A look finished, with its outcome (the observation).
    LookFinished {
        /// Where, or what, it looked at.
        look: String,
        /// The observation it made.
        outcome: String,
    },
    /// A move was chosen.
    Move {
        /// The move's arguments (direction, the cell and reading it was planned on).
        args: serde_json::Value,
    },
}

/// One recorded event of an implementation: a stream name (`bt` for status changes,
/// `topics` for topic traffic) and its JSON payload.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// The stream, recorded as `/events/<stream>`.
    pub stream: &'static str,
    /// The payload.
    pub data: serde_json::Value,
}

/// The log an implementation writes its decisions and events to; the runner drains it
/// after every step and stamps what it took with the current simulation time. Decisions
/// are always kept (they go into the episode's result); other events only by a recording
/// log (the runner attaches the recorder by handing out one), and a log that is not
/// recording drops them. Clones share the same log.
#[derive(Debug, Clone, Default)]
pub struct EventLog {
    events: Option<Rc<RefCell<Vec<Event>>>>,
    decisions: Rc<RefCell<Decisions>>,
}

/// The decisions logged since the last drain, and the reactive rule that holds the robot.
#[derive(Debug, Default)]
struct Decisions {
    taken: Vec<Decision>,
    rule: Option<String>,
}

impl EventLog {
    /// A log that keeps its events until they are drained.
    pub fn recording() -> Self {
        EventLog {
            events: Some(Rc::default()),
            ..EventLog::default()
        }
    }

    /// Whether pushed events are kept (an implementation may skip building them if not).
    pub fn is_recording(&self) -> bool {
        self.events.is_some()
    }

    /// Appends an event.
    pub fn push(&self, stream: &'static str, data: serde_json::Value) {
        if let Some(events) = &self.events {
            events.borrow_mut().push(Event { stream, data });
        }
    }

    /// Records a decision.
    pub fn decide(&self, decision: Decision) {
        self.decisions.borrow_mut().taken.push(decision);
    }

    /// Records that the reactive rule `rule` holds the robot in this control period: when
    /// another rule held it, that one's release and then this one's firing
    /// ([`Decision::Rule`]); nothing when it already held it. The order does not depend on
    /// the order in which a framework halts and starts its behaviours.
    pub fn rule_holds(&self, rule: &str) {
        let mut decisions = self.decisions.borrow_mut();
        if decisions.rule.as_deref() == Some(rule) {
            return;
        }
        if let Some(released) = decisions.rule.replace(rule.to_owned()) {
            decisions.taken.push(Decision::Rule {
                rule: released,
                fired: false,
            });
        }
        decisions.taken.push(Decision::Rule {
            rule: rule.to_owned(),
            fired: true,
        });
    }

    /// Takes the decisions logged since the last call.
    pub fn drain_decisions(&self) -> Vec<Decision> {
        std::mem::take(&mut self.decisions.borrow_mut().taken)
    }

    /// Logs every status change of `tree` as a `bt` event: the node's path, the status it
    /// left and the one it entered (only while recording).
    pub fn observe_tree(&self, tree: &mut classical_bt::Tree) {
        if !self.is_recording() {
            return;
        }
        let log = self.clone();
        tree.set_observer(move |change| {
            log.push(
                "bt",
                json!({
                    "path": change.path,
                    "from": change.previous.to_string(),
                    "to": change.current.to_string(),
                }),
            )
        });
    }

    /// Logs every message `executor` carries as a `topics` event: its topic, type and
    /// sending node (only while recording).
    pub fn tap(&self, executor: &Executor) {
        if !self.is_recording() {
            return;
        }
        let log = self.clone();
        executor.set_tap(move |record| {
            log.push(
                "topics",
                json!({
                    "topic": record.topic,
                    "type": record.type_name,
                    "node": record.node,
                }),
            )
        });
    }

    /// Takes the events logged since the last call.
    pub fn drain(&self) -> Vec<Event> {
        self.events
            .as_ref()
            .map(|events| std::mem::take(&mut *events.borrow_mut()))
            .unwrap_or_default()
    }
}

/// What a behavior-tree implementation is built from: the task's knowledge, the robot
/// handle, the event log, and the clock the runner advances to simulated time before
/// every tick (the implementation's factory runs its timed nodes on it).
#[derive(Clone)]
pub struct TreeSetup {
    /// What the implementation may know.
    pub knowledge: Knowledge,
    /// The robot.
    pub robot: Robot,
    /// Where its decisions and its tree's status changes go.
    pub log: EventLog,
    /// The clock the runner advances to the robot's time before every tick.
    pub clock: ManualClock,
}

impl std::fmt::Debug for TreeSetup {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TreeSetup")
            .field("knowledge", &self.knowledge)
            .finish_non_exhaustive()
    }
}

impl TreeSetup {
    /// The setup of an implementation ticked on `clock`.
    pub fn new(knowledge: Knowledge, robot: Robot, log: EventLog, clock: ManualClock) -> Self {
        TreeSetup {
            knowledge,
            robot,
            log,
            clock,
        }
    }
}

/// Where a tree's failure reason is found when the tree fails (a status carries none).
#[derive(Debug, Clone)]
pub enum FailureReason {
    /// In a blackboard entry of the root scope that a failing leaf writes (classical-bt).
    Entry(&'static str),
    /// Where the framework's failure observer put it (structural-bt's `on_failure`).
    Observed(Rc<RefCell<Option<String>>>),
}

/// How a tree implementation claims its outcome once its tree succeeded (or says why it
/// cannot).
pub type ClaimHook = Box<dyn FnMut(&mut Tree) -> Result<Claim, String>>;

/// What a behavior-tree implementation hands the runner, which ticks the tree once per
/// control period: the tree (with the leaves' state it owns), where its failure reason is,
/// and the claim it makes when the tree succeeds.
pub struct TreeImplementation {
    /// The built tree.
    pub tree: Tree,
    /// Where the failure reason is.
    pub failure: FailureReason,
    /// The claimed outcome once the tree succeeded (or why it cannot be claimed).
    pub claim: ClaimHook,
}

impl std::fmt::Debug for TreeImplementation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TreeImplementation")
            .field("status", &self.tree.status())
            .field("failure", &self.failure)
            .finish_non_exhaustive()
    }
}

/// What a topic-service implementation hands the runner, which spins the executor once per
/// control period: its nodes and their parts (kept alive as long as the run lasts, as a
/// launch keeps its processes), and how the nodes report where the task stands.
pub struct NodesImplementation {
    /// The nodes, their publishers, subscriptions, services, actions and timers.
    pub nodes: Box<dyn Any>,
    /// Where the task stands after a spin.
    pub progress: Box<dyn FnMut() -> Progress>,
}

impl std::fmt::Debug for NodesImplementation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NodesImplementation")
            .finish_non_exhaustive()
    }
}
