//! Precondition: ticks its child only if a script is true.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Checks the script of port `if` when its child is not running: if true, ticks the child
/// and returns its status (resetting it when it finishes); if false, returns the status of
/// port `else` (default FAILURE) without ticking the child. Once the child runs, the
/// script is not checked again until the child finishes. As in BehaviorTree.CPP, halting
/// the node does not forget that the child was running, so the first tick after a halt
/// does not check the script.
#[derive(Debug, Default, Clone, Copy)]
pub struct Precondition {
    child_running: bool,
}

impl TreeNode for Precondition {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let otherwise = ctx.input::<Status>("else")?;
        if !self.child_running {
            self.child_running = ctx.check_script("if")?;
            if !self.child_running {
                return Ok(otherwise);
            }
        }
        let status = ctx.tick_child(0)?;
        if status.is_completed() {
            ctx.reset_children();
            self.child_running = false;
        }
        Ok(status)
    }
}
