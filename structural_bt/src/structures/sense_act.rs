//! The S-A structure (paper Figure 13): sense a condition, react.

use std::rc::Rc;

use classical_bt::{BtError, PortDecl, Status, TickCtx, TreeNode, output_port};

use crate::failure::{Failure, Reporter};

/// ```text
/// SenseAct  (last_error -> {..})
/// ├── sensing condition   output   -> {reaction}
/// └── acting node         operator <- {reaction}
/// ```
///
/// Control flow (Figure 13b), on every tick (the pipeline is periodic): the tick goes to
/// the sensing condition; if the condition does not hold, the structure returns Failure
/// (halting a reaction still running); if it holds, the condition writes the reaction and
/// the tick goes on to the acting node, whose status the structure returns. A failing
/// actor, or a sensor error, makes it fail with that reason on `last_error` and to the
/// failure observer. Several S-A structures under a ReactiveFallback form a prioritized
/// reactive layer: an earlier one that triggers halts a later one that is running.
#[derive(Debug)]
pub struct SenseAct {
    reporter: Rc<Reporter>,
}

impl SenseAct {
    pub(crate) fn new(reporter: Rc<Reporter>) -> Self {
        Self { reporter }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        vec![output_port::<Failure>("last_error").described("why the structure failed")]
    }
}

impl TreeNode for SenseAct {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        self.reporter.clear();
        match ctx.tick_child(0)? {
            Status::Success => {}
            Status::Failure => {
                ctx.reset_children();
                return match self.reporter.take_pending() {
                    Some(reason) => self.reporter.fail(ctx, reason),
                    None => Ok(Status::Failure),
                };
            }
            _ => return Ok(Status::Running),
        }
        match ctx.tick_child(1)? {
            Status::Success => {
                ctx.reset_children();
                Ok(Status::Success)
            }
            Status::Failure => {
                let reason = self.reporter.child_reason(1);
                ctx.reset_children();
                self.reporter.fail(ctx, reason)
            }
            _ => Ok(Status::Running),
        }
    }
}
