//! A synchronous action made from a closure (BehaviorTree.CPP's `SimpleActionNode`).

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::status::Status;

/// Runs its closure on every tick; the closure returns Success or Failure. Returning
/// Running is an error: an action that takes several ticks is a [`crate::StatefulAction`].
pub struct SimpleAction<F> {
    tick: F,
}

impl<F> std::fmt::Debug for SimpleAction<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SimpleAction")
    }
}

impl<F> SimpleAction<F>
where
    F: FnMut(&mut TickCtx<'_>) -> Result<Status, BtError>,
{
    /// An action that runs `tick`.
    pub fn new(tick: F) -> Self {
        Self { tick }
    }
}

impl<F> TreeNode for SimpleAction<F>
where
    F: FnMut(&mut TickCtx<'_>) -> Result<Status, BtError>,
{
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        match (self.tick)(ctx)? {
            Status::Running => Err(ctx.error(BtErrorKind::ReturnedRunning("synchronous action"))),
            status => Ok(status),
        }
    }
}
