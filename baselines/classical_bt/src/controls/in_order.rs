//! The tick of Sequence and Fallback, which differ only in the child status that moves
//! on to the next child: children in order from the current one, resuming at a running
//! child without re-ticking the ones before it.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::status::Status;

/// Where a Sequence or Fallback is in its children: the current child and how many were
/// skipped in this run.
#[derive(Debug, Default, Clone)]
pub(crate) struct InOrder {
    current: usize,
    skipped: usize,
}

impl InOrder {
    /// Ticks children from the current one. A child returning `pass` (Success for a
    /// Sequence, Failure for a Fallback) or Skipped lets the next child tick in the same
    /// tick; Running returns Running and the next tick resumes at that child; the other
    /// finished status resets all children and is returned. After the last child, all
    /// children are reset and the result is `pass`, or Skipped when every child of the run
    /// was skipped. `ASYNC`: a child that was Idle and returned `pass`, with more children
    /// after it, makes the tick return Running with a wake-up instead.
    #[inline(always)]
    pub(crate) fn tick<const ASYNC: bool>(
        &mut self,
        ctx: &mut TickCtx<'_>,
        pass: Status,
    ) -> Result<Status, BtError> {
        if ctx.status() == Status::Idle {
            self.skipped = 0;
        }
        let count = ctx.child_count();
        // The current child is kept in a local and stored back when the tick returns.
        let mut current = self.current;
        // The result, and whether a child ended the run before the last one.
        let (finished, early) = loop {
            if current >= count {
                let all_skipped = self.skipped == count;
                break (if all_skipped { Status::Skipped } else { pass }, false);
            }
            let was_idle = ASYNC && ctx.child_status(current) == Status::Idle;
            let status = match ctx.tick_child(current) {
                Ok(status) => status,
                Err(e) => {
                    self.current = current;
                    return Err(e);
                }
            };
            // The common case first, with one comparison.
            if status == pass {
                current += 1;
                if was_idle && current < count {
                    self.current = current;
                    ctx.emit_wake_up();
                    return Ok(Status::Running);
                }
                continue;
            }
            match status {
                Status::Running => {
                    self.current = current;
                    return Ok(Status::Running);
                }
                Status::Success | Status::Failure => break (status, true),
                _ => {
                    // Skipped (Idle is refused by the engine).
                    current += 1;
                    self.skipped += 1;
                }
            }
        };
        // A child is Running only if it returned Running (then the tick returned above) or
        // it was Running and returned Skipped (counted in `skipped`): without skipped
        // children, none is Running, and the reset need not read their statuses.
        if self.skipped == 0 {
            ctx.reset_children_none_running();
        } else {
            ctx.reset_children();
        }
        self.current = 0;
        // As in BehaviorTree.CPP, the count of skipped children survives a run that ended
        // early: it starts over only from Idle.
        if !early {
            self.skipped = 0;
        }
        Ok(finished)
    }

    /// Restarts from the first child.
    pub(crate) fn halt(&mut self) {
        self.current = 0;
        self.skipped = 0;
    }
}
