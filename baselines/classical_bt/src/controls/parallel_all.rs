//! ParallelAll: runs every child to completion, then decides by the number of failures.

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::status::Status;

use super::parallel::threshold;

/// Ticks every unfinished child on each tick until all have finished (port
/// `max_failures`, default 1; negative counts as in [`crate::controls::Parallel`]).
///
/// | after ticking every unfinished child | ParallelAll |
/// |---|---|
/// | every child skipped in this tick | Skipped |
/// | some child still Running | Running (finished children are not ticked again, skipped ones are) |
/// | all finished or skipped, failures >= `max_failures` | Failure; children reset |
/// | all finished or skipped, fewer failures | Success; children reset |
#[derive(Debug, Clone)]
pub struct ParallelAll {
    completed: Vec<bool>,
    failures: usize,
}

impl ParallelAll {
    /// A ParallelAll for `children` children.
    pub fn new(children: usize) -> Self {
        Self {
            completed: vec![false; children],
            failures: 0,
        }
    }
}

impl TreeNode for ParallelAll {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let n = ctx.child_count();
        let max_failures = threshold(ctx.input::<i32>("max_failures")?, n);
        if n < max_failures {
            return Err(ctx.error(BtErrorKind::Logic(format!(
                "ParallelAll has {n} children, fewer than max_failures {max_failures}"
            ))));
        }
        let mut done = 0;
        let mut skipped = 0;
        for i in 0..n {
            if !self.completed[i] {
                match ctx.tick_child(i)? {
                    Status::Success => self.completed[i] = true,
                    Status::Failure => {
                        self.completed[i] = true;
                        self.failures += 1;
                    }
                    Status::Skipped => skipped += 1,
                    _ => {}
                }
            }
            done += usize::from(self.completed[i]);
        }
        if skipped == n {
            return Ok(Status::Skipped);
        }
        if done + skipped < n {
            return Ok(Status::Running);
        }
        ctx.reset_children();
        self.completed.fill(false);
        let failed = self.failures >= max_failures;
        self.failures = 0;
        Ok(if failed {
            Status::Failure
        } else {
            Status::Success
        })
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.completed.fill(false);
        self.failures = 0;
    }
}
