//! The executor: owns the graph of nodes of one transport and runs their callbacks, one at a
//! time, on the calling thread (rclcpp's `SingleThreadedExecutor`).
//!
//! Order of work, so that a run is reproducible: among the ready callbacks, due timers run
//! first (earliest deadline first, then in creation order), then messages, service requests
//! and responses in the order they arrived, which in-process is the order they were sent
//! (one publish delivers to subscriptions in their creation order).

use std::cell::{Cell, RefCell};
use std::rc::{Rc, Weak};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::client::{Client, ResponseFuture};
use crate::error::{Error, Result};
use crate::inproc::Bus;
use crate::msg::ServiceType;
use crate::node::{Node, NodeOptions};
use crate::tap::{Tap, TapRecord};
use crate::transport::{DdsOptions, Transport};

/// How long a DDS executor sleeps between polls when nothing is ready.
const POLL_INTERVAL: Duration = Duration::from_millis(1);

/// When an entity has work to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Readiness {
    /// A due timer: deadline (ns of node time) and creation id.
    Timer(i64, u64),
    /// A queued message, request or response, by arrival sequence number.
    Message(u64),
}

/// Something the executor runs callbacks of: a subscription, timer, service or client.
pub(crate) trait Entity {
    /// Moves samples that arrived over DDS into the local queue (nothing in-process).
    fn fetch(&self, core: &Core) -> Result<()>;
    /// The entity's next piece of work, if it has one.
    fn readiness(&self) -> Option<Readiness>;
    /// Runs that piece of work.
    fn execute(&self, core: &Core) -> Result<()>;
}

/// The transport of a core.
pub(crate) enum Backend {
    /// In-process bus.
    InProcess(Bus),
    /// DDS, one participant per node.
    Dds(DdsOptions),
}

/// The state shared by an executor and all its nodes and entities.
pub(crate) struct Core {
    /// The transport.
    pub(crate) backend: Backend,
    entities: RefCell<Vec<Weak<dyn Entity>>>,
    next_seq: Cell<u64>,
    next_id: Cell<u64>,
    tap: RefCell<Option<Tap>>,
    shutdown: Arc<AtomicBool>,
}

impl Core {
    /// The next arrival sequence number.
    pub(crate) fn next_seq(&self) -> u64 {
        let seq = self.next_seq.get();
        self.next_seq.set(seq + 1);
        seq
    }

    /// A fresh id for an entity or request.
    pub(crate) fn next_id(&self) -> u64 {
        let id = self.next_id.get();
        self.next_id.set(id + 1);
        id
    }

    /// Adds an entity to be run by the executor for as long as it lives.
    pub(crate) fn register(&self, entity: Weak<dyn Entity>) {
        self.entities.borrow_mut().push(entity);
    }

    /// The in-process bus, if that is the transport.
    pub(crate) fn bus(&self) -> Option<&Bus> {
        match &self.backend {
            Backend::InProcess(bus) => Some(bus),
            Backend::Dds(_) => None,
        }
    }

    /// Whether the executor has been shut down.
    pub(crate) fn is_shut_down(&self) -> bool {
        self.shutdown.load(Ordering::SeqCst)
    }

    /// Fails with [`Error::Shutdown`] after shutdown.
    pub(crate) fn check_running(&self) -> Result<()> {
        if self.is_shut_down() {
            Err(Error::Shutdown)
        } else {
            Ok(())
        }
    }

    /// Whether the tap is set (so publishers know whether to serialize for it).
    pub(crate) fn has_tap(&self) -> bool {
        self.tap.borrow().is_some()
    }

    /// Hands a record to the tap. The tap is taken out while it runs, so a tap that
    /// publishes does not see its own messages.
    pub(crate) fn tap(&self, record: &TapRecord) {
        let taken = self.tap.borrow_mut().take();
        if let Some(mut tap) = taken {
            tap(record);
            let mut slot = self.tap.borrow_mut();
            if slot.is_none() {
                *slot = Some(tap);
            }
        }
    }

