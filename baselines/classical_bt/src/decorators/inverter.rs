//! Inverter: swaps its child's Success and Failure.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// | child returns | Inverter |
/// |---|---|
/// | Success | Failure (child reset) |
/// | Failure | Success (child reset) |
/// | Running or Skipped | the same |
#[derive(Debug, Default, Clone)]
pub struct Inverter;

impl TreeNode for Inverter {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = match ctx.tick_child(0)? {
            Status::Success => Status::Failure,
            Status::Failure => Status::Success,
            other => return Ok(other),
        };
        ctx.reset_children();
        Ok(status)
    }
}
