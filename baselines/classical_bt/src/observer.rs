//! The observer hook: a callback on every status change of every node, for loggers,
//! recorders and tests.

use crate::status::Status;

/// One status change of one node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StatusChange<'a> {
    /// The node's uid (its index in depth-first order, the root is 0).
    pub uid: usize,
    /// The node's path (see [`crate::NodeInfo::path`]).
    pub path: &'a str,
    /// The node's registered type, such as `Sequence`.
    pub node_type: &'a str,
    /// Status before.
    pub previous: Status,
    /// Status after.
    pub current: Status,
}

/// A status-change callback. Changes are reported as the result of each tick (a node that
/// goes from Idle to Success in one tick reports one change, not an intermediate Running)
/// and on every reset to Idle.
pub type Observer = Box<dyn FnMut(&StatusChange<'_>)>;
