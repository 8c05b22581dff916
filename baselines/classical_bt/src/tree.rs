//! A built tree: nodes in depth-first order with their statuses, the blackboard, the clock
//! and the observer; ticking, halting and introspection.

use std::any::Any;
use std::rc::Rc;
use std::time::Duration;

use crate::blackboard::{Blackboard, BlackboardScope, EntryId};
use crate::clock::Clock;
use crate::context::TickCtx;
use crate::document::TreeDocument;
use crate::error::{BtError, BtErrorKind};
use crate::node::{NodeKind, TreeNode};
use crate::observer::{Observer, StatusChange};
use crate::ports::ParseFn;
use crate::status::Status;

/// One node instance: its behaviour and its [`Head`].
pub(crate) struct Slot {
    pub(crate) node: Box<dyn TreeNode>,
    pub(crate) head: Head,
}

/// A node's status and where its children are. Kept apart from the node's behaviour so
/// that a tick lends it to the node's [`TickCtx`] by reference instead of copying it. What
/// the tick path does not need is in the node's [`Links`], so that a [`Slot`] is 32 bytes
/// and a run over many children (a tick, then the reset) touches less memory.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Head {
    pub(crate) status: Status,
    pub(crate) first_child: u32,
    pub(crate) child_count: u32,
}

/// Where a node's ports are (in [`Shared::ports`]) and its blackboard scope.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Links {
    pub(crate) first_port: u32,
    pub(crate) port_count: u32,
    pub(crate) scope: u32,
}

/// What a port reads or writes.
pub(crate) enum Binding {
    /// A literal value, parsed when the tree was built.
    Value(Box<dyn Any>),
    /// A blackboard entry.
    Entry(EntryId),
    /// An optional port that was not given.
    Unbound,
}

pub(crate) struct PortBinding {
    pub(crate) name: String,
    pub(crate) type_name: &'static str,
    pub(crate) parse: Option<ParseFn>,
    pub(crate) binding: Binding,
}

/// Description of one node of a built tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeInfo {
    /// Index in depth-first order; the root is 0.
    pub uid: usize,
    /// The registered node type, such as `Sequence` or `SubTree`.
    pub node_type: String,
    /// The `name` attribute, or the node type when none was given.
    pub name: String,
    /// Action, condition, control, decorator or subtree.
    pub kind: NodeKind,
    /// Names from the root to this node, separated by `/`.
    pub path: String,
    /// The parent's uid (None for the root).
    pub parent: Option<usize>,
    /// Depth below the root (the root is 0).
    pub depth: usize,
}

/// Everything a tick needs besides the nodes themselves.
pub(crate) struct Shared {
    pub(crate) children: Vec<u32>,
    pub(crate) ports: Vec<PortBinding>,
    /// Each node's [`Links`], by uid.
    pub(crate) links: Vec<Links>,
    pub(crate) bb: Blackboard,
    pub(crate) meta: Vec<NodeInfo>,
    pub(crate) observer: Option<Observer>,
    pub(crate) clock: Rc<dyn Clock>,
    pub(crate) wake_up: bool,
    /// Set by a node that halted itself in its tick (a `_while` that became false) right
    /// before it returns Skipped, which then leaves it Idle instead of keeping its status;
    /// cleared by the engine when it reads it. In the tree rather than in each [`TickCtx`],
    /// so that making a node's context costs one store less.
    pub(crate) halted_self: bool,
}

#[inline(always)]
fn set_status(head: &mut Head, uid: usize, new: Status, shared: &mut Shared) {
    // Without an observer, one store, whether or not the status changes.
    if shared.observer.is_none() {
        head.status = new;
    } else if head.status != new {
        let previous = head.status;
        head.status = new;
        notify(uid, previous, new, shared);
    }
}

/// Calls the observer; out of line, so that the tick path of a tree without one stays
/// small.
#[inline(never)]
fn notify(uid: usize, previous: Status, current: Status, shared: &mut Shared) {
    if let Some(observer) = shared.observer.as_mut() {
        let meta = &shared.meta[uid];
        observer(&StatusChange {
            uid,
            path: &meta.path,
            node_type: &meta.node_type,
            previous,
            current,
        });
    }
}

#[cold]
#[inline(never)]
fn returned_idle(ctx: &TickCtx<'_>) -> BtError {
    ctx.error(BtErrorKind::ReturnedIdle)
}

#[inline(always)]
pub(crate) fn tick_slot(
    uid: usize,
    slot: &mut Slot,
    rest: &mut [Slot],
    shared: &mut Shared,
) -> Result<Status, BtError> {
    let Slot { node, head } = slot;
    let mut ctx = TickCtx::new(uid, head, rest, shared);
    let status = node.tick(&mut ctx)?;
    // One test on the common path: Idle and Skipped are the two results that set no status.
    if status.sets_no_status() {
        if status == Status::Idle {
            return Err(returned_idle(&ctx));
        }
        // A node that halted itself is Idle, as after any halt.
        if std::mem::take(&mut ctx.shared.halted_self) {
            set_status(head, uid, Status::Idle, shared);
        }
        // A skipped node keeps its status; only its parent learns that it was skipped.
        return Ok(status);
    }
    set_status(head, uid, status, shared);
    Ok(status)
}

