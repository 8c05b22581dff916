//! What a node sees while it is ticked or halted: its children, its ports, its blackboard
//! scope and the clock.

use std::time::Duration;

use crate::blackboard::{Blackboard, BlackboardScope, EntryId};
use crate::error::{BtError, BtErrorKind};
use crate::status::Status;
use crate::tree::{Binding, Head, Shared, Slot, halt_slot, tick_slot};

/// The view of the tree given to a node during [`crate::TreeNode::tick`] and
/// [`crate::TreeNode::halt`]. It borrows only the node's own descendants, so ticking a child
/// is a direct call without lookups or allocation.
pub struct TickCtx<'a> {
    pub(crate) uid: usize,
    /// The node's status and where its children and ports are.
    pub(crate) head: &'a Head,
    /// Copies of `head.first_child` and `head.child_count`, which the compiler then knows
    /// do not change while children are ticked.
    pub(crate) first_child: u32,
    pub(crate) child_count: u32,
    pub(crate) rest: &'a mut [Slot],
    pub(crate) shared: &'a mut Shared,
}

impl std::fmt::Debug for TickCtx<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TickCtx")
            .field("uid", &self.uid)
            .field("path", &self.path())
            .field("status", &self.head.status)
            .finish()
    }
}

impl<'a> TickCtx<'a> {
    pub(crate) fn new(
        uid: usize,
        head: &'a Head,
        rest: &'a mut [Slot],
        shared: &'a mut Shared,
    ) -> Self {
        Self {
            uid,
            head,
            first_child: head.first_child,
            child_count: head.child_count,
            rest,
            shared,
        }
    }

    /// The node's status before this tick (Idle on a first tick or after a reset).
    pub fn status(&self) -> Status {
        self.head.status
    }

    /// The node's uid: its index in depth-first order.
    pub fn uid(&self) -> usize {
        self.uid
    }

    /// The node's path in the tree.
    pub fn path(&self) -> &str {
        &self.shared.meta[self.uid].path
    }

    /// The node's instance name (its `name` attribute, or its type).
    pub fn name(&self) -> &str {
        &self.shared.meta[self.uid].name
    }

    /// The clock's current time.
    pub fn now(&self) -> Duration {
        self.shared.clock.now()
    }

    /// Asks the tree to tick the root again within the current `tick_once` (after this tick
    /// returns Running), like BehaviorTree.CPP's `emitWakeUpSignal`: nodes that finish a
    /// step synchronously use it to give reactive ancestors a chance to re-check their
    /// conditions before the next step.
    pub fn emit_wake_up(&mut self) {
        self.shared.wake_up = true;
    }

    /// An error of this node.
    pub fn error(&self, kind: BtErrorKind) -> BtError {
        BtError::new(self.path(), kind)
    }

    /// Number of children.
    pub fn child_count(&self) -> usize {
        self.child_count as usize
    }

    #[inline]
    fn child_uid(&self, index: usize) -> usize {
        assert!(
            index < self.child_count(),
            "child index {index} out of range"
        );
        self.shared.children[self.first_child as usize + index] as usize
    }

    /// The current status of child `index`.
    pub fn child_status(&self, index: usize) -> Status {
        let c = self.child_uid(index);
        self.rest[c - self.uid - 1].head.status
    }

    /// Ticks child `index` and returns its status.
    #[inline(always)]
    pub fn tick_child(&mut self, index: usize) -> Result<Status, BtError> {
        let c = self.child_uid(index);
        let (slot, rest) = self.rest[c - self.uid - 1..]
            .split_first_mut()
            .expect("child slot exists");
        tick_slot(c, slot, rest, self.shared)
    }

    /// Halts child `index` if it is Running (with its running descendants) and resets it to
    /// Idle, like BehaviorTree.CPP's `haltChild`.
    #[inline]
    pub fn halt_child(&mut self, index: usize) {
        let c = self.child_uid(index);
        let (slot, rest) = self.rest[c - self.uid - 1..]
            .split_first_mut()
            .expect("child slot exists");
        halt_slot(c, slot, rest, self.shared);
    }

    /// Halts every running child and resets all children to Idle (`resetChildren`).
    #[inline(always)]
    pub fn reset_children(&mut self) {
        // Without an observer, resetting a child that is not Running is one store.
        let observed = self.shared.observer.is_some();
        let first = self.first_child as usize;
        for k in first..first + self.child_count() {
            let c = self.shared.children[k] as usize;
            let offset = c - self.uid - 1;
            let status = &mut self.rest[offset].head.status;
            if observed || *status == Status::Running {
                let (slot, rest) = self.rest[offset..]
                    .split_first_mut()
                    .expect("child slot exists");
                halt_slot(c, slot, rest, self.shared);
            } else {
                *status = Status::Idle;
            }
        }
    }

