//! Script: an action that runs a script and succeeds.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Runs the script of its `code` port and returns Success; a script error is a tick error.
#[derive(Debug, Default, Clone, Copy)]
pub struct ScriptNode;

impl TreeNode for ScriptNode {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        ctx.run_script("code")?;
        Ok(Status::Success)
    }
}
