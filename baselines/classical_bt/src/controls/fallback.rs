//! Fallback: tries its children in order until one succeeds, resuming at the running one.

use crate::context::TickCtx;
use crate::controls::in_order::InOrder;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the current one (the first, or the one that was Running) onwards.
///
/// | child returns | Fallback |
/// |---|---|
/// | Failure | ticks the next child in the same tick; Failure after the last (children reset) |
/// | Skipped | ticks the next child, as if this one were not there; Skipped after the last when every child of this run was skipped |
/// | Running | Running; the next tick resumes at this child |
/// | Success | Success; all children reset, the next tick starts at the first |
///
/// Halting it halts the running child and restarts it from the first child. Skipped
/// children are counted as in [`crate::controls::Sequence`].
///
/// `Fallback<true>` is [`AsyncFallback`].
#[derive(Debug, Default, Clone)]
pub struct Fallback<const ASYNC: bool = false> {
    run: InOrder,
}

/// BehaviorTree.CPP's AsyncFallback: a [`Fallback`] that, when a child that was Idle
/// finishes with Failure in one tick and more children follow, returns Running with a
/// wake-up (so the tree ticks it again at once, and reactive ancestors re-check their
/// conditions in between) instead of ticking the next child in the same tick.
pub type AsyncFallback = Fallback<true>;

impl<const ASYNC: bool> TreeNode for Fallback<ASYNC> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.run.tick::<ASYNC>(ctx, Status::Failure)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.run.halt();
    }
}
