//! Demo classical-bt implementation: a tree of stock nodes loaded from `demo.xml`, with one
//! task-written condition.

use classical_bt::{Factory, Status};

use super::domain::{Goal, reached};

/// Builds the demo tree and ticks it once.
pub fn run(goal: &Goal) -> Status {
    let mut factory = Factory::new();
    let done = reached(goal, 0.0);
    factory.register_simple_condition("Reached", vec![], move |_| done);
    let mut tree = factory
        .build_from_file("analysis/demo/demo.xml".as_ref())
        .expect("the demo tree loads");
    tree.tick_once().unwrap_or(Status::Failure)
}
