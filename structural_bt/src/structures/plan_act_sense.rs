//! The P-A/S structure (paper Figure 12): its root, a sequence with iteration that executes
//! a plan one operator at a time.

use std::rc::Rc;

use classical_bt::{
    BtError, BtErrorKind, PortDecl, Status, TickCtx, TreeNode, input_port, input_port_of,
    output_port,
};

use super::routes::Route;
use crate::failure::{Failure, FailureReason, Reporter};
use crate::plan::{Next, Plan};

/// ```text
/// PlanActSense  (plan <- {plan}, plan_id <- {..}, operator -> {operator},
/// │              observation <- {observation}, last_error -> {..})
/// ├── [planning node   plan -> {plan}]      optional; without it the plan comes from an S-P
/// ├── acting node      handles="goto;turn"  operator <- {operator}
/// └── sensing node     handles="look"       input <- {operator}, output -> {observation}
/// ```
///
/// Control flow (Figure 12b). When it starts, a planning child (if any) is ticked until it
/// succeeds; then the plan is read from `plan` and execution starts at its first step.
/// Each tick then runs one iteration of "select the step's operator, dispatch it (write it
/// to `operator`) to the child whose `handles` names it, execute (tick that child), feed
/// back": a Running child makes the structure Running; an acting child's Success, or a
/// sensing child's Success with the observation it wrote to `observation`, selects the next
/// step (the observation picks the branch of a contingent plan). The structure is Running
/// after each step and Success when the plan is complete.
///
/// It fails, with the reason on `last_error` and to the failure observer, on an operator
/// no child handles, an observation without branch, a step without operator, a failed
/// action or sensing, or a planning failure. Halting it halts the running child once and
/// restarts it from the plan's start (reading the plan again).
///
/// Routing is filled in by [`crate::Framework::build`] from the children's `handles`. When
/// `plan_id` is connected to a periodic S-P structure's `plan_id`, a new plan made while
/// a step runs is taken when that step completes: execution restarts at the new plan's
/// first step on the next tick.
pub struct PlanActSense<P: Plan> {
    routes: Vec<Route>,
    reporter: Rc<Reporter>,
    step: Option<P::Step>,
    dispatched: Option<(usize, String)>,
    plan_id: Option<u64>,
}

impl<P: Plan> std::fmt::Debug for PlanActSense<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlanActSense")
            .field("routes", &self.routes)
            .field("step", &self.step)
            .finish()
    }
}

impl<P: Plan> PlanActSense<P> {
    pub(crate) fn new(routes: Vec<Route>, reporter: Rc<Reporter>) -> Self {
        Self {
            routes,
            reporter,
            step: None,
            dispatched: None,
            plan_id: None,
        }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        vec![
            input_port_of::<P>("plan").described("the plan to execute"),
            output_port::<P::Operator>("operator")
                .with_default("{operator}")
                .described("the operator dispatched to the acting or sensing child"),
            input_port_of::<P::Observation>("observation")
                .with_default("{observation}")
                .described("the observation a sensing child returned"),
            output_port::<Failure>("last_error").described("why the structure failed"),
            input_port::<u64>("plan_id")
                .with_default("0")
                .described("the S-P structure's plan count: a new plan is taken after the step"),
        ]
    }

    fn finish(&mut self, ctx: &mut TickCtx<'_>, status: Status) -> Result<Status, BtError> {
        self.step = None;
        self.dispatched = None;
        ctx.reset_children();
        Ok(status)
    }

    fn fail(&mut self, ctx: &mut TickCtx<'_>, reason: FailureReason) -> Result<Status, BtError> {
        self.finish(ctx, Status::Failure)?;
        self.reporter.fail(ctx, reason)
    }

    /// The `plan_id` now, or `None` before the S-P structure wrote one.
    fn current_plan_id(ctx: &mut TickCtx<'_>) -> Result<Option<u64>, BtError> {
        match ctx.input::<u64>("plan_id") {
            Ok(id) => Ok(Some(id)),
            Err(e) if matches!(e.kind, BtErrorKind::EmptyEntry { .. }) => Ok(None),
            Err(e) => Err(e),
        }
    }

