//! The BehaviorTree.CPP v4 XML format: reading into a [`crate::TreeDocument`], writing it
//! back, and Graphviz DOT export of a built tree.

mod dot;
mod lenient;
mod read;
mod write;

pub use dot::to_dot;
pub use read::{MAX_NESTING, parse_document};
pub use write::to_xml;
