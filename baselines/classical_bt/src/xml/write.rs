//! Writing a [`TreeDocument`] as BehaviorTree.CPP v4 XML.

use std::fmt::Write;

use crate::document::{NodeSpec, TreeDocument};

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

fn node(out: &mut String, spec: &NodeSpec, depth: usize) {
    let indent = "  ".repeat(depth);
    let _ = write!(out, "{indent}<{}", spec.node_type);
    if let Some(name) = &spec.name {
        let _ = write!(out, " name=\"{}\"", escape(name));
    }
    for (k, v) in &spec.attributes {
        let _ = write!(out, " {k}=\"{}\"", escape(v));
    }
    if spec.children.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for child in &spec.children {
        node(out, child, depth + 1);
    }
    let _ = writeln!(out, "{indent}</{}>", spec.node_type);
}

/// The document as BehaviorTree.CPP v4 XML (`<root BTCPP_format="4">`), which
/// [`crate::xml::parse_document`] reads back into an equal document (positions aside).
pub fn to_xml(document: &TreeDocument) -> String {
    let mut out =
        String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\"");
    if let Some(main) = &document.main_tree {
        let _ = write!(out, " main_tree_to_execute=\"{}\"", escape(main));
    }
    out.push_str(">\n");
    for tree in &document.trees {
        let _ = writeln!(out, "  <BehaviorTree ID=\"{}\">", escape(&tree.id));
        node(&mut out, &tree.root, 2);
        out.push_str("  </BehaviorTree>\n");
    }
    out.push_str("</root>\n");
    out
}
