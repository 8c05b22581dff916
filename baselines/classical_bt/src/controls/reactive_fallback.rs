//! ReactiveFallback: re-tries all children from the first on every tick.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the first on every tick, so a higher-priority child that starts to
/// succeed or run preempts a lower one (the paper's Algorithm 7, and the arbitration of a
/// prioritized reactive layer).
///
/// | child returns | ReactiveFallback |
/// |---|---|
/// | Failure | ticks the next child; after the last, Failure (children reset) |
/// | Skipped | the child is reset and the next one ticked; after the last, Skipped when every child was skipped in this tick (children reset) |
/// | Running | Running; every other child is halted |
/// | Success | Success; all children reset (a running later child is halted) |
#[derive(Debug, Default, Clone)]
pub struct ReactiveFallback;

impl TreeNode for ReactiveFallback {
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
                Status::Success => {
                    ctx.reset_children();
                    return Ok(Status::Success);
                }
                Status::Skipped => ctx.halt_child(i),
                _ => {}
            }
        }
        ctx.reset_children();
        Ok(if all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        })
    }
}
