//! The planning action node (paper Definition 13): runs a [`Planner`] on the problem of its
//! `problem` port and writes the plan to its `plan` port.

use std::rc::Rc;

use classical_bt::{BtError, PortDecl, Status, TickCtx, TreeNode, input_port_of, output_port};

use crate::failure::{FailureReason, Reporter};
use crate::planner::Planner;

/// Ports: `problem` (`P::Problem`, required), `plan` (`P::Plan`).
///
/// Each tick plans once: Success after writing `plan`; Failure with
/// [`FailureReason::PlanningFailed`] when the planner finds no plan.
pub struct PlanningNode<P> {
    planner: P,
    reporter: Rc<Reporter>,
}

impl<P> std::fmt::Debug for PlanningNode<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("PlanningNode")
    }
}

impl<P: Planner> PlanningNode<P> {
    pub(crate) fn new(planner: P, reporter: Rc<Reporter>) -> Self {
        Self { planner, reporter }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        vec![
            input_port_of::<P::Problem>("problem").described("the problem to plan for"),
            output_port::<P::Plan>("plan").described("the plan found"),
        ]
    }
}

impl<P: Planner> TreeNode for PlanningNode<P> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        let planner = &mut self.planner;
        match ctx.with_input("problem", |problem: &P::Problem| planner.plan(problem))? {
            Ok(plan) => {
                ctx.set_output("plan", plan)?;
                Ok(Status::Success)
            }
            Err(reason) => {
                self.reporter
                    .leaf_failed(FailureReason::PlanningFailed(reason));
                Ok(Status::Failure)
            }
        }
    }
}
