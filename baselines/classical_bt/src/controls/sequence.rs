//! Sequence: ticks its children in order, resuming at the running child.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the current one (the first, or the one that was Running) onwards.
///
/// | child returns | Sequence |
/// |---|---|
/// | Success | ticks the next child in the same tick; Success after the last |
/// | Running | Running; the next tick resumes at this child (earlier children are not re-ticked) |
/// | Failure | Failure; all children reset, the next tick starts at the first |
///
/// Halting it halts the running child and restarts it from the first child.
#[derive(Debug, Default, Clone)]
pub struct Sequence {
    current: usize,
}

impl TreeNode for Sequence {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        while self.current < ctx.child_count() {
            match ctx.tick_child(self.current)? {
                Status::Running => return Ok(Status::Running),
                Status::Failure => {
                    ctx.reset_children();
                    self.current = 0;
                    return Ok(Status::Failure);
                }
                _ => self.current += 1,
            }
        }
        ctx.reset_children();
        self.current = 0;
        Ok(Status::Success)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.current = 0;
    }
}
