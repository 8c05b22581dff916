//! A single next operator: the plan of one online planning step (paper Algorithm 5,
//! `Δ = a*_t`).

use super::{Next, Operator, Plan};

/// One operator, executed once.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NextOperator<O>(pub O);

impl<O: Operator> Plan for NextOperator<O> {
    type Operator = O;
    type Observation = ();
    type Step = ();

    fn start(&self) -> Option<()> {
        Some(())
    }

    fn operator(&self, _: &()) -> Option<&O> {
        Some(&self.0)
    }

    fn operator_name<'a>(&'a self, operator: &'a O) -> &'a str {
        operator.name()
    }

    fn next(&self, _: &(), _: Option<&()>) -> Next<()> {
        Next::Done
    }
}
