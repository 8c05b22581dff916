//! A sequential plan: an ordered list of operators (hierarchical planning, paper
//! Definition 4).

use super::{Next, Operator, Plan};

/// Operators executed in order; observations of sensing operators are not used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SequentialPlan<O> {
    /// The operators, first to last.
    pub operators: Vec<O>,
}

impl<O> SequentialPlan<O> {
    /// A plan of `operators` in order.
    pub fn new(operators: Vec<O>) -> Self {
        Self { operators }
    }
}

impl<O: Operator> Plan for SequentialPlan<O> {
    type Operator = O;
    type Observation = ();
    type Step = usize;

    fn start(&self) -> Option<usize> {
        (!self.operators.is_empty()).then_some(0)
    }

    fn operator(&self, step: &usize) -> Option<&O> {
        self.operators.get(*step)
    }

    fn operator_name<'a>(&'a self, operator: &'a O) -> &'a str {
        operator.name()
    }

    fn next(&self, step: &usize, _: Option<&()>) -> Next<usize> {
        if step + 1 < self.operators.len() {
            Next::Step(step + 1)
        } else {
            Next::Done
        }
    }
}
