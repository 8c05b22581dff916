//! The contract between the runner and a task implementation, and nothing else: what an
//! implementation receives (the task's knowledge and a robot handle, or for the
//! topic-service approach an executor and its launch parameters, and in both cases the
//! event log through which the runner records its tree's status changes or its topic
//! traffic), and how it reports its progress and its claimed outcome. What the launch and
//! the recording do for every implementation alike is here too: [`Launch::node_options`]
//! gives a node the launch parameters, [`EventLog::observe_tree`] and
//! [`EventLog::tap`] attach the recording to a tree or an executor.

use std::cell::RefCell;
use std::rc::Rc;

use serde_json::json;
use sim::{KnownMap, ModelParams, RobotInterface};
use topic_service::{Executor, NodeOptions, ParameterValue};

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

/// One recorded event of an implementation: a stream name (`bt` for status changes,
/// `topics` for topic traffic) and its JSON payload.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// The stream, recorded as `/events/<stream>`.
    pub stream: &'static str,
    /// The payload.
    pub data: serde_json::Value,
}

/// The log an implementation writes its events to; the runner attaches the recorder by
/// handing out a recording log, drains it after every step and records the events at the
/// current simulation time. A log that is not recording drops what is pushed. Clones
/// share the same log.
#[derive(Debug, Clone, Default)]
pub struct EventLog(Option<Rc<RefCell<Vec<Event>>>>);

impl EventLog {
    /// A log that keeps its events until they are drained.
    pub fn recording() -> Self {
        EventLog(Some(Rc::default()))
    }

    /// Whether pushed events are kept (an implementation may skip building them if not).
    pub fn is_recording(&self) -> bool {
        self.0.is_some()
    }

    /// Appends an event.
    pub fn push(&self, stream: &'static str, data: serde_json::Value) {
        if let Some(events) = &self.0 {
            events.borrow_mut().push(Event { stream, data });
        }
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
        self.0
            .as_ref()
            .map(|events| std::mem::take(&mut *events.borrow_mut()))
            .unwrap_or_default()
    }
}

/// A task implementation, whatever its approach. It ticks its own tree or spins its own
/// executor in [`Implementation::step`]; the runner never calls the engine itself.
pub trait Implementation {
    /// Runs one control period's worth of the implementation (10 Hz of simulated time),
    /// after the runner advanced the simulator.
    fn step(&mut self) -> Progress;
}
