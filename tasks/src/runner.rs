//! The runner: plays one episode of a task with one approach. It sets up the scenario's
//! world, builds the implementation from what the contract gives it (knowledge and robot
//! handle, or the ROS bridge's executor and launch parameters), then per control period
//! calls the implementation's step and advances the simulator one control period (10 Hz),
//! letting the scenario observe the ground truth after every physics step. The episode
//! ends when the implementation finishes or gives up, or at the time limit; the runner
//! then judges it: the implementation's failure or the time limit, else the scenario's
//! judgement of the claimed outcome, and any collision, each a reason of failure.
//!
//! The runner owns the implementation's loop ([`Stepper`]): for a tree, it advances the
//! factory's clock to the robot's time, ticks the tree once, and maps the status to
//! progress (the claim on success, the failure reason on failure); for nodes, it spins the
//! executor until no callback is ready and asks the nodes where they stand.
//!
//! Every episode keeps the implementation's decisions ([`Decision`]) with the simulated
//! time of the control period that took them, in its result and, with recording on, on the
//! MCAP channel `/events/decisions`. With recording on, the MCAP also holds the simulator's
//! channels, the commands, and the implementation's other events (tree status changes on
//! `/events/bt`, topic traffic on `/events/topics`). In-process runs are deterministic: the same task, approach and seed
//! give the same result and the same recording, bit for bit. Over DDS the run is paced at
//! real time and is not.

use std::cell::RefCell;
use std::io::Cursor;
use std::rc::Rc;
use std::time::{Duration, Instant};

use classical_bt::{Clock, ManualClock, Status, Tree};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use sim::bridge::RosBridge;
use sim::bridge::map_server::{MapServer, launch_parameters};
use sim::{FaultPlan, Recorder, Sim, SimError, Trace, World};
use topic_service::{Executor, Transport};

use crate::interface::{
    Claim, Decision, EventLog, FailureReason, Launch, NodesImplementation, Progress, Robot,
    TreeImplementation, TreeSetup,
};
use crate::scenario::{Scenario, SetupError};
use crate::{Approach, Task, TaskId, Variant};

/// The episode JSON lists the decisions when there are at most this many, else gives their
/// count and digest.
const LISTED_DECISIONS: usize = 100;

/// How long DDS discovery may take before a run gives up.
const DISCOVERY_TIMEOUT: Duration = Duration::from_secs(20);

/// What to run besides the episode itself.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// The topic-service approach's transport (in-process unless DDS is asked for).
    pub transport: Transport,
    /// Record the episode as MCAP.
    pub record: bool,
    /// Keep the ground-truth trace (for a plot).
    pub trace: bool,
    /// Faults injected into the episode.
    pub faults: FaultPlan,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            transport: Transport::InProcess,
            record: false,
            trace: false,
            faults: FaultPlan::none(),
        }
    }
}

/// Why an episode could not be run at all (a failed episode is a [`RunResult`]).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Only the topic-service approach runs over DDS.
    #[error("--transport dds is for the topic-service approach only, not {0}")]
    TransportNotSupported(Approach),
    /// The scenario could not set up its episode.
    #[error("setting up the scenario: {0}")]
    Setup(#[from] SetupError),
    /// The simulator or its recorder failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The ROS bridge or the executor failed.
    #[error("ROS: {0}")]
    Ros(#[from] topic_service::Error),
    /// The implementation could not be built.
    #[error("building the {approach} implementation: {reason}")]
    Build {
        /// The approach.
        approach: Approach,
        /// Why.
        reason: String,
    },
}

/// The outcome of one episode.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The task.
    pub task: Task,
    /// The variant of the task the episode ran, if it ran one.
    pub variant: Option<Variant>,
    /// The approach.
    pub approach: Approach,
    /// The seed.
    pub seed: u64,
    /// Whether the task was achieved.
    pub success: bool,
    /// Why not, when it was not.
    pub reason: Option<String>,
    /// Simulated time at the end, seconds.
    pub sim_time: f64,
    /// Collision events (each new contact counts once).
    pub collisions: u32,
    /// The task's own figures (a JSON object).
    pub metrics: Value,
    /// The implementation's decisions, in the order it took them.
    pub decisions: Vec<TimedDecision>,
    /// The MCAP recording, when asked for.
    pub recording: Option<Vec<u8>>,
    /// The ground-truth trace, when asked for.
    pub trace: Option<Trace>,
    /// The episode's world (with the seed's placements).
    pub world: World,
}

