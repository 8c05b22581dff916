//! The acting action node (paper Definition 14): runs an [`Actor`] on the operator of its
//! `operator` port until it succeeds or fails, and halts it cleanly.

use std::rc::Rc;

use classical_bt::{BtError, PortDecl, Status, TickCtx, TreeNode, input_port_of};

use super::handles_port;
use crate::actor::{Act, Actor};
use crate::failure::{FailureReason, Reporter};

/// Ports: `operator` (`A::Operator`, default `{operator}`, where a P-A/S structure writes
/// the operator it dispatches), `handles` (see the P-A/S structure).
///
/// First tick: [`Actor::start`]; later ticks while Running: [`Actor::resume`]; halted
/// while Running: [`Actor::halt`], once. An actor failure is a Failure with
/// [`FailureReason::ActionFailed`].
pub struct ActingNode<A> {
    actor: A,
    reporter: Rc<Reporter>,
}

impl<A> std::fmt::Debug for ActingNode<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ActingNode")
    }
}

impl<A: Actor> ActingNode<A> {
    pub(crate) fn new(actor: A, reporter: Rc<Reporter>) -> Self {
        Self { actor, reporter }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        vec![
            input_port_of::<A::Operator>("operator")
                .with_default("{operator}")
                .described("the operator to execute"),
            handles_port(),
        ]
    }
}

impl<A: Actor> TreeNode for ActingNode<A> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let resume = ctx.status() == Status::Running;
        let actor = &mut self.actor;
        let act = ctx.with_input("operator", |operator: &A::Operator| {
            if resume {
                actor.resume(operator)
            } else {
                actor.start(operator)
            }
        })?;
        Ok(match act {
            Act::Running => Status::Running,
            Act::Success => Status::Success,
            Act::Failure(reason) => {
                let action = ctx.name().to_owned();
                self.reporter
                    .leaf_failed(FailureReason::ActionFailed { action, reason });
                Status::Failure
            }
        })
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.actor.halt();
    }
}
