//! The velocity-command multiplexer node, ROS 2's `twist_mux`: several `Twist` inputs with
//! priorities and timeouts, `Bool` locks, one output, configured by parameters.

use std::cell::RefCell;
use std::collections::BTreeSet;
use std::rc::Rc;
use std::time::Duration;

use crate::error::{Error, Result};
use crate::msg::Message;
use crate::msg::builtin_interfaces::Time;
use crate::msg::geometry_msgs::Twist;
use crate::msg::std_msgs::Bool;
use crate::node::Node;
use crate::publisher::Publisher;
use crate::qos::Qos;
use crate::subscription::Subscription;
use crate::timer::Timer;

/// An input or a lock as its parameters give it, with the latest message and its receipt
/// time.
#[derive(Debug)]
struct Handle<M> {
    name: String,
    timeout: Duration,
    priority: i64,
    latest: M,
    received: Option<Time>,
}

impl<M> Handle<M> {
    /// Whether no message came within the timeout (never, with timeout zero).
    fn expired(&self, now: Time) -> bool {
        !self.timeout.is_zero() && self.received.is_none_or(|at| now.since(at) > self.timeout)
    }
}

/// The latest state of every input and lock, which the output tick decides from.
#[derive(Debug, Default)]
struct MuxState {
    inputs: Vec<Handle<Twist>>,
    locks: Vec<Handle<bool>>,
    selected: Option<String>,
}

impl MuxState {
    /// The highest priority among the engaged locks (true, or expired), or zero.
    fn lock_priority(&self, now: Time) -> i64 {
        let engaged = self.locks.iter().filter(|l| l.latest || l.expired(now));
        engaged.map(|l| l.priority).max().unwrap_or(0)
    }

    /// The input whose command goes out: the highest priority among those heard, neither
    /// expired nor below the lock priority; on equal priorities the first by name.
    fn select(&self, now: Time) -> Option<&Handle<Twist>> {
        let lock = self.lock_priority(now);
        let open = self.inputs.iter().filter(|i| i.received.is_some());
        let open = open.filter(|i| !i.expired(now) && i.priority >= lock);
        open.rev().max_by_key(|i| i.priority)
    }
}

/// ROS 2's `twist_mux` as a node: one `geometry_msgs/Twist` subscription per input topic, one
/// `std_msgs/Bool` subscription per lock, and the output publisher.
///
/// Parameters (from the node's overrides, as `twist_mux` reads its YAML file):
///
/// - `topics.<name>.topic` (string), `topics.<name>.timeout` (double, seconds; 0 never
///   expires), `topics.<name>.priority` (integer, clamped to 0..=255): one velocity input;
/// - `locks.<name>.topic`, `locks.<name>.timeout`, `locks.<name>.priority`: one lock; a lock
///   is engaged while its latest message is `true` or older than its timeout, and masks the
///   inputs of lower priority;
/// - `output_topic` (string, default `cmd_vel_out`, the topic `twist_mux` publishes and
///   launch files remap), `publish_rate` (double, Hz, default 20).
///
/// Each message is kept with its receipt time on the node's clock. An input not heard yet
/// is never selected; a lock not heard yet is engaged if it has a timeout (its publisher
/// is not alive yet). `twist_mux` instead counts both as a zero message (`false`) received
/// at time zero, which under simulated time starting at zero looks fresh.
///
/// As `twist_mux` does, an input's message is forwarded from its callback when that input
/// has the priority: when it is the input of highest priority that is neither expired nor
/// masked by a lock (on equal priorities the first by name), it goes out at once, in the
/// spin that delivered it. Beside that, and unlike `twist_mux`, an output tick on a timer
/// of `publish_rate` publishes the command of the input that has the priority then, from the
/// latest message of each input and lock and its receipt time, or a zero twist when there
/// is none (`twist_mux` then publishes nothing, and the base's own timeout stops it); so an
/// input that expires, or a lock that engages, stops the robot within one period.
///
/// Within one instant the last command published is the one of the input that has the
/// priority once every message of that instant is in, whatever order the callbacks ran
/// in: a consumer that keeps the latest command (a base applying `/cmd_vel` at its next
/// control step) sees the same command in process or over DDS. Only the commands published
/// before it within that instant depend on the order.
pub struct TwistMux {
    state: Rc<RefCell<MuxState>>,
    _inputs: Vec<Subscription<Twist>>,
    _locks: Vec<Subscription<Bool>>,
    _timer: Timer,
}

impl std::fmt::Debug for TwistMux {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TwistMux")
            .field("state", &self.state)
            .finish()
    }
}