/// Halts node `uid` if it is Running (its running descendants first) and resets it to
/// Idle. The check is inlined into the callers, so resetting children that already
/// finished (the common case) costs no call.
#[inline]
pub(crate) fn halt_slot(uid: usize, slot: &mut Slot, rest: &mut [Slot], shared: &mut Shared) {
    if slot.head.status == Status::Running {
        halt_running(uid, slot, rest, shared);
    }
    set_status(&mut slot.head, uid, Status::Idle, shared);
}

fn halt_running(uid: usize, slot: &mut Slot, rest: &mut [Slot], shared: &mut Shared) {
    let first = slot.head.first_child as usize;
    for k in 0..slot.head.child_count as usize {
        let c = shared.children[first + k] as usize;
        let (child, child_rest) = rest[c - uid - 1..]
            .split_first_mut()
            .expect("child slot exists");
        halt_slot(c, child, child_rest, shared);
    }
    let Slot { node, head } = slot;
    let mut ctx = TickCtx::new(uid, head, rest, shared);
    node.halt(&mut ctx);
}

/// A behavior tree ready to tick. Build one with [`crate::Factory`].
pub struct Tree {
    pub(crate) slots: Vec<Slot>,
    pub(crate) shared: Shared,
    pub(crate) document: TreeDocument,
}

impl std::fmt::Debug for Tree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Tree")
            .field("nodes", &self.slots.len())
            .field("status", &self.status())
            .finish()
    }
}

impl Tree {
    /// Ticks the root once, and again at once while the root is Running and a node asked to
    /// be woken up (BehaviorTree.CPP's `tickOnce`). When the root finishes (Success or
    /// Failure) it is reset, so the next tick starts the tree over. As in BehaviorTree.CPP, a
    /// wake-up asked for in a tick that did not end Running is kept: the first later tick
    /// that ends Running ticks the root again at once.
    pub fn tick_once(&mut self) -> Result<Status, BtError> {
        let (root, rest) = self.slots.split_first_mut().expect("a tree has a root");
        let mut status = tick_slot(0, root, rest, &mut self.shared)?;
        while status == Status::Running && std::mem::take(&mut self.shared.wake_up) {
            status = tick_slot(0, root, rest, &mut self.shared)?;
        }
        if status.is_completed() {
            set_status(&mut root.head, 0, Status::Idle, &mut self.shared);
        }
        Ok(status)
    }

    /// Ticks until the root is no longer Running, sleeping `period` on the tree's clock
    /// between ticks; returns the final status.
    pub fn tick_while_running(&mut self, period: Duration) -> Result<Status, BtError> {
        loop {
            let status = self.tick_once()?;
            if status != Status::Running {
                return Ok(status);
            }
            self.shared.clock.sleep(period);
        }
    }

    /// Halts the tree: every running node is halted once, and all nodes are reset to Idle.
    pub fn halt(&mut self) {
        let (root, rest) = self.slots.split_first_mut().expect("a tree has a root");
        halt_slot(0, root, rest, &mut self.shared);
        for uid in 1..self.slots.len() {
            let (head, tail) = self.slots.split_at_mut(uid + 1);
            let slot = &mut head[uid];
            if slot.head.status != Status::Idle {
                halt_slot(uid, slot, tail, &mut self.shared);
            }
        }
    }

    /// The root's status (Idle between runs, since a finished root is reset).
    pub fn status(&self) -> Status {
        self.slots[0].head.status
    }

    /// The status of node `uid`.
    pub fn node_status(&self, uid: usize) -> Status {
        self.slots[uid].head.status
    }

    /// Installs the status-change callback (replacing any earlier one).
    pub fn set_observer(&mut self, observer: impl FnMut(&StatusChange<'_>) + 'static) {
        self.shared.observer = Some(Box::new(observer));
    }

    /// Removes the status-change callback.
    pub fn clear_observer(&mut self) {
        self.shared.observer = None;
    }

    /// Replaces the clock that Timeout, Delay and `tick_while_running` use.
    pub fn set_clock(&mut self, clock: Rc<dyn Clock>) {
        self.shared.clock = clock;
    }

    /// The nodes in depth-first order.
    pub fn nodes(&self) -> &[NodeInfo] {
        &self.shared.meta
    }

    /// Number of nodes (SubTree nodes included).
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Always false: a tree has at least its root.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// The uids of the children of node `uid`.
    pub fn children(&self, uid: usize) -> &[u32] {
        let head = &self.slots[uid].head;
        let first = head.first_child as usize;
        &self.shared.children[first..first + head.child_count as usize]
    }

    /// The root tree's blackboard scope.
    pub fn blackboard(&mut self) -> BlackboardScope<'_> {
        BlackboardScope {
            bb: &mut self.shared.bb,
            scope: 0,
        }
    }

    /// The blackboard scope node `uid` uses (its SubTree's scope).
    pub fn blackboard_of(&mut self, uid: usize) -> BlackboardScope<'_> {
        let scope = self.shared.links[uid].scope as usize;
        BlackboardScope {
            bb: &mut self.shared.bb,
            scope,
        }
    }

    /// The description the tree was built from (write it out with
    /// [`crate::xml::to_xml`]).
    pub fn document(&self) -> &TreeDocument {
        &self.document
    }
}
