//! The behaviour of a node: the [`TreeNode`] trait every node type implements, and the
//! node kinds of BehaviorTree.CPP.

use crate::context::TickCtx;
use crate::error::BtError;
use crate::status::Status;

/// The behaviour of one node instance. The engine owns the node's status and children; a
/// node only decides what to return when ticked, using [`TickCtx`] to tick or halt its
/// children and to read and write its ports. Every node reports its Rust type
/// ([`crate::RustType`], implemented for all nodes).
pub trait TreeNode: crate::introspect::RustType {
    /// Runs one tick. Must not return [`Status::Idle`]. The node's previous status is
    /// [`TickCtx::status`].
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError>;

    /// Called when the node is halted while Running, after the engine has halted its
    /// running children and reset all of them to Idle; reset internal state here. The
    /// engine then sets the node to Idle. Never called twice for one run.
    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        let _ = ctx;
    }
}

/// The kinds of node of BehaviorTree.CPP, which fix how many children a node has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NodeKind {
    /// A leaf that acts; may return Running.
    Action,
    /// A leaf that checks; never Running.
    Condition,
    /// One or more children.
    Control,
    /// Exactly one child.
    Decorator,
    /// Exactly one child: the root of another tree, in its own blackboard scope.
    SubTree,
}

impl NodeKind {
    /// BehaviorTree.CPP's name of the kind (`Action`, `Condition`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            NodeKind::Action => "Action",
            NodeKind::Condition => "Condition",
            NodeKind::Control => "Control",
            NodeKind::Decorator => "Decorator",
            NodeKind::SubTree => "SubTree",
        }
    }

    /// The least and the most children a node of this kind may have (None: no limit).
    pub fn children(self) -> (usize, Option<usize>) {
        match self {
            NodeKind::Action | NodeKind::Condition => (0, Some(0)),
            NodeKind::Control => (1, None),
            NodeKind::Decorator | NodeKind::SubTree => (1, Some(1)),
        }
    }
}
