//! Sequence: ticks its children in order, resuming at the running child.

use crate::context::TickCtx;
use crate::controls::in_order::InOrder;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the current one (the first, or the one that was Running) onwards.
///
/// | child returns | Sequence |
/// |---|---|
/// | Success | ticks the next child in the same tick; Success after the last |
/// | Skipped | ticks the next child, as if this one were not there; Skipped after the last when every child of this run was skipped |
/// | Running | Running; the next tick resumes at this child (earlier children are not re-ticked) |
/// | Failure | Failure; all children reset, the next tick starts at the first |
///
/// Halting it halts the running child and restarts it from the first child. The count of
/// skipped children starts over only when the Sequence starts from Idle (as in
/// BehaviorTree.CPP, where a Sequence re-ticked after a Failure without a reset keeps it).
///
/// `Sequence<true>` is [`AsyncSequence`].
#[derive(Debug, Default, Clone)]
pub struct Sequence<const ASYNC: bool = false> {
    run: InOrder,
}

/// BehaviorTree.CPP's AsyncSequence: a [`Sequence`] that, when a child that was Idle
/// finishes with Success in one tick and more children follow, returns Running with a
/// wake-up (so the tree ticks it again at once, and reactive ancestors re-check their
/// conditions in between) instead of ticking the next child in the same tick.
pub type AsyncSequence = Sequence<true>;

impl<const ASYNC: bool> TreeNode for Sequence<ASYNC> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.run.tick::<ASYNC>(ctx, Status::Success)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.run.halt();
    }
}