impl RunResult {
    /// What the episode ran: the task, or its variant.
    pub fn id(&self) -> TaskId {
        self.variant
            .map_or(TaskId::Task(self.task), TaskId::Variant)
    }

    /// The result as the one JSON object `harness run` prints (`variant` only for a
    /// variant's episode).
    pub fn to_json(&self) -> Value {
        let mut value = json!({
            "task": self.task.to_string(),
            "approach": self.approach.to_string(),
            "seed": self.seed,
            "success": self.success,
            "reason": self.reason,
            "sim_time": self.sim_time,
            "collisions": self.collisions,
            "metrics": self.metrics,
            "decisions": decisions_json(&self.decisions),
        });
        if let Some(variant) = self.variant {
            value["variant"] = json!(variant.name());
        }
        value
    }
}

/// A decision with the simulated time of the control period that took it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimedDecision {
    /// Simulated time, seconds.
    pub time: f64,
    /// The decision.
    pub decision: Decision,
}

/// Where two decision sequences first part: `None` when they hold the same decisions in
/// the same order, the `i`-th of each at most `lag(i)` seconds apart, else the time of the
/// first decision that differs, comes too late or is missing in one of them (the earlier
/// of the two times when both have one).
pub fn divergence(
    a: &[TimedDecision],
    b: &[TimedDecision],
    lag: impl Fn(usize) -> f64,
) -> Option<f64> {
    let parted =
        a.iter().zip(b).enumerate().find(|(i, (x, y))| {
            x.decision != y.decision || (x.time - y.time).abs() > lag(*i) + 1e-9
        });
    match parted {
        Some((_, (x, y))) => Some(x.time.min(y.time)),
        None if a.len() == b.len() => None,
        None => a.get(b.len()).or_else(|| b.get(a.len())).map(|d| d.time),
    }
}

/// The decisions as the episode JSON gives them: the list when it is short, else its
/// count and the FNV-1a digest of its JSON text.
pub fn decisions_json(decisions: &[TimedDecision]) -> Value {
    if decisions.len() <= LISTED_DECISIONS {
        return json!(decisions);
    }
    let text = serde_json::to_string(decisions).unwrap_or_default();
    let digest = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    json!({ "count": decisions.len(), "digest": format!("{digest:016x}") })
}

/// The implementation's loop, owned by the runner.
enum Stepper {
    /// A tree, ticked on a clock that follows the robot's time.
    Tree {
        implementation: Box<TreeImplementation>,
        clock: ManualClock,
        robot: Robot,
    },
    /// Nodes in an executor, spun.
    Nodes {
        implementation: NodesImplementation,
        executor: Executor,
    },
}

impl Stepper {
    /// One control period: tick the tree once or spin the executor until no callback is
    /// ready, then where the implementation stands.
    fn step(&mut self) -> Progress {
        match self {
            Stepper::Tree {
                implementation,
                clock,
                robot,
            } => {
                let now = Duration::from_secs_f64(robot.borrow().time());
                clock.advance(now.saturating_sub(clock.now()));
                let tree: &mut Tree = &mut implementation.tree;
                match tree.tick_once() {
                    Ok(Status::Success) => match (implementation.claim)(tree) {
                        Ok(claim) => Progress::Finished(claim),
                        Err(reason) => Progress::Failed(reason),
                    },
                    Ok(Status::Failure) => Progress::Failed(
                        match &implementation.failure {
                            FailureReason::Entry(key) => tree.blackboard().get::<String>(key).ok(),
                            FailureReason::Observed(reason) => reason.borrow().clone(),
                        }
                        .unwrap_or_else(|| "the tree failed".to_owned()),
                    ),
                    Ok(_) => Progress::Running,
                    Err(e) => Progress::Failed(e.to_string()),
                }
            }
            Stepper::Nodes {
                implementation,
                executor,
            } => match executor.spin_some(usize::MAX) {
                Ok(_) => (implementation.progress)(),
                Err(e) => Progress::Failed(e.to_string()),
            },
        }
    }
}

