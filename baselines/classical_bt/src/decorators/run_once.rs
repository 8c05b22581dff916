//! RunOnce: runs its child to completion once, then is skipped (or repeats that result).

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `then_skip` (default true), read on every tick.
///
/// | state | RunOnce |
/// |---|---|
/// | child not finished yet | ticks the child: Running, Skipped, or its result (child reset) |
/// | child finished once, `then_skip` true | Skipped, without ticking the child |
/// | child finished once, `then_skip` false | that result again, without ticking the child |
///
/// Neither halting nor a new run of its parent makes it run its child again, as in
/// BehaviorTree.CPP.
#[derive(Debug, Default, Clone)]
pub struct RunOnce {
    result: Option<Status>,
}

impl TreeNode for RunOnce {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let skip = ctx.input::<bool>("then_skip")?;
        if let Some(result) = self.result {
            return Ok(if skip { Status::Skipped } else { result });
        }
        let status = ctx.tick_child(0)?;
        if status.is_completed() {
            self.result = Some(status);
            ctx.reset_children();
        }
        Ok(status)
    }
}
