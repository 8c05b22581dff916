//! The S-P structure (paper Figure 11): sense, then plan.

use std::rc::Rc;
use std::time::Duration;

use classical_bt::{
    BtError, FromPortStr, PortDecl, Status, TickCtx, TreeNode, input_port, output_port,
};

use crate::failure::{Failure, Reporter};

/// When an S-P structure senses and plans again (port `replan`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Replan {
    /// One-shot (`once`, the default): senses and plans when ticked from Idle, that is each
    /// time its parent starts it (under a Sequence: once per run of the sequence); ticked
    /// again while it still holds its Success, it keeps its plan. Reactive parents
    /// (ReactiveSequence, ReactiveFallback) reset their other children on every tick, so
    /// under them it plans on every tick.
    Once,
    /// Periodic: re-senses and re-plans on every tick (`tick`, or `0`), or when at least
    /// this long has passed since its last plan (milliseconds, such as `500`), whatever its
    /// status; otherwise it succeeds at once, keeping its plan.
    Every(Duration),
}

impl FromPortStr for Replan {
    fn from_port_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "once" => Ok(Replan::Once),
            "tick" => Ok(Replan::Every(Duration::ZERO)),
            other => Duration::from_port_str(other)
                .map(Replan::Every)
                .map_err(|e| format!("expected `once`, `tick` or milliseconds: {e}")),
        }
    }
}

/// ```text
/// SensePlan  (replan = once | tick | <msec>, plan_id -> {..}, last_error -> {..})
/// ├── sensing node    output  -> {problem}
/// └── planning node   problem <- {problem}, plan -> {plan}
/// ```
///
/// Control flow (Figure 11b): the tick goes to the sensing node, which formulates the
/// problem and returns Success; then to the planning node, which writes the plan and
/// returns Success; the structure returns Success. A child still Running makes it Running
/// (resumed at that child). A failing child makes it fail with the child's reason
/// (sensing or planning failure) on `last_error` and to the failure observer. Each new plan
/// increments `plan_id`, by which a P-A/S structure executing an older plan notices it.
#[derive(Debug)]
pub struct SensePlan {
    reporter: Rc<Reporter>,
    current: usize,
    planned_at: Option<Duration>,
    plans: u64,
}

impl SensePlan {
    pub(crate) fn new(reporter: Rc<Reporter>) -> Self {
        Self {
            reporter,
            current: 0,
            planned_at: None,
            plans: 0,
        }
    }

    pub(crate) fn ports() -> Vec<PortDecl> {
        vec![
            input_port::<Replan>("replan")
                .with_default("once")
                .described("`once`, `tick`, or the re-planning period in milliseconds"),
            output_port::<Failure>("last_error").described("why the structure failed"),
            output_port::<u64>("plan_id")
                .described("counts the plans made, so a P-A/S structure sees a new one"),
        ]
    }

    /// Whether a structure that already holds a plan keeps it on this tick.
    fn keeps_plan(&self, ctx: &mut TickCtx<'_>) -> Result<bool, BtError> {
        if self.current > 0 {
            return Ok(false);
        }
        Ok(match ctx.input::<Replan>("replan")? {
            Replan::Once => ctx.status() == Status::Success,
            Replan::Every(period) => self
                .planned_at
                .is_some_and(|at| ctx.now().saturating_sub(at) < period),
        })
    }
}

impl TreeNode for SensePlan {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        if self.keeps_plan(ctx)? {
            return Ok(Status::Success);
        }
        while self.current < ctx.child_count() {
            self.reporter.clear();
            match ctx.tick_child(self.current)? {
                Status::Success => self.current += 1,
                Status::Failure => {
                    let reason = self.reporter.child_reason(self.current);
                    self.current = 0;
                    ctx.reset_children();
                    return self.reporter.fail(ctx, reason);
                }
                _ => return Ok(Status::Running),
            }
        }
        self.current = 0;
        self.planned_at = Some(ctx.now());
        self.plans += 1;
        if ctx.has_port("plan_id") {
            ctx.set_output("plan_id", self.plans)?;
        }
        ctx.reset_children();
        Ok(Status::Success)
    }

    fn halt(&mut self, _: &mut TickCtx<'_>) {
        self.current = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replan_is_once_tick_or_milliseconds() {
        assert_eq!(Replan::from_port_str("once"), Ok(Replan::Once));
        assert_eq!(
            Replan::from_port_str("tick"),
            Ok(Replan::Every(Duration::ZERO))
        );
        assert_eq!(
            Replan::from_port_str(" 250 "),
            Ok(Replan::Every(Duration::from_millis(250)))
        );
        assert!(Replan::from_port_str("often").is_err());
    }
}
