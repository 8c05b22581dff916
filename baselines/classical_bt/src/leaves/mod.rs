//! Leaf nodes: actions and conditions, written as closures or small trait impls.

mod always;
mod simple_action;
mod simple_condition;
mod stateful;

pub use always::{AlwaysFailure, AlwaysSuccess};
pub use simple_action::SimpleAction;
pub use simple_condition::SimpleCondition;
pub use stateful::{StatefulAction, StatefulNode};
