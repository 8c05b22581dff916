//! SetBlackboard: writes a literal or a copy of another entry into an entry.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// BehaviorTree.CPP's SetBlackboard. Ports: `output_key`, the entry written (`key` or
/// `{key}`), and `value`, a literal or `{key}` of another entry.
///
/// | `value` | SetBlackboard |
/// |---|---|
/// | a literal | Success; the text is parsed into the entry's type when a port gave it one that can be written as text, and kept as text otherwise |
/// | `{key}` of an entry with a value | Success; the value is copied (text, or a type some [`crate::input_port`] declares, so it can be cloned) |
/// | `{key}` of an entry without a value | Failure |
///
/// Every write counts as an update for WasEntryUpdated and the other *Updated nodes.
#[derive(Debug, Clone)]
pub struct SetBlackboard {
    literal: Option<String>,
}

impl SetBlackboard {
    /// A node writing `literal`, or (None) copying the entry its `value` port names.
    pub fn new(literal: Option<String>) -> Self {
        Self { literal }
    }
}

impl TreeNode for SetBlackboard {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let target = ctx.entry_of("output_key")?;
        let written = match &self.literal {
            Some(text) => ctx.board().write_text(target, text).map(|()| true),
            None => {
                let source = ctx.entry_of("value")?;
                ctx.board().copy(source, target)
            }
        };
        match written {
            Ok(true) => Ok(Status::Success),
            Ok(false) => Ok(Status::Failure),
            Err(kind) => Err(ctx.error(kind)),
        }
    }
}
