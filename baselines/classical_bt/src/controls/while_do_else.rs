//! WhileDoElse: a reactive IfThenElse whose condition is re-checked on every tick.

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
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
/// | Skipped | an error, as in BehaviorTree.CPP (where the node then returns Idle, which is refused) |
///
/// When the result is anything but Running (Skipped from a branch included), all children
/// are reset.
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
            Status::Skipped => {
                return Err(ctx.error(BtErrorKind::Logic(
                    "the condition of a WhileDoElse was skipped".to_owned(),
                )));
            }
            _ if three => {
                ctx.halt_child(1);
                ctx.tick_child(2)?
            }
            _ => Status::Failure,
        };
        if status != Status::Running {
            ctx.reset_children();
        }
        Ok(status)
    }
}
