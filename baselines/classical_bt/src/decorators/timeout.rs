//! Timeout: halts a child that runs longer than `msec` milliseconds.

use std::time::Duration;

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `msec` (required). The time starts at the first tick of a run, on the tree's
/// [`crate::Clock`]; it is checked at the start of each tick (BehaviorTree.CPP's timer
/// thread halts the child in between ticks; the observable result is the same at the next
/// tick).
///
/// | when | Timeout |
/// |---|---|
/// | time is up and the child is Running | child halted; Failure |
/// | child returns Success or Failure | that result (child reset) |
/// | child returns Running | Running |
/// | child returns Skipped | Skipped (the time limit keeps counting) |
#[derive(Debug, Default, Clone)]
pub struct Timeout {
    started: Option<Duration>,
}

impl TreeNode for Timeout {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let limit = Duration::from_millis(ctx.input::<u64>("msec")?);
        let now = ctx.now();
        let start = *self.started.get_or_insert(now);
        if limit > Duration::ZERO
            && now.saturating_sub(start) >= limit
            && ctx.child_status(0) == Status::Running
        {
            ctx.halt_child(0);
            self.started = None;
            return Ok(Status::Failure);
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
