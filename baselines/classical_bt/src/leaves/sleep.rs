//! Sleep: an action that stays Running for `msec` milliseconds of the tree's clock.

use std::time::Duration;

use crate::context::TickCtx;
use crate::error::BtError;
use crate::leaves::StatefulAction;
use crate::status::Status;

/// BehaviorTree.CPP's Sleep, on the tree's [`crate::Clock`] (so a [`crate::ManualClock`]
/// makes it testable without waiting). Port `msec` (required).
///
/// | when | Sleep |
/// |---|---|
/// | first tick, `msec` 0 | Success |
/// | first tick | Running; the wait starts |
/// | later ticks, before `msec` have passed | Running |
/// | later ticks, after | Success |
///
/// Halting it cancels the wait. BehaviorTree.CPP also wakes the tree up when the time is
/// over; here the next tick (for example of [`crate::Tree::tick_while_running`]) sees it.
#[derive(Debug, Default, Clone)]
pub struct Sleep {
    until: Duration,
}

impl StatefulAction for Sleep {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let wait = Duration::from_millis(ctx.input::<u64>("msec")?);
        if wait.is_zero() {
            return Ok(Status::Success);
        }
        self.until = ctx.now() + wait;
        Ok(Status::Running)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        Ok(if ctx.now() >= self.until {
            Status::Success
        } else {
            Status::Running
        })
    }
}
