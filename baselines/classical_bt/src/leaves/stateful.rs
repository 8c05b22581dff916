//! Stateful actions: work that spans several ticks (BehaviorTree.CPP's
//! `StatefulActionNode`).

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// An action that starts, keeps running over several ticks, and can be halted.
///
/// - first tick (node Idle): [`StatefulAction::on_start`];
/// - later ticks while Running: [`StatefulAction::on_running`];
/// - halted while Running: [`StatefulAction::on_halted`], once.
pub trait StatefulAction {
    /// Starts the action: Running to be ticked again, or finishes at once.
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError>;
    /// Continues the action.
    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError>;
    /// Stops the action cleanly (for example stops the robot).
    fn on_halted(&mut self, ctx: &mut TickCtx<'_>) {
        let _ = ctx;
    }
}

/// Wraps a [`StatefulAction`] as a tree node.
#[derive(Debug)]
pub struct StatefulNode<A> {
    action: A,
}

impl<A: StatefulAction> StatefulNode<A> {
    /// A node driving `action`.
    pub fn new(action: A) -> Self {
        Self { action }
    }
}

impl<A: StatefulAction> TreeNode for StatefulNode<A> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if ctx.status() == Status::Running {
            self.action.on_running(ctx)
        } else {
            self.action.on_start(ctx)
        }
    }

    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        self.action.on_halted(ctx);
    }
}
