//! AlwaysSuccess and AlwaysFailure: leaves with a fixed result.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Returns Success on every tick.
#[derive(Debug, Default, Clone, Copy)]
pub struct AlwaysSuccess;

impl TreeNode for AlwaysSuccess {
    fn tick(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
        Ok(Status::Success)
    }
}

/// Returns Failure on every tick.
#[derive(Debug, Default, Clone, Copy)]
pub struct AlwaysFailure;

impl TreeNode for AlwaysFailure {
    fn tick(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
        Ok(Status::Failure)
    }
}
