//! Fallback: tries its children in order until one succeeds, resuming at the running one.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks children from the current one (the first, or the one that was Running) onwards.
///
/// | child returns | Fallback |
/// |---|---|
/// | Failure | ticks the next child in the same tick; Failure after the last (children reset) |
/// | Running | Running; the next tick resumes at this child |
/// | Success | Success; all children reset, the next tick starts at the first |
///
/// Halting it halts the running child and restarts it from the first child.
#[derive(Debug, Default, Clone)]
pub struct Fallback {
    current: usize,
}

impl TreeNode for Fallback {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        while self.current < ctx.child_count() {
            match ctx.tick_child(self.current)? {
                Status::Running => return Ok(Status::Running),
                Status::Success => {
                    ctx.reset_children();
                    self.current = 0;
                    return Ok(Status::Success);
                }
                _ => self.current += 1,
            }
        }
        ctx.reset_children();
        self.current = 0;
        Ok(Status::Failure)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.current = 0;
    }
}
