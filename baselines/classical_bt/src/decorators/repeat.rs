//! Repeat: runs a succeeding child `num_cycles` times.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `num_cycles` (required; -1 repeats forever). Cycles are counted across ticks.
///
/// | child returns | Repeat |
/// |---|---|
/// | Success, cycles left, child finished within this tick | Running with a wake-up: the tree ticks the root again at once, and the repetition goes on |
/// | Success, cycles left, child had been Running | child reset and ticked again at once |
/// | Success, last cycle | Success (count reset) |
/// | Failure | Failure (count reset) |
/// | Running | Running |
/// | Skipped | Skipped (child reset, the count is kept) |
///
/// Halting it resets the count.
#[derive(Debug, Default, Clone)]
pub struct Repeat {
    cycles: i64,
}

impl TreeNode for Repeat {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let max = i64::from(ctx.input::<i32>("num_cycles")?);
        while self.cycles < max || max == -1 {
            let previous = ctx.child_status(0);
            match ctx.tick_child(0)? {
                Status::Success => {
                    self.cycles += 1;
                    ctx.reset_children();
                    if previous == Status::Idle && (self.cycles < max || max == -1) {
                        ctx.emit_wake_up();
                        return Ok(Status::Running);
                    }
                }
                Status::Failure => {
                    self.cycles = 0;
                    ctx.reset_children();
                    return Ok(Status::Failure);
                }
                Status::Skipped => {
                    ctx.reset_children();
                    return Ok(Status::Skipped);
                }
                other => return Ok(other),
            }
        }
        self.cycles = 0;
        Ok(Status::Success)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.cycles = 0;
    }
}
