//! ForceSuccess: turns a finished child's result into Success.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// | child returns | ForceSuccess |
/// |---|---|
/// | Success or Failure | Success (child reset) |
/// | Running or Skipped | the same |
#[derive(Debug, Default, Clone)]
pub struct ForceSuccess;

impl TreeNode for ForceSuccess {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = ctx.tick_child(0)?;
        if !status.is_completed() {
            return Ok(status);
        }
        ctx.reset_children();
        Ok(Status::Success)
    }
}
