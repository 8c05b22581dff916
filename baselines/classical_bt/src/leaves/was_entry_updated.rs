//! WasEntryUpdated: whether an entry was written since this node last looked.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// BehaviorTree.CPP's WasEntryUpdated. Port `entry` (`key` or `{key}`). It remembers the
/// entry's write count ([`crate::BlackboardScope::sequence_id`]) from its last tick.
///
/// | entry | WasEntryUpdated |
/// |---|---|
/// | written since the last tick (or ever, on the first tick) | Success |
/// | not written since | Failure |
/// | removed or never created | Failure (the remembered count is kept) |
#[derive(Debug, Default, Clone)]
pub struct WasEntryUpdated {
    seen: u64,
}

impl TreeNode for WasEntryUpdated {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let entry = ctx.entry_of("entry")?;
        Ok(match ctx.board().sequence_id(entry) {
            Some(current) if std::mem::replace(&mut self.seen, current) != current => {
                Status::Success
            }
            _ => Status::Failure,
        })
    }
}
