//! The SubTree node: includes another tree, whose nodes use their own blackboard scope.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks the included tree's root and returns its status; resets it when it finishes.
/// Ports of the SubTree element remap the included tree's keys: `key="{outer}"` makes
/// `key` inside mean `outer` outside; `key="text"` sets `key` inside to that text.
#[derive(Debug, Default, Clone, Copy)]
pub struct SubTreeNode;

impl TreeNode for SubTreeNode {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let status = ctx.tick_child(0)?;
        if status.is_completed() {
            ctx.halt_child(0);
        }
        Ok(status)
    }
}
