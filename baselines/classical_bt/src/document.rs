//! A tree description: the trees of a BehaviorTree.CPP XML file (or built in code), with
//! its node models, includes and the warnings of reading it, before they are instantiated
//! by a [`crate::Factory`].

use crate::error::Position;
use crate::ports::PortDirection;

/// One node element: its type, instance name, attributes (ports) and children.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeSpec {
    /// Registered node type (the XML element name), such as `Sequence`.
    pub node_type: String,
    /// The `name` attribute.
    pub name: Option<String>,
    /// The other attributes in document order: port values, or a SubTree's `ID` and
    /// remappings.
    pub attributes: Vec<(String, String)>,
    /// Child elements.
    pub children: Vec<NodeSpec>,
    /// Line and column of each attribute, in the order of `attributes` (empty when built
    /// in code), so errors in a script name where its attribute is.
    pub attribute_positions: Vec<(u32, u32)>,
    /// Where the element starts (line and column 0 when built in code).
    pub line: u32,
    /// Column of the element's start.
    pub column: u32,
}

impl NodeSpec {
    /// A node of type `node_type` with no name, ports or children.
    pub fn new(node_type: &str) -> Self {
        Self {
            node_type: node_type.to_owned(),
            name: None,
            attributes: Vec::new(),
            children: Vec::new(),
            attribute_positions: Vec::new(),
            line: 0,
            column: 0,
        }
    }

    /// A `SubTree` node that includes the tree `id`.
    pub fn subtree(id: &str) -> Self {
        Self::new("SubTree").attr("ID", id)
    }

    /// Sets the instance name.
    pub fn named(mut self, name: &str) -> Self {
        self.name = Some(name.to_owned());
        self
    }

    /// Adds an attribute (a port value such as `"3"` or `"{key}"`).
    pub fn attr(mut self, key: &str, value: &str) -> Self {
        self.attributes.push((key.to_owned(), value.to_owned()));
        self
    }

    /// Adds a child.
    pub fn child(mut self, child: NodeSpec) -> Self {
        self.children.push(child);
        self
    }

    /// Adds children.
    pub fn children(mut self, children: impl IntoIterator<Item = NodeSpec>) -> Self {
        self.children.extend(children);
        self
    }

    /// The value of attribute `key`.
    pub fn attribute(&self, key: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// Line and column of attribute `key`; the element's own position when unknown.
    pub fn attribute_position(&self, key: &str) -> (u32, u32) {
        self.attributes
            .iter()
            .position(|(k, _)| k == key)
            .and_then(|i| self.attribute_positions.get(i).copied())
            .unwrap_or((self.line, self.column))
    }

    /// Number of nodes in this subtree of the description (SubTree contents not expanded).
    pub fn count(&self) -> usize {
        1 + self.children.iter().map(NodeSpec::count).sum::<usize>()
    }
}

/// One `<BehaviorTree ID="...">`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TreeDef {
    /// The tree's ID; empty for the one unnamed tree a document may have (a
    /// [`crate::Factory`] registers it as `BehaviorTree_N`, as BehaviorTree.CPP does).
    pub id: String,
    /// Its single root node.
    pub root: NodeSpec,
    /// The element's other attributes, kept for writing back (Groot2's `_description`,
    /// `_favorite`, ...).
    pub attributes: Vec<(String, String)>,
    /// Where the `BehaviorTree` element starts.
    pub line: u32,
    /// Column of its start.
    pub column: u32,
}

/// One port of a node model in `<TreeNodesModel>`: `<input_port name="x" type="double"
/// default="1">description</input_port>`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelPort {
    /// Input, output or inout (the element name).
    pub direction: PortDirection,
    /// The `name` attribute.
    pub name: String,
    /// The `type` attribute: a BehaviorTree.CPP type name such as `double`.
    pub type_name: Option<String>,
    /// The `default` attribute.
    pub default: Option<String>,
    /// The element's text, or its `description` attribute.
    pub description: String,
}

/// One node model of `<TreeNodesModel>`, as Groot2 saves it: `<Action ID="Move">` with
/// its ports, or `<SubTree ID="Pick">`, whose port defaults a SubTree instance uses.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelDef {
    /// `Action`, `Condition`, `Control`, `Decorator` or `SubTree`.
    pub kind: String,
    /// The node type or tree ID.
    pub id: String,
    /// The element's other attributes (Groot2's `editable`, ...), kept for writing back.
    pub attributes: Vec<(String, String)>,
    /// Its ports, in document order.
    pub ports: Vec<ModelPort>,
    /// The `<metadata>` items (`key`, `value`).
    pub metadata: Vec<(String, String)>,
    /// Where the element starts.
    pub line: u32,
    /// Column of its start.
    pub column: u32,
}

/// An `<include path="..." ros_pkg="..."/>` of another file, read relative to the
/// including one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Include {
    /// The `path` attribute.
    pub path: String,
    /// The `ros_pkg` attribute (a ROS package whose share folder the path is relative to).
    pub ros_pkg: Option<String>,
    /// Where the element starts.
    pub line: u32,
    /// Column of its start.
    pub column: u32,
}

/// Something read leniently, as BehaviorTree.CPP reads it, that a strict reader would
/// refuse (an unescaped `&` in an attribute, text before `<root>`, ...).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadWarning {
    /// Where it is.
    pub position: Position,
    /// What was read leniently.
    pub message: String,
}

impl std::fmt::Display for LoadWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: warning: {}", self.position, self.message)
    }
}

/// A set of trees and the one to execute.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct TreeDocument {
    /// `main_tree_to_execute`; when absent the document must hold exactly one tree.
    pub main_tree: Option<String>,
    /// The trees, in document order.
    pub trees: Vec<TreeDef>,
    /// The node models of its `<TreeNodesModel>`.
    pub models: Vec<ModelDef>,
    /// Its `<include>` elements, in document order.
    pub includes: Vec<Include>,
    /// The other attributes of `<root>`, kept for writing back.
    pub attributes: Vec<(String, String)>,
    /// What was read leniently.
    pub warnings: Vec<LoadWarning>,
    /// File name (or `<string>`) used in error positions.
    pub source: String,
}

impl TreeDocument {
    /// An empty document; `source` names it in error messages.
    pub fn new(source: &str) -> Self {
        Self {
            source: source.to_owned(),
            ..Self::default()
        }
    }

    /// A document with one tree `id` whose root is `root`.
    pub fn single(id: &str, root: NodeSpec) -> Self {
        Self::new("<code>").with_tree(id, root)
    }

    /// Adds a tree.
    pub fn with_tree(mut self, id: &str, root: NodeSpec) -> Self {
        self.trees.push(TreeDef {
            id: id.to_owned(),
            root,
            attributes: Vec::new(),
            line: 0,
            column: 0,
        });
        self
    }

    /// Sets the tree to execute.
    pub fn with_main(mut self, id: &str) -> Self {
        self.main_tree = Some(id.to_owned());
        self
    }

    /// The tree with that ID (the last one, if the ID is given twice, as BehaviorTree.CPP
    /// keeps the last).
    pub fn tree(&self, id: &str) -> Option<&TreeDef> {
        self.trees.iter().rev().find(|t| t.id == id)
    }

    /// The model of node type or SubTree `id` in the document's `<TreeNodesModel>`.
    pub fn model(&self, id: &str) -> Option<&ModelDef> {
        self.models.iter().find(|m| m.id == id)
    }

    pub(crate) fn position(&self, line: u32, column: u32) -> Position {
        Position {
            source: self.source.clone(),
            line,
            column,
        }
    }
}
