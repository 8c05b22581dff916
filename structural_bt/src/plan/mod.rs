//! Task plans as a P-A/S structure executes them: the [`Plan`] trait and the framework's
//! three plan types (sequential, single next operator, contingent).

mod contingent;
mod next_operator;
mod sequential;

pub use contingent::{ContingentPlan, PolicyNode};
pub use next_operator::NextOperator;
pub use sequential::SequentialPlan;

use std::fmt::Debug;

/// A plan operator with a name, which routes it to the acting or sensing node that handles
/// it (used by the framework's own plan types).
pub trait Operator: Clone + 'static {
    /// The operator's name, such as `goto` or `listen`.
    fn name(&self) -> &str;
}

/// A plain name is an operator without parameters.
impl Operator for String {
    fn name(&self) -> &str {
        self
    }
}

/// Where execution goes after a step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Next<S> {
    /// Execute this step next.
    Step(S),
    /// The plan is complete.
    Done,
    /// The observation has no branch in the plan.
    NoBranch,
}

/// What a P-A/S structure needs from a plan: a start, the operator of each step, the
/// operator's name for routing, and the successor of a step given the observation of a
/// sensing operator (`None` after an actuating operator).
///
/// A planner's own plan type (for example a POMDP policy graph) implements this directly,
/// through a newtype when both the trait and the type are foreign, so it is executed
/// without copying it into [`ContingentPlan`].
pub trait Plan: 'static {
    /// The operators of the plan.
    type Operator: Clone + 'static;
    /// The observations that sensing operators return.
    type Observation: Clone + Debug + 'static;
    /// A position in the plan (an index, a policy-graph node).
    type Step: Clone + Debug + 'static;

    /// The first step, or `None` for an empty plan.
    fn start(&self) -> Option<Self::Step>;

    /// The operator of `step`; `None` at a leaf without operator (for example a
    /// depth-capped policy leaf), which the P-A/S structure reports as a failure.
    fn operator(&self, step: &Self::Step) -> Option<&Self::Operator>;

    /// The name that routes `operator` to its acting or sensing node.
    fn operator_name<'a>(&'a self, operator: &'a Self::Operator) -> &'a str;

    /// The step after `step`, given the observation if its operator was a sensing one.
    fn next(&self, step: &Self::Step, observation: Option<&Self::Observation>) -> Next<Self::Step>;
}
