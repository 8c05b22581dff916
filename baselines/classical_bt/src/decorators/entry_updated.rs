//! SkipUnlessUpdated and WaitValueUpdate: tick the child only after an entry was written.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// BehaviorTree.CPP's `EntryUpdatedDecorator`, registered as SkipUnlessUpdated (returns
/// Skipped when the entry was not updated) and WaitValueUpdate (returns Running). Port
/// `entry` (`key` or `{key}`); it remembers the entry's write count from its last check.
///
/// | when | SkipUnlessUpdated / WaitValueUpdate |
/// |---|---|
/// | the child was Running | ticks the child and returns its status (no check) |
/// | entry written since the last check (or ever, at the first) | ticks the child and returns its status (child reset when it finishes) |
/// | entry not written since, removed or never created | Skipped / Running, child not ticked |
///
/// Halting it halts a running child. (BehaviorTree.CPP 4.8.2 does not: its halt only
/// forgets that the child was running and leaves the child Running.)
#[derive(Debug, Clone)]
pub struct EntryUpdated {
    if_not_updated: Status,
    seen: u64,
    child_running: bool,
}

impl EntryUpdated {
    /// The decorator returning `if_not_updated` (Skipped or Running) while the entry is not
    /// updated.
    pub fn new(if_not_updated: Status) -> Self {
        Self {
            if_not_updated,
            seen: 0,
            child_running: false,
        }
    }
}

impl TreeNode for EntryUpdated {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if !self.child_running {
            let entry = ctx.entry_of("entry")?;
            match ctx.board().sequence_id(entry) {
                Some(current) if std::mem::replace(&mut self.seen, current) != current => {}
                _ => return Ok(self.if_not_updated),
            }
        }
        let status = ctx.tick_child(0)?;
        self.child_running = status == Status::Running;
        if status.is_completed() {
            ctx.reset_children();
        }
        Ok(status)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.child_running = false;
    }
}
