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
/// | Success | ticks the next child; after the last, Success (children reset) |
/// | Skipped | the child is reset and the next one ticked; after the last, Skipped when every child was skipped in this tick (children reset) |
/// | Running | Running; every other child is halted (a previously running later child is halted when an earlier one now runs) |
/// | Failure | Failure; all children reset (a running later child is halted) |
#[derive(Debug, Default, Clone)]
pub struct ReactiveSequence;

impl TreeNode for ReactiveSequence {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let mut all_skipped = true;
        for i in 0..ctx.child_count() {
            let status = ctx.tick_child(i)?;
            all_skipped &= status == Status::Skipped;
            match status {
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
                Status::Skipped => ctx.halt_child(i),
                _ => {}
            }
        }
        ctx.reset_children();
        Ok(if all_skipped {
            Status::Skipped
        } else {
            Status::Success
        })
    }
}
