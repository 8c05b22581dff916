//! Introspection: which framework structures and nodes a built tree contains.

use classical_bt::NodeKind;

/// What a registered node type is in the framework.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Role {
    /// The S-P structure's root.
    SensePlan,
    /// The P-A/S structure's root.
    PlanActSense,
    /// The S-A structure's root.
    SenseAct,
    /// A sensing action node.
    Sensing,
    /// A sensing condition node.
    Condition,
    /// A planning action node.
    Planning,
    /// An acting action node.
    Acting,
}

impl Role {
    /// Whether it is a structure (S-P, P-A/S, S-A) rather than a node.
    pub fn is_structure(self) -> bool {
        matches!(self, Role::SensePlan | Role::PlanActSense | Role::SenseAct)
    }

    /// The kind of classical node it is registered as.
    pub fn kind(self) -> NodeKind {
        match self {
            Role::SensePlan | Role::PlanActSense | Role::SenseAct => NodeKind::Control,
            Role::Condition => NodeKind::Condition,
            Role::Sensing | Role::Planning | Role::Acting => NodeKind::Action,
        }
    }

    /// The paper's name: `S-P`, `P-A/S`, `S-A`, `S`, `S?`, `P`, `A`.
    pub fn label(self) -> &'static str {
        match self {
            Role::SensePlan => "S-P",
            Role::PlanActSense => "P-A/S",
            Role::SenseAct => "S-A",
            Role::Sensing => "S",
            Role::Condition => "S?",
            Role::Planning => "P",
            Role::Acting => "A",
        }
    }
}

/// One framework structure or node inside a built tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Element {
    /// The node's uid in the tree.
    pub uid: usize,
    /// Its path.
    pub path: String,
    /// Its registered type.
    pub node_type: String,
    /// What it is.
    pub role: Role,
}
