//! KeepRunningUntilFailure: restarts a succeeding child until it fails.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// | child returns | KeepRunningUntilFailure |
/// |---|---|
/// | Success | Running (child reset, ticked again next tick) |
/// | Failure | Failure (child reset) |
/// | Running | Running |
/// | Skipped | Running (as in BehaviorTree.CPP, which returns the Running it set at the start of the tick) |
#[derive(Debug, Default, Clone)]
pub struct KeepRunningUntilFailure;

impl TreeNode for KeepRunningUntilFailure {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = match ctx.tick_child(0)? {
            Status::Success => Status::Running,
            Status::Failure => Status::Failure,
            Status::Skipped => return Ok(Status::Running),
            other => return Ok(other),
        };
        ctx.reset_children();
        Ok(status)
    }
}
