//! ReactiveSequence: re-checks all children from the first on every tick.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the first on every tick, so earlier conditions are re-evaluated
/// while a later action runs (the paper's Algorithm 6).
///
/// | child returns | ReactiveSequence |
/// |---|---|
/// | Success | ticks the next child; Success after the last (children reset) |
/// | Running | Running; every other child is halted (a previously running later child is halted when an earlier one now runs) |
/// | Failure | Failure; all children reset (a running later child is halted) |
#[derive(Debug, Default, Clone)]
pub struct ReactiveSequence;

impl TreeNode for ReactiveSequence {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        for i in 0..ctx.child_count() {
            match ctx.tick_child(i)? {
                Status::Running => {
                    for j in (0..ctx.child_count()).filter(|&j| j != i) {
                        ctx.halt_child(j);
                    }
                    return Ok(Status::Running);
                }
                Status::Failure => {
                    ctx.reset_children();
                    return Ok(Status::Failure);
                }
                _ => {}
            }
        }
        ctx.reset_children();
        Ok(Status::Success)
    }
}
