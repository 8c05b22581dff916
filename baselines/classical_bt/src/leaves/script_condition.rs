//! ScriptCondition: a condition whose answer is a script's value.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Runs the script of its `code` port: Success if its value is true, Failure if false; a
/// value that is not a boolean is a tick error.
#[derive(Debug, Default, Clone, Copy)]
pub struct ScriptCondition;

impl TreeNode for ScriptCondition {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        Ok(if ctx.check_script("code")? {
            Status::Success
        } else {
            Status::Failure
        })
    }
}
