//! ForceSuccess: turns a finished child's result into Success.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// | child returns | ForceSuccess |
/// |---|---|
/// | Success or Failure | Success (child reset) |
/// | Running | Running |
#[derive(Debug, Default, Clone)]
pub struct ForceSuccess;

impl TreeNode for ForceSuccess {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if ctx.tick_child(0)? == Status::Running {
            return Ok(Status::Running);
        }
        ctx.reset_children();
        Ok(Status::Success)
    }
}
