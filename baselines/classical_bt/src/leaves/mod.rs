//! Leaf nodes: actions and conditions, written as closures or small trait impls.

mod always;
mod set_blackboard;
mod simple_action;
mod simple_condition;
mod sleep;
mod stateful;
mod unset_blackboard;
mod was_entry_updated;

pub use always::{AlwaysFailure, AlwaysSuccess};
pub use set_blackboard::SetBlackboard;
pub use simple_action::SimpleAction;
pub use simple_condition::SimpleCondition;
pub use sleep::Sleep;
pub use stateful::{StatefulAction, StatefulNode};
pub use unset_blackboard::UnsetBlackboard;
pub use was_entry_updated::WasEntryUpdated;