    /// Runs the planning child, if any, and reads the plan's first step; or the status to
    /// return (the planning child is running or failed, or the plan is empty).
    fn start(&mut self, ctx: &mut TickCtx<'_>) -> Result<Result<P::Step, Status>, BtError> {
        if self.routes.first() == Some(&Route::Planning) {
            self.reporter.clear();
            match ctx.tick_child(0)? {
                Status::Success => ctx.halt_child(0),
                Status::Failure => {
                    let reason = self.reporter.child_reason(0);
                    return self.fail(ctx, reason).map(Err);
                }
                _ => return Ok(Err(Status::Running)),
            }
        }
        self.plan_id = Self::current_plan_id(ctx)?;
        match ctx.with_input("plan", |plan: &P| plan.start())? {
            Some(step) => Ok(Ok(step)),
            None => self.finish(ctx, Status::Success).map(Err),
        }
    }

    /// Selects the step's operator and dispatches it: writes it to `operator` and returns
    /// the child that handles it and the operator's name.
    fn dispatch(
        &mut self,
        ctx: &mut TickCtx<'_>,
        step: &P::Step,
    ) -> Result<Result<(usize, String), FailureReason>, BtError> {
        let selected = ctx.with_input("plan", |plan: &P| {
            let operator = plan.operator(step)?;
            Some((operator.clone(), plan.operator_name(operator).to_owned()))
        })?;
        let Some((operator, name)) = selected else {
            return Ok(Err(FailureReason::NoOperator(format!("{step:?}"))));
        };
        let Some(child) = self.routes.iter().position(|r| r.handles(&name)) else {
            return Ok(Err(FailureReason::UnknownOperator(name)));
        };
        ctx.set_output("operator", operator)?;
        Ok(Ok((child, name)))
    }

    /// Moves to the step after `step`, whose operator `name` child `child` has just
    /// executed: with the observation of a sensing child, or to a new plan's start.
    fn advance(
        &mut self,
        ctx: &mut TickCtx<'_>,
        step: &P::Step,
        child: usize,
        name: String,
    ) -> Result<Status, BtError> {
        if Self::current_plan_id(ctx)? != self.plan_id {
            self.step = None;
            return Ok(Status::Running);
        }
        let observation = match self.routes[child] {
            Route::Sensing(_) => Some(ctx.input::<P::Observation>("observation")?),
            _ => None,
        };
        match ctx.with_input("plan", |plan: &P| plan.next(step, observation.as_ref()))? {
            Next::Step(next) => {
                self.step = Some(next);
                Ok(Status::Running)
            }
            Next::Done => self.finish(ctx, Status::Success),
            Next::NoBranch => {
                let observation = match observation {
                    Some(z) => format!("{z:?}"),
                    None => "none (after an actuating operator)".to_owned(),
                };
                let reason = FailureReason::NoBranch {
                    operator: name,
                    observation,
                };
                self.fail(ctx, reason)
            }
        }
    }
}

impl<P: Plan> TreeNode for PlanActSense<P> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        // (1)-(2) the plan, from the planning child or the `plan` port
        let step = match self.step.clone() {
            Some(step) => step,
            None => match self.start(ctx)? {
                Ok(step) => {
                    self.step = Some(step.clone());
                    step
                }
                Err(status) => return Ok(status),
            },
        };
        // (3)/(5) select the step's operator and dispatch it
        let (child, name) = match self.dispatched.take() {
            Some(dispatched) => dispatched,
            None => match self.dispatch(ctx, &step)? {
                Ok(dispatched) => dispatched,
                Err(reason) => return self.fail(ctx, reason),
            },
        };
        // (4)/(6) execute it and take the feedback
        self.reporter.clear();
        match ctx.tick_child(child)? {
            Status::Success => ctx.halt_child(child),
            Status::Failure => {
                let reason = match self.reporter.child_reason(child) {
                    FailureReason::ActionFailed { reason, .. } => FailureReason::ActionFailed {
                        action: name,
                        reason,
                    },
                    other => other,
                };
                return self.fail(ctx, reason);
            }
            _ => {
                self.dispatched = Some((child, name));
                return Ok(Status::Running);
            }
        }
        self.advance(ctx, &step, child, name)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.step = None;
        self.dispatched = None;
    }
}
