//! Parallel: ticks all unfinished children and decides by success and failure thresholds.

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::status::Status;

/// Ticks, in order, every child that has not finished yet in the current run, and checks
/// its thresholds after each child (ports `success_count`, default -1, and
/// `failure_count`, default 1; a negative count `k` means `N + k + 1`, so -1 is "all").
///
/// | after each child | Parallel |
/// |---|---|
/// | successes reach `success_count`, or (`success_count` negative) successes plus the children skipped in this tick do | Success at once (later children not ticked); running children halted, all reset |
/// | failures reach `failure_count`, or too few children are left to reach `success_count` | Failure at once; running children halted, all reset |
/// | neither | goes on; after the last child, Skipped when every child was skipped in this tick, Running otherwise |
///
/// Finished children are not ticked again until the Parallel finishes or is halted; skipped
/// ones are ticked again on the next tick. A threshold larger than the number of children
/// is an error.
#[derive(Debug, Clone)]
pub struct Parallel {
    completed: Vec<bool>,
    successes: usize,
    failures: usize,
}

impl Parallel {
    /// A Parallel for `children` children.
    pub fn new(children: usize) -> Self {
        Self {
            completed: vec![false; children],
            successes: 0,
            failures: 0,
        }
    }

    fn clear(&mut self) {
        self.completed.fill(false);
        self.successes = 0;
        self.failures = 0;
    }
}

/// Resolves a BehaviorTree.CPP threshold: negative counts from the number of children.
pub(crate) fn threshold(count: i32, children: usize) -> usize {
    if count < 0 {
        (children as i64 + count as i64 + 1).max(0) as usize
    } else {
        count as usize
    }
}

impl TreeNode for Parallel {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let n = ctx.child_count();
        let success_count = ctx.input::<i32>("success_count")?;
        let need_success = threshold(success_count, n);
        let need_failure = threshold(ctx.input::<i32>("failure_count")?, n);
        if n < need_success || n < need_failure {
            return Err(ctx.error(BtErrorKind::Logic(format!(
                "Parallel has {n} children, fewer than its thresholds (success {need_success}, \
                 failure {need_failure})"
            ))));
        }
        let mut skipped = 0;
        for i in 0..n {
            if !self.completed[i] {
                match ctx.tick_child(i)? {
                    Status::Skipped => skipped += 1,
                    Status::Success => {
                        self.completed[i] = true;
                        self.successes += 1;
                    }
                    Status::Failure => {
                        self.completed[i] = true;
                        self.failures += 1;
                    }
                    _ => {}
                }
            }
            if self.successes >= need_success
                || success_count < 0 && self.successes + skipped >= need_success
            {
                self.clear();
                ctx.reset_children();
                return Ok(Status::Success);
            }
            if n - self.failures < need_success || self.failures == need_failure {
                self.clear();
                ctx.reset_children();
                return Ok(Status::Failure);
            }
        }
        Ok(if skipped == n {
            Status::Skipped
        } else {
            Status::Running
        })
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.clear();
    }
}
