//! WhileDoElse: a reactive IfThenElse whose condition is re-checked on every tick.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Two or three children: condition, do, else. The condition is ticked on every tick; when
/// its answer changes, the branch that was running is halted.
///
/// | condition | WhileDoElse |
/// |---|---|
/// | Running | Running |
/// | Success | halts "else", ticks "do" and returns its status |
/// | Failure | halts "do", ticks "else" and returns its status; Failure when there is no "else" |
///
/// When the ticked branch finishes, all children are reset.
#[derive(Debug, Default, Clone)]
pub struct WhileDoElse;

impl TreeNode for WhileDoElse {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let three = ctx.child_count() == 3;
        let status = match ctx.tick_child(0)? {
            Status::Running => return Ok(Status::Running),
            Status::Success => {
                if three {
                    ctx.halt_child(2);
                }
                ctx.tick_child(1)?
            }
            _ if three => {
                ctx.halt_child(1);
                ctx.tick_child(2)?
            }
            _ => Status::Failure,
        };
        if status.is_completed() {
            ctx.reset_children();
        }
        Ok(status)
    }
}