/// The recorder and trace of an episode, fed after every physics step.
struct Observers {
    recorder: Option<Recorder<Cursor<Vec<u8>>>>,
    trace: Option<Trace>,
    log: EventLog,
    decisions: Vec<TimedDecision>,
}

impl Observers {
    fn new(options: &RunOptions) -> Result<Self, SimError> {
        Ok(Self {
            recorder: options
                .record
                .then(|| Recorder::new(Cursor::new(Vec::new())))
                .transpose()?,
            trace: options.trace.then(Trace::default),
            log: if options.record {
                EventLog::recording()
            } else {
                EventLog::default()
            },
            decisions: Vec::new(),
        })
    }

    fn physics_step(&mut self, sim: &Sim) -> Result<(), SimError> {
        if let Some(recorder) = &mut self.recorder {
            recorder.record_step(sim)?;
        }
        if let Some(trace) = &mut self.trace {
            trace.capture(sim);
        }
        Ok(())
    }

    fn control_step(&mut self, sim: &Sim) -> Result<(), SimError> {
        let events = self.log.drain();
        let taken = self.log.drain_decisions();
        let time = sim.time();
        if let Some(recorder) = &mut self.recorder {
            recorder.record_command(time, sim.last_command())?;
            for event in events {
                recorder.event(event.stream, time, &event.data)?;
            }
            for decision in &taken {
                recorder.event("decisions", time, &json!(decision))?;
            }
        }
        self.decisions.extend(
            taken
                .into_iter()
                .map(|decision| TimedDecision { time, decision }),
        );
        Ok(())
    }
}

/// How the episode ended.
enum End {
    Finished(Claim),
    Failed(String),
    TimeLimit,
}

/// Plays one episode of a task, or of a variant of one (`task` is either).
pub fn run(
    task: impl Into<TaskId>,
    approach: Approach,
    seed: u64,
    options: &RunOptions,
) -> Result<RunResult, RunError> {
    let id = task.into();
    let task = id.task();
    if approach != Approach::TopicService && options.transport != Transport::InProcess {
        return Err(RunError::TransportNotSupported(approach));
    }
    let mut scenario = crate::scenario(task, seed)?;
    let mut config = scenario.config();
    config.faults = options.faults.clone();
    let sim = Rc::new(RefCell::new(Sim::new(scenario.world().clone(), config)?));
    let mut observers = Observers::new(options)?;
    observers.physics_step(&sim.borrow())?;
    scenario.observe(&sim.borrow());
    let knowledge = scenario.knowledge();
    let build_error = |reason| RunError::Build { approach, reason };

    type Advance = Box<dyn FnMut(&mut Sim) -> Result<(), topic_service::Error>>;
    let (mut stepper, mut advance, paced): (Stepper, Advance, _) =
        if approach == Approach::TopicService {
            let executor = Executor::new(options.transport.clone());
            let bridge = RosBridge::new(&executor)?;
            let map_server = MapServer::new(&executor, &knowledge.map)?;
            let paced = !executor.is_in_process();
            let launch = Launch {
                executor,
                parameters: launch_parameters(&knowledge.params, knowledge.seed),
            };
            let implementation =
                crate::build_ros(id, &launch, observers.log.clone()).map_err(build_error)?;
            observers.log.tap(&launch.executor);
            if paced {
                // The implementation's nodes have been discovered once one takes the map
                // (which sensors they read is theirs to choose).
                map_server.wait_for_subscribers(1, DISCOVERY_TIMEOUT)?;
            }
            bridge.publish_all(&sim.borrow())?;
            let advance = move |sim: &mut Sim| {
                let _serving = &map_server;
                bridge.step(sim)
            };
            let stepper = Stepper::Nodes {
                implementation,
                executor: launch.executor,
            };
            (stepper, Box::new(advance), paced.then(Instant::now))
        } else {
            let robot: Robot = sim.clone();
            let clock = ManualClock::new();
            let setup = TreeSetup::new(
                knowledge,
                robot.clone(),
                observers.log.clone(),
                clock.clone(),
            );
            let mut implementation = crate::build_bt(id, approach, &setup).map_err(build_error)?;
            observers.log.observe_tree(&mut implementation.tree);
            let advance = |sim: &mut Sim| {
                sim.step();
                Ok(())
            };
            let stepper = Stepper::Tree {
                implementation: Box::new(implementation),
                clock,
                robot,
            };
            (stepper, Box::new(advance), None)
        };
    let end = play(
        &mut *scenario,
        &sim,
        &mut stepper,
        &mut observers,
        &mut *advance,
        paced,
    )?;
    let sim = sim.borrow();
    let collisions = sim.collisions();
    let judgement = scenario.judge(match &end {
        End::Finished(claim) => Some(claim),
        _ => None,
    });
    let mut reasons: Vec<String> = match end {
        End::Failed(reason) => vec![format!("the implementation gave up: {reason}")],
        End::TimeLimit => vec![format!(
            "the time limit of {} s was reached",
            scenario.time_limit()
        )],
        End::Finished(_) => judgement.reason.into_iter().collect(),
    };
    if collisions > 0 {
        reasons.push(format!("{collisions} collision(s)"));
    }
    let reason = (!reasons.is_empty()).then(|| reasons.join("; "));
    let recording = match observers.recorder {
        Some(recorder) => Some(recorder.finish()?.into_inner()),
        None => None,
    };
    Ok(RunResult {
        task,
        variant: id.variant(),
        approach,
        seed,
        success: reason.is_none(),
        reason,
        sim_time: sim.time(),
        collisions,
        metrics: judgement.metrics,
        decisions: observers.decisions,
        recording,
        trace: observers.trace,
        world: scenario.world().clone(),
    })
}