    /// [`TickCtx::reset_children`] for a caller that knows that no child is Running: without
    /// an observer, each child is reset by one store, without reading its status.
    #[inline(always)]
    pub(crate) fn reset_children_none_running(&mut self) {
        if self.shared.observer.is_some() {
            return self.reset_children();
        }
        let first = self.first_child as usize;
        let children = &self.shared.children[first..first + self.child_count()];
        for &c in children {
            let slot = &mut self.rest[c as usize - self.uid - 1];
            debug_assert!(slot.head.status != Status::Running, "child {c} is Running");
            slot.head.status = Status::Idle;
        }
    }

    pub(crate) fn binding(&self, port: &str) -> Result<usize, BtError> {
        let links = self.shared.links[self.uid];
        let first = links.first_port as usize;
        let ports = &self.shared.ports[first..first + links.port_count as usize];
        ports
            .iter()
            .position(|p| p.name == port)
            .map(|i| first + i)
            .ok_or_else(|| self.error(BtErrorKind::UnknownPort(port.to_owned())))
    }

    /// Whether the port is connected: given in XML or in code, or by its default.
    pub fn has_port(&self, port: &str) -> bool {
        self.binding(port)
            .is_ok_and(|i| !matches!(self.shared.ports[i].binding, Binding::Unbound))
    }

    /// Calls `f` with the value of input port `port`, without cloning it.
    pub fn with_input<T: 'static, R>(
        &mut self,
        port: &str,
        f: impl FnOnce(&T) -> R,
    ) -> Result<R, BtError> {
        let i = self.binding(port)?;
        let parse = self.shared.ports[i].parse;
        let result = match &self.shared.ports[i].binding {
            Binding::Value(v) => match v.downcast_ref::<T>() {
                Some(v) => Ok(f(v)),
                None => Err(BtErrorKind::TypeMismatch {
                    name: port.to_owned(),
                    expected: std::any::type_name::<T>(),
                    found: self.shared.ports[i].type_name,
                }),
            },
            Binding::Unbound => Err(BtErrorKind::Logic(format!(
                "input port `{port}` is not connected"
            ))),
            Binding::Entry(id) => {
                let id = *id;
                self.shared
                    .bb
                    .with_value(id, parse, f)
                    .map_err(|e| match e {
                        BtErrorKind::EmptyEntry { key, .. } => BtErrorKind::EmptyEntry {
                            port: port.to_owned(),
                            key,
                        },
                        other => other,
                    })
            }
        };
        result.map_err(|kind| self.error(kind))
    }

    /// Calls `f` with the value of in/out port `port` mutable in place, for nodes that
    /// consume what an entry holds (a Loop popping its queue). Not counted as a write by
    /// [`crate::BlackboardScope::sequence_id`], as in BehaviorTree.CPP. The port must be
    /// remapped to an entry ([`TickCtx::is_remapped`]).
    pub fn with_inout<T: 'static, R>(
        &mut self,
        port: &str,
        f: impl FnOnce(&mut T) -> R,
    ) -> Result<R, BtError> {
        let id = self.entry_of(port)?;
        let parse = self.shared.ports[self.binding(port)?].parse;
        self.shared
            .bb
            .with_value_mut(id, parse, f)
            .map_err(|kind| self.error(kind))
    }

    /// Whether port `port` is remapped to a blackboard entry (rather than given as text or
    /// left out).
    pub fn is_remapped(&self, port: &str) -> bool {
        self.binding(port)
            .is_ok_and(|i| matches!(self.shared.ports[i].binding, Binding::Entry(_)))
    }

    /// The entry port `port` is remapped to.
    pub(crate) fn entry_of(&self, port: &str) -> Result<EntryId, BtError> {
        match self.shared.ports[self.binding(port)?].binding {
            Binding::Entry(id) => Ok(id),
            Binding::Value(_) | Binding::Unbound => Err(self.error(BtErrorKind::Logic(format!(
                "port `{port}` is not remapped to a blackboard entry"
            )))),
        }
    }

    /// The tree's blackboard, for the built-in blackboard nodes.
    pub(crate) fn board(&mut self) -> &mut Blackboard {
        &mut self.shared.bb
    }

    /// A clone of the value of input port `port`.
    pub fn input<T: Clone + 'static>(&mut self, port: &str) -> Result<T, BtError> {
        self.with_input(port, T::clone)
    }

    /// Writes `value` to output port `port` (which must be remapped to an entry).
    pub fn set_output<T: 'static>(&mut self, port: &str, value: T) -> Result<(), BtError> {
        let i = self.binding(port)?;
        match self.shared.ports[i].binding {
            Binding::Entry(id) => self
                .shared
                .bb
                .write(id, value)
                .map_err(|kind| self.error(kind)),
            Binding::Value(_) | Binding::Unbound => Err(self.error(BtErrorKind::Logic(format!(
                "output port `{port}` is not remapped to a blackboard entry"
            )))),
        }
    }

    /// The node's blackboard scope, for entries that are not ports.
    pub fn blackboard(&mut self) -> BlackboardScope<'_> {
        BlackboardScope {
            bb: &mut self.shared.bb,
            scope: self.shared.links[self.uid].scope as usize,
        }
    }
}
