//! Delay: waits `delay_msec` milliseconds before ticking its child.

use std::time::Duration;

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `delay_msec` (required). The wait starts at the first tick of a run, on the tree's
/// [`crate::Clock`].
///
/// | when | Delay |
/// |---|---|
/// | waiting | Running (child not ticked) |
/// | waited long enough | ticks the child: Running, Skipped (the wait stays over), or its result (child reset, next run waits again) |
///
/// Halting it cancels the wait.
#[derive(Debug, Default, Clone)]
pub struct Delay {
    started: Option<Duration>,
}

impl TreeNode for Delay {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let wait = Duration::from_millis(ctx.input::<u64>("delay_msec")?);
        let now = ctx.now();
        let start = *self.started.get_or_insert(now);
        if now.saturating_sub(start) < wait {
            return Ok(Status::Running);
        }
        let status = ctx.tick_child(0)?;
        if status.is_completed() {
            self.started = None;
            ctx.reset_children();
        }
        Ok(status)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.started = None;
    }
}
