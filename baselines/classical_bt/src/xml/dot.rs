//! Graphviz DOT export of a built tree.

use std::fmt::Write;

use crate::node::NodeKind;
use crate::tree::Tree;

fn quote(text: &str) -> String {
    text.replace('\\', "\\\\").replace('"', "\\\"")
}

/// The built tree (SubTrees expanded) as a Graphviz digraph: one node per tree node,
/// labelled with its type and name, shaped by kind, and one edge per parent-child pair in
/// child order.
pub fn to_dot(tree: &Tree) -> String {
    let mut out = String::from("digraph behavior_tree {\n  node [fontname=\"Helvetica\"];\n");
    for info in tree.nodes() {
        let shape = match info.kind {
            NodeKind::Action => "box",
            NodeKind::Condition => "ellipse",
            NodeKind::Control => "box, style=rounded",
            NodeKind::Decorator => "diamond",
            NodeKind::SubTree => "box, style=dashed",
        };
        let label = if info.name == info.node_type {
            quote(&info.node_type)
        } else {
            format!("{}\\n{}", quote(&info.node_type), quote(&info.name))
        };
        let _ = writeln!(out, "  n{} [label=\"{label}\", shape={shape}];", info.uid);
    }
    for info in tree.nodes() {
        for child in tree.children(info.uid) {
            let _ = writeln!(out, "  n{} -> n{child};", info.uid);
        }
    }
    out.push_str("}\n");
    out
}
