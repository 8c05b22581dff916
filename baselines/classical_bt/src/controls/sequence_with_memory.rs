//! SequenceWithMemory: a sequence that does not restart after a failure.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::node::TreeNode;
use crate::status::Status;

/// Like [`crate::controls::Sequence`], but it remembers where it is across failures and
/// halts.
///
/// | child returns | SequenceWithMemory |
/// |---|---|
/// | Success, more children, child finished within this tick | Running with a wake-up: the tree ticks the root again at once and this node goes on with the next child |
/// | Success, more children, child had been Running | ticks the next child |
/// | Success, last child | Success (children reset, index back to the first) |
/// | Skipped | ticks the next child; after the last, Skipped when every child of this run was skipped, Success otherwise |
/// | Running | Running; the next tick resumes at this child |
/// | Failure | Failure; this child and later ones are reset, the next tick retries this child (earlier successes are not redone) |
///
/// Halting it halts the running child but keeps the index, as BehaviorTree.CPP does.
/// Skipped children are counted as in [`crate::controls::Sequence`].
#[derive(Debug, Default, Clone)]
pub struct SequenceWithMemory {
    current: usize,
    skipped: usize,
}

impl TreeNode for SequenceWithMemory {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if ctx.status() == Status::Idle {
            self.skipped = 0;
        }
        while self.current < ctx.child_count() {
            let previous = ctx.child_status(self.current);
            match ctx.tick_child(self.current)? {
                Status::Running => return Ok(Status::Running),
                Status::Failure => {
                    for j in self.current..ctx.child_count() {
                        ctx.halt_child(j);
                    }
                    return Ok(Status::Failure);
                }
                Status::Skipped => {
                    self.current += 1;
                    self.skipped += 1;
                }
                _ => {
                    self.current += 1;
                    if previous == Status::Idle && self.current < ctx.child_count() {
                        ctx.emit_wake_up();
                        return Ok(Status::Running);
                    }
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
            Status::Success
        })
    }
}
