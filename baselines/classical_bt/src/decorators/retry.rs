//! RetryUntilSuccessful: retries a failing child up to `num_attempts` times.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `num_attempts` (required; -1 retries forever). Attempts are counted across ticks.
///
/// | child returns | RetryUntilSuccessful |
/// |---|---|
/// | Success | Success (count reset) |
/// | Failure, attempts left, child finished within this tick | Running with a wake-up: the tree ticks the root again at once (reactive ancestors re-check first), and the retry goes on |
/// | Failure, attempts left, child had been Running | child reset and ticked again at once |
/// | Failure, no attempts left | Failure (count reset) |
/// | Running | Running |
/// | Skipped | Skipped (child reset, the count is kept) |
///
/// Halting it resets the count.
#[derive(Debug, Default, Clone)]
pub struct RetryUntilSuccessful {
    tries: i64,
}

impl TreeNode for RetryUntilSuccessful {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let max = i64::from(ctx.input::<i32>("num_attempts")?);
        while self.tries < max || max == -1 {
            let previous = ctx.child_status(0);
            match ctx.tick_child(0)? {
                Status::Success => {
                    self.tries = 0;
                    ctx.reset_children();
                    return Ok(Status::Success);
                }
                Status::Failure => {
                    self.tries += 1;
                    ctx.reset_children();
                    if previous == Status::Idle && (self.tries < max || max == -1) {
                        ctx.emit_wake_up();
                        return Ok(Status::Running);
                    }
                }
                Status::Skipped => {
                    ctx.reset_children();
                    return Ok(Status::Skipped);
                }
                other => return Ok(other),
            }
        }
        self.tries = 0;
        Ok(Status::Failure)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.tries = 0;
    }
}
