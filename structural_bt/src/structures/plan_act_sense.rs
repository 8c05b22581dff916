//! The P-A/S structure (paper Figure 12): its root, a sequence with iteration that executes
//! a plan one operator at a time.

use std::rc::Rc;

use classical_bt::{
    BtError, BtErrorKind, FromPortStr, PortDecl, Status, TickCtx, TreeNode, input_port,
    input_port_of, output_port,
};

use super::routes::Route;
use crate::failure::{Failure, FailureReason, Reporter};
use crate::plan::{Next, Plan};

/// What a P-A/S structure does with its plan when it is halted while Running (port
/// `on_halt`, read when a plan starts).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OnHalt {
    /// `restart` (the default): halting forgets the position in the plan; the next tick
    /// starts over from the plan's first step (running the planning child again, if any).
    Restart,
    /// `resume`: halting halts the running operator and keeps the plan and the step it was
    /// at; the next tick dispatches that step's operator again (its actor starts anew) and
    /// execution goes on from there, without planning again. The paper's Terminate of the
    /// hybrid paradigm (Algorithm 3): a reaction ends only the running action. If the S-P
    /// structure made a new plan meanwhile (`plan_id` changed), the new plan starts instead.
    Resume,
}

impl FromPortStr for OnHalt {
    fn from_port_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "restart" => Ok(OnHalt::Restart),
            "resume" => Ok(OnHalt::Resume),
            other => Err(format!("expected `restart` or `resume`, found `{other}`")),
        }
    }
}

/// ```text
/// PlanActSense  (plan <- {plan}, plan_id <- {..}, operator -> {operator},
/// │              observation <- {observation}, on_halt = restart | resume,
/// │              last_error -> {..})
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
/// action or sensing, or a planning failure. Halting it halts the running child once;
/// then, as `on_halt` says ([`OnHalt`]), the next tick restarts from the plan's start
/// (reading the plan again; the default) or resumes at the interrupted step.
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
    on_halt: OnHalt,
    interrupted: Option<P::Step>,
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
            on_halt: OnHalt::Restart,
            interrupted: None,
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
            input_port::<OnHalt>("on_halt")
                .with_default("restart")
                .described("`restart` the plan or `resume` the interrupted step after a halt"),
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
        self.on_halt = ctx.input::<OnHalt>("on_halt")?;
        match ctx.with_input("plan", |plan: &P| plan.start())? {
            Some(step) => Ok(Ok(step)),
            None => self.finish(ctx, Status::Success).map(Err),
        }
    }

    /// The step a halt interrupted (in resume mode), if the plan is still the one it belongs
    /// to.
    fn interrupted(&mut self, ctx: &mut TickCtx<'_>) -> Result<Option<P::Step>, BtError> {
        match self.interrupted.take() {
            Some(step) if Self::current_plan_id(ctx)? == self.plan_id => Ok(Some(step)),
            _ => Ok(None),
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
        // (1)-(2) the plan, from the planning child or the `plan` port; or, after a halt in
        // resume mode, the interrupted step
        let step = match self.step.clone() {
            Some(step) => step,
            None => {
                let step = match self.interrupted(ctx)? {
                    Some(step) => step,
                    None => match self.start(ctx)? {
                        Ok(step) => step,
                        Err(status) => return Ok(status),
                    },
                };
                self.step = Some(step.clone());
                step
            }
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

    /// The engine has halted the running child; restart mode forgets the step, resume
    /// mode keeps it for the next tick.
    fn halt(&mut self, _: &mut TickCtx<'_>) {
        let step = self.step.take();
        self.dispatched = None;
        if self.on_halt == OnHalt::Resume {
            self.interrupted = step;
        }
    }
}