/// Reads the `topic`, `timeout` and `priority` parameters of every `<group>.<name>` the
/// node's overrides name, in the order of the names.
fn handles<M: Default>(node: &Node, group: &str) -> Result<Vec<(String, Handle<M>)>> {
    let overrides = node.override_names();
    let names: BTreeSet<&str> = overrides
        .iter()
        .filter_map(|key| key.strip_prefix(group)?.strip_prefix('.')?.split_once('.'))
        .map(|(name, _)| name)
        .collect();
    let mut handles = Vec::new();
    for name in names {
        let key = |what: &str| format!("{group}.{name}.{what}");
        if let Some(what) = ["topic", "timeout", "priority"]
            .into_iter()
            .find(|what| !overrides.contains(&key(what)))
        {
            return Err(Error::InvalidArgument {
                what: format!("twist_mux: parameter {} is missing", key(what)),
            });
        }
        let topic = node.declare_parameter(&key("topic"), String::new())?;
        let timeout = node.declare_parameter(&key("timeout"), 0.0)?;
        let timeout = Duration::try_from_secs_f64(timeout).map_err(|_| Error::InvalidArgument {
            what: format!(
                "twist_mux: {} must be at least 0 s, not {timeout}",
                key("timeout")
            ),
        })?;
        let priority = node.declare_parameter(&key("priority"), 0_i64)?;
        let handle = Handle {
            name: name.to_owned(),
            timeout,
            priority: priority.clamp(0, 255),
            latest: M::default(),
            received: None,
        };
        handles.push((topic, handle));
    }
    Ok(handles)
}

/// Subscribes to every `<group>.<name>.topic`, keeping the latest value of each message
/// (`value`) with its receipt time in the `handles` of `state`, then calling `received` with
/// the state, the handle's index and the receipt time.
fn subscribe<M: Message, V: Default + 'static>(
    node: &Node,
    state: &Rc<RefCell<MuxState>>,
    group: &str,
    handles_of: fn(&mut MuxState) -> &mut Vec<Handle<V>>,
    value: fn(&M) -> V,
    received: impl Fn(&mut MuxState, usize, Time) + Clone + 'static,
) -> Result<Vec<Subscription<M>>> {
    let mut subscriptions = Vec::new();
    for (topic, handle) in handles::<V>(node, group)? {
        let (clock, sink, received) = (node.clone(), state.clone(), received.clone());
        let at = handles_of(&mut state.borrow_mut()).len();
        subscriptions.push(
            node.create_subscription(&topic, Qos::default(), move |m: &M| {
                let mut state = sink.borrow_mut();
                let now = clock.now();
                let handle = &mut handles_of(&mut state)[at];
                (handle.latest, handle.received) = (value(m), Some(now));
                received(&mut state, at, now);
            })?,
        );
        handles_of(&mut state.borrow_mut()).push(handle);
    }
    Ok(subscriptions)
}

/// Publishes the command of the input that has the priority at `now`, or a zero twist when
/// none has, and records its name as the selected one.
fn publish_selected(state: &mut MuxState, publisher: &Publisher<Twist>, now: Time) {
    let selected = state.select(now);
    let command = selected.map_or_else(Twist::default, |i| i.latest);
    state.selected = selected.map(|i| i.name.clone());
    // A failed publish (the executor shutting down) ends nothing a callback could mend.
    let _ = publisher.publish(&command);
}

impl TwistMux {
    /// Creates the mux's subscriptions, publisher and timer on `node` from its parameters.
    pub fn new(node: &Node) -> Result<TwistMux> {
        let output = node.declare_parameter("output_topic", "cmd_vel_out".to_owned())?;
        let rate = node.declare_parameter("publish_rate", 20.0)?;
        if !(rate > 0.0 && rate.is_finite()) {
            return Err(Error::InvalidArgument {
                what: format!("twist_mux: publish_rate must be above 0 Hz, not {rate}"),
            });
        }
        let state = Rc::new(RefCell::new(MuxState::default()));
        let publisher: Publisher<Twist> = node.create_publisher(&output, Qos::keep_last(1))?;
        let forward = publisher.clone();
        let inputs = subscribe(
            node,
            &state,
            "topics",
            |s| &mut s.inputs,
            |m: &Twist| *m,
            move |state, at, now| {
                let has_priority =
                    state.select(now).map(|i| &i.name) == Some(&state.inputs[at].name);
                if has_priority {
                    publish_selected(state, &forward, now);
                }
            },
        )?;
        let locks = subscribe(
            node,
            &state,
            "locks",
            |s| &mut s.locks,
            |m: &Bool| m.data,
            |_, _, _| {},
        )?;
        let (clock, decide) = (node.clone(), state.clone());
        let timer = node.create_timer(Duration::from_secs_f64(1.0 / rate), move || {
            publish_selected(&mut decide.borrow_mut(), &publisher, clock.now());
        })?;
        Ok(TwistMux {
            state,
            _inputs: inputs,
            _locks: locks,
            _timer: timer,
        })
    }

    /// The name of the input whose command was published last, from its callback or by an
    /// output tick, or `None` if that was a zero twist (and before anything was published).
    pub fn selected(&self) -> Option<String> {
        self.state.borrow().selected.clone()
    }
}
