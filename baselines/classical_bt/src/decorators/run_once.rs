//! RunOnce: runs its child to completion once, then keeps returning that result.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Port `then_skip`: only `false` is supported (BehaviorTree.CPP's default `true` returns
/// SKIPPED, which this engine does not have, so the tree loader rejects it).
///
/// | state | RunOnce |
/// |---|---|
/// | child not finished yet | ticks the child: Running, or its result (child reset) |
/// | child finished once | that result again, without ticking the child |
#[derive(Debug, Default, Clone)]
pub struct RunOnce {
    result: Option<Status>,
}

impl TreeNode for RunOnce {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if let Some(result) = self.result {
            return Ok(result);
        }
        let status = ctx.tick_child(0)?;
        if status.is_completed() {
            self.result = Some(status);
            ctx.reset_children();
        }
        Ok(status)
    }
}
