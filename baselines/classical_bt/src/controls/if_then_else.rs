//! IfThenElse: a condition child chooses between a "then" and an optional "else" child.

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::status::Status;

/// Two or three children: condition, then, else. The condition is ticked only at the start
/// of a run (it is not re-checked while the chosen branch runs).
///
/// | condition | IfThenElse |
/// |---|---|
/// | Running | Running |
/// | Success | ticks "then" and returns its status |
/// | Failure | ticks "else" and returns its status; Failure when there is no "else" |
/// | Skipped | an error, as in BehaviorTree.CPP ("Something unexpected happened") |
///
/// When the chosen branch returns anything but Running (Skipped included, which the
/// IfThenElse then returns), all children are reset.
#[derive(Debug, Default, Clone)]
pub struct IfThenElse {
    branch: usize,
}

impl TreeNode for IfThenElse {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if self.branch == 0 {
            match ctx.tick_child(0)? {
                Status::Success => self.branch = 1,
                Status::Failure if ctx.child_count() == 3 => self.branch = 2,
                Status::Skipped => {
                    return Err(ctx.error(BtErrorKind::Logic(
                        "the condition of an IfThenElse was skipped".to_owned(),
                    )));
                }
                status => return Ok(status),
            }
        }
        let status = ctx.tick_child(self.branch)?;
        if status != Status::Running {
            ctx.reset_children();
            self.branch = 0;
        }
        Ok(status)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.branch = 0;
    }
}
