//! A condition made from a closure (BehaviorTree.CPP's `SimpleConditionNode`).

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Success when its closure answers true, Failure when false; never Running.
pub struct SimpleCondition<F> {
    check: F,
}

impl<F> std::fmt::Debug for SimpleCondition<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SimpleCondition")
    }
}

impl<F> SimpleCondition<F>
where
    F: FnMut(&mut TickCtx<'_>) -> Result<bool, BtError>,
{
    /// A condition that evaluates `check`.
    pub fn new(check: F) -> Self {
        Self { check }
    }
}

impl<F> TreeNode for SimpleCondition<F>
where
    F: FnMut(&mut TickCtx<'_>) -> Result<bool, BtError>,
{
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        Ok(if (self.check)(ctx)? {
            Status::Success
        } else {
            Status::Failure
        })
    }
}
