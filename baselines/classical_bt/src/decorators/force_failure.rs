//! ForceFailure: turns a finished child's result into Failure.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// | child returns | ForceFailure |
/// |---|---|
/// | Success or Failure | Failure (child reset) |
/// | Running or Skipped | the same |
#[derive(Debug, Default, Clone)]
pub struct ForceFailure;

impl TreeNode for ForceFailure {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = ctx.tick_child(0)?;
        if !status.is_completed() {
            return Ok(status);
        }
        ctx.reset_children();
        Ok(Status::Failure)
    }
}