    fn live_entities(&self) -> Vec<Rc<dyn Entity>> {
        let mut entities = self.entities.borrow_mut();
        entities.retain(|e| e.strong_count() > 0);
        entities.iter().filter_map(Weak::upgrade).collect()
    }
}

/// A handle that stops an executor from any thread (for example a signal handler or a
/// supervising thread): spinning returns, publishing fails with [`Error::Shutdown`].
#[derive(Debug, Clone)]
pub struct ShutdownHandle(Arc<AtomicBool>);

impl ShutdownHandle {
    /// Shuts the executor down.
    pub fn shutdown(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// Whether it has been shut down.
    pub fn is_shut_down(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }
}

/// Runs the callbacks of the nodes created through it; see the module docs for the order.
///
/// An executor and its nodes live on one thread. In-process, only nodes of the same
/// executor talk to each other and nothing happens between spins, so a wait that finds no
/// work ends at once. Over DDS, each node has its own participant and an executor polls
/// for arrivals until its wait's timeout.
pub struct Executor {
    core: Rc<Core>,
}

impl std::fmt::Debug for Executor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Executor")
            .field("in_process", &self.core.bus().is_some())
            .field("shut_down", &self.core.is_shut_down())
            .finish_non_exhaustive()
    }
}

impl Default for Executor {
    fn default() -> Self {
        Executor::new(Transport::InProcess)
    }
}

impl Executor {
    /// An executor over the given transport.
    pub fn new(transport: Transport) -> Executor {
        let backend = match transport {
            Transport::InProcess => Backend::InProcess(Bus::default()),
            Transport::Dds(options) => Backend::Dds(options),
        };
        Executor {
            core: Rc::new(Core {
                backend,
                entities: RefCell::new(Vec::new()),
                next_seq: Cell::new(0),
                next_id: Cell::new(0),
                tap: RefCell::new(None),
                shutdown: Arc::new(AtomicBool::new(false)),
            }),
        }
    }

    /// Whether this executor uses the in-process transport.
    pub fn is_in_process(&self) -> bool {
        self.core.bus().is_some()
    }

    /// Creates a node with default options (root namespace, simulated time).
    pub fn create_node(&self, name: &str) -> Result<Node> {
        Node::new(&self.core, name, NodeOptions::default())
    }

    /// Creates a node with the given options.
    pub fn create_node_with_options(&self, name: &str, options: NodeOptions) -> Result<Node> {
        Node::new(&self.core, name, options)
    }

    /// Sets the tap that sees every message published by this executor's nodes, replacing
    /// any earlier one.
    pub fn set_tap(&self, tap: impl FnMut(&TapRecord) + 'static) {
        *self.core.tap.borrow_mut() = Some(Box::new(tap));
    }

    /// Removes the tap.
    pub fn clear_tap(&self) {
        *self.core.tap.borrow_mut() = None;
    }

    /// A handle that shuts this executor down from anywhere.
    pub fn shutdown_handle(&self) -> ShutdownHandle {
        ShutdownHandle(Arc::clone(&self.core.shutdown))
    }

    /// Shuts the executor down: spins return, publishing and calls fail with
    /// [`Error::Shutdown`].
    pub fn shutdown(&self) {
        self.shutdown_handle().shutdown();
    }

    /// Whether the executor is still running (rclcpp's `ok()`).
    pub fn ok(&self) -> bool {
        !self.core.is_shut_down()
    }

    fn run_one(&self) -> Result<bool> {
        let entities = self.core.live_entities();
        for entity in &entities {
            entity.fetch(&self.core)?;
        }
        let best = entities
            .iter()
            .filter_map(|e| e.readiness().map(|r| (r, e)))
            .min_by_key(|(r, _)| *r);
        match best {
            Some((_, entity)) => {
                entity.execute(&self.core)?;
                Ok(true)
            }
            None => Ok(false),
        }
    }

