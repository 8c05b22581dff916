//! UnsetBlackboard: removes the value of an entry.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// BehaviorTree.CPP's UnsetBlackboard. Port `key`: the entry (`key` or `{key}`). Always
/// Success; the entry then reads as missing, and WasEntryUpdated and the other *Updated
/// nodes see it as absent until it is written again.
#[derive(Debug, Default, Clone)]
pub struct UnsetBlackboard;

impl TreeNode for UnsetBlackboard {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let entry = ctx.entry_of("key")?;
        ctx.board().unset(entry);
        Ok(Status::Success)
    }
}
