//! The planning customization point: a task's planner (the paper's RunPlanning).

/// Turns a planning problem into a plan, or explains why there is none (paper Definition 5:
/// `f_p(Π) = Δ` or failure).
pub trait Planner {
    /// The problem model, as a sensor generates it.
    type Problem: 'static;
    /// The plan: a [`crate::Plan`] when a P-A/S structure executes it.
    type Plan: 'static;

    /// Plans once; an `Err` is a planning failure with its reason.
    fn plan(&mut self, problem: &Self::Problem) -> Result<Self::Plan, String>;
}