    /// Runs at most one callback, waiting up to `timeout` for one to become ready (over DDS;
    /// in-process there is nothing to wait for). Returns whether a callback ran.
    pub fn spin_once(&self, timeout: Duration) -> Result<bool> {
        self.core.check_running()?;
        let started = Instant::now();
        loop {
            if self.run_one()? {
                return Ok(true);
            }
            let waited = started.elapsed();
            if self.is_in_process() || waited >= timeout {
                return Ok(false);
            }
            std::thread::sleep(POLL_INTERVAL.min(timeout - waited));
            self.core.check_running()?;
        }
    }

    /// Runs callbacks until none is ready, without waiting (rclcpp's `spin_some`), and
    /// returns how many ran. Stops after `limit` callbacks, so that nodes which keep
    /// re-triggering themselves cannot hold it forever.
    pub fn spin_some(&self, limit: usize) -> Result<usize> {
        self.core.check_running()?;
        let mut ran = 0;
        while ran < limit && !self.core.is_shut_down() && self.run_one()? {
            ran += 1;
        }
        Ok(ran)
    }

    /// Runs callbacks until `condition` holds, failing with [`Error::Timeout`] if it does
    /// not within `timeout` (in-process: as soon as no callback is ready, since then nothing
    /// can change) and with [`Error::Shutdown`] if the executor is shut down first.
    pub fn spin_until(&self, mut condition: impl FnMut() -> bool, timeout: Duration) -> Result<()> {
        let started = Instant::now();
        loop {
            if condition() {
                return Ok(());
            }
            self.core.check_running()?;
            let waited = started.elapsed();
            let idle = !self.spin_once(timeout.saturating_sub(waited))?;
            if (idle && self.is_in_process()) || started.elapsed() >= timeout {
                if condition() {
                    return Ok(());
                }
                return Err(Error::Timeout {
                    what: "the spin condition".into(),
                    waited: started.elapsed(),
                });
            }
        }
    }

    /// Spins until the response to a request arrives and returns it (rclcpp's
    /// `spin_until_future_complete`); [`Error::Timeout`] if it does not come in time, for
    /// example because no server offers the service.
    pub fn spin_until_future_complete<R: Clone>(
        &self,
        future: &ResponseFuture<R>,
        timeout: Duration,
    ) -> Result<R> {
        self.spin_until(|| future.is_ready(), timeout)
            .map_err(|e| match e {
                Error::Timeout { waited, .. } => Error::Timeout {
                    what: format!("the response from {}", future.service_name()),
                    waited,
                },
                other => other,
            })?;
        future.take().ok_or_else(|| Error::Timeout {
            what: format!("the response from {}", future.service_name()),
            waited: Duration::ZERO,
        })
    }

    /// Sends a request and spins until its response arrives: a blocking call for scripts
    /// and tests.
    pub fn call<S: ServiceType>(
        &self,
        client: &Client<S>,
        request: &S::Request,
        timeout: Duration,
    ) -> Result<S::Response> {
        let future = client.async_send_request(request)?;
        self.spin_until_future_complete(&future, timeout)
    }

    /// Runs callbacks until the executor is shut down (by a callback or a
    /// [`ShutdownHandle`]). In-process it also returns when no callback is ready, since
    /// nothing could ever become ready.
    pub fn spin(&self) -> Result<()> {
        while !self.core.is_shut_down() {
            let ran = match self.spin_once(Duration::from_millis(100)) {
                Ok(ran) => ran,
                Err(Error::Shutdown) => return Ok(()),
                Err(e) => return Err(e),
            };
            if !ran && self.is_in_process() {
                return Ok(());
            }
        }
        Ok(())
    }

    /// Spins for `duration` of wall time (over DDS; in-process: until idle).
    pub fn spin_for(&self, duration: Duration) -> Result<()> {
        let started = Instant::now();
        loop {
            let waited = started.elapsed();
            if waited >= duration {
                return Ok(());
            }
            if !self.spin_once(duration - waited)? && self.is_in_process() {
                return Ok(());
            }
        }
    }
}
