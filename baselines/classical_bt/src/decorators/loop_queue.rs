//! LoopInt, LoopDouble, LoopString, LoopBool: tick the child once per item of a queue.

use std::collections::VecDeque;

use crate::context::TickCtx;
use crate::error::{BtError, BtErrorKind};
use crate::node::TreeNode;
use crate::ports::FromPortStr;
use crate::status::Status;

/// BehaviorTree.CPP's `LoopNode<T>`. Ports: `queue` (a `VecDeque<T>` entry as `{key}`, or a
/// literal such as `1;2;3`), `value` (output: the item taken) and `if_empty` (`SUCCESS`,
/// `FAILURE` or `SKIPPED`; default `SUCCESS`).
///
/// While the child is not Running, each tick takes the next item off the front of the
/// queue, writes it to `value` and ticks the child; a remapped queue is consumed in place
/// (another node can refill it; an entry without a value is an empty queue), a literal one
/// is copied afresh at the start of each run.
///
/// | when | Loop |
/// |---|---|
/// | no item left and the child not Running | `if_empty` |
/// | child returns Success, Skipped or Running | Running (the next item on the next tick) |
/// | child returns Failure | Failure |
#[derive(Debug, Clone)]
pub struct Loop<T> {
    child_running: bool,
    literal: VecDeque<T>,
}

impl<T> Default for Loop<T> {
    fn default() -> Self {
        Self {
            child_running: false,
            literal: VecDeque::new(),
        }
    }
}

impl<T: FromPortStr + Clone + 'static> TreeNode for Loop<T> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let remapped = ctx.is_remapped("queue");
        if ctx.status() == Status::Idle {
            self.child_running = false;
            if !remapped {
                let literal = &mut self.literal;
                ctx.with_input("queue", |q: &VecDeque<T>| literal.clone_from(q))?;
            }
        }
        let mut popped = false;
        if !self.child_running {
            let item = if remapped {
                match ctx.with_inout("queue", |q: &mut VecDeque<T>| q.pop_front()) {
                    Ok(item) => item,
                    Err(e) if matches!(e.kind, BtErrorKind::EmptyEntry { .. }) => None,
                    Err(e) => return Err(e),
                }
            } else {
                self.literal.pop_front()
            };
            if let Some(item) = item {
                popped = true;
                if ctx.has_port("value") {
                    ctx.set_output("value", item)?;
                }
            }
        }
        if !popped && !self.child_running {
            return ctx.input::<Status>("if_empty");
        }
        let status = ctx.tick_child(0)?;
        self.child_running = status == Status::Running;
        if status.is_completed() {
            ctx.reset_children();
        }
        Ok(if status == Status::Failure {
            Status::Failure
        } else {
            Status::Running
        })
    }
}