/// The tree of the behavior-tree implementation of `task` (or of a variant) with
/// `approach`, built as for the episode of `seed` and not yet ticked (to draw it, for
/// example with `classical_bt::xml::to_xml` of its document).
pub fn built_tree(
    task: impl Into<TaskId>,
    approach: Approach,
    seed: u64,
) -> Result<Tree, RunError> {
    let id = task.into();
    let scenario = crate::scenario(id.task(), seed)?;
    let sim = Sim::new(scenario.world().clone(), scenario.config())?;
    let robot: Robot = Rc::new(RefCell::new(sim));
    let setup = TreeSetup::new(
        scenario.knowledge(),
        robot,
        EventLog::default(),
        ManualClock::new(),
    );
    let implementation = crate::build_bt(id, approach, &setup);
    implementation
        .map(|implementation| implementation.tree)
        .map_err(|reason| RunError::Build { approach, reason })
}

/// The episode loop: step the implementation, record, stop on its end or the time limit,
/// else advance the simulator one control period with `advance` (one physics step per
/// call). With `paced_since`, each control period waits for its real-time deadline.
fn play(
    scenario: &mut dyn Scenario,
    sim: &Rc<RefCell<Sim>>,
    stepper: &mut Stepper,
    observers: &mut Observers,
    advance: &mut dyn FnMut(&mut Sim) -> Result<(), topic_service::Error>,
    paced_since: Option<Instant>,
) -> Result<End, RunError> {
    let steps = sim.borrow().params().steps_per_control();
    loop {
        let progress = stepper.step();
        observers.control_step(&sim.borrow())?;
        match progress {
            Progress::Running => {}
            Progress::Finished(claim) => return Ok(End::Finished(claim)),
            Progress::Failed(reason) => return Ok(End::Failed(reason)),
        }
        if sim.borrow().time() >= scenario.time_limit() {
            return Ok(End::TimeLimit);
        }
        for _ in 0..steps {
            advance(&mut sim.borrow_mut())?;
            let sim = sim.borrow();
            scenario.observe(&sim);
            observers.physics_step(&sim)?;
        }
        if let Some(started) = paced_since {
            let deadline = started + Duration::from_secs_f64(sim.borrow().time());
            if let Some(wait) = deadline.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
    }
}
