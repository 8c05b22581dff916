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
/// | Skipped | ticks the next child, as if this one were not there; Skipped after the last when every child of this run was skipped |
/// | Running | Running; the next tick resumes at this child |
/// | Success | Success; all children reset, the next tick starts at the first |
///
/// Halting it halts the running child and restarts it from the first child. Skipped
/// children are counted as in [`crate::controls::Sequence`].
#[derive(Debug, Default, Clone)]
pub struct Fallback {
    current: usize,
    skipped: usize,
}

impl TreeNode for Fallback {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if ctx.status() == Status::Idle {
            self.skipped = 0;
        }
        while self.current < ctx.child_count() {
            let status = ctx.tick_child(self.current)?;
            // The common case first, with one comparison.
            if status == Status::Failure {
                self.current += 1;
                continue;
            }
            match status {
                Status::Running => return Ok(Status::Running),
                Status::Success => {
                    ctx.reset_children();
                    self.current = 0;
                    return Ok(Status::Success);
                }
                _ => {
                    // Skipped (Idle is refused by the engine).
                    self.current += 1;
                    self.skipped += 1;
                }
            }
        }
        let all_skipped = self.skipped == ctx.child_count();
        ctx.reset_children();
        self.current = 0;
        self.skipped = 0;
        Ok(if all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        })
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.current = 0;
        self.skipped = 0;
    }
}
