//! A tree description: the trees of a BehaviorTree.CPP XML file (or built in code), before
//! they are instantiated by a [`crate::Factory`].

use crate::error::Position;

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
    /// The tree's ID.
    pub id: String,
    /// Its single root node.
    pub root: NodeSpec,
    /// Where the `BehaviorTree` element starts.
    pub line: u32,
    /// Column of its start.
    pub column: u32,
}

/// A set of trees and the one to execute.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct TreeDocument {
    /// `main_tree_to_execute`; when absent the document must hold exactly one tree.
    pub main_tree: Option<String>,
    /// The trees, in document order.
    pub trees: Vec<TreeDef>,
    /// File name (or `<string>`) used in error positions.
    pub source: String,
}

impl TreeDocument {
    /// An empty document; `source` names it in error messages.
    pub fn new(source: &str) -> Self {
        Self {
            main_tree: None,
            trees: Vec::new(),
            source: source.to_owned(),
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

    /// The tree with that ID.
    pub fn tree(&self, id: &str) -> Option<&TreeDef> {
        self.trees.iter().find(|t| t.id == id)
    }

    pub(crate) fn position(&self, line: u32, column: u32) -> Position {
        Position {
            source: self.source.clone(),
            line,
            column,
        }
    }
}
