//! Writing a [`TreeDocument`] as BehaviorTree.CPP v4 XML: its includes, trees and
//! `<TreeNodesModel>`.

use std::fmt::Write;

use crate::document::{ModelDef, NodeSpec, TreeDocument};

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

fn attributes(out: &mut String, attributes: &[(String, String)]) {
    for (k, v) in attributes {
        let _ = write!(out, " {k}=\"{}\"", escape(v));
    }
}

fn node(out: &mut String, spec: &NodeSpec, depth: usize) {
    let indent = "  ".repeat(depth);
    let _ = write!(out, "{indent}<{}", spec.node_type);
    if let Some(name) = &spec.name {
        let _ = write!(out, " name=\"{}\"", escape(name));
    }
    attributes(out, &spec.attributes);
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

fn model(out: &mut String, def: &ModelDef) {
    let _ = write!(out, "    <{} ID=\"{}\"", def.kind, escape(&def.id));
    attributes(out, &def.attributes);
    if def.ports.is_empty() && def.metadata.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for port in &def.ports {
        let tag = port.direction.as_str();
        let _ = write!(out, "      <{tag} name=\"{}\"", escape(&port.name));
        if let Some(type_name) = &port.type_name {
            let _ = write!(out, " type=\"{}\"", escape(type_name));
        }
        if let Some(default) = &port.default {
            let _ = write!(out, " default=\"{}\"", escape(default));
        }
        if port.description.is_empty() {
            out.push_str("/>\n");
        } else {
            let _ = writeln!(out, ">{}</{tag}>", escape(&port.description));
        }
    }
    if !def.metadata.is_empty() {
        out.push_str("      <metadata>\n");
        for (k, v) in &def.metadata {
            let _ = writeln!(
                out,
                "        <item key=\"{}\" value=\"{}\"/>",
                escape(k),
                escape(v)
            );
        }
        out.push_str("      </metadata>\n");
    }
    let _ = writeln!(out, "    </{}>", def.kind);
}

/// The document as BehaviorTree.CPP v4 XML (`<root BTCPP_format="4">` with its other
/// attributes, then its includes, trees and `<TreeNodesModel>`), which
/// [`crate::xml::parse_document`] reads back into an equal document (positions and
/// warnings aside).
pub fn to_xml(document: &TreeDocument) -> String {
    let mut out =
        String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\"");
    if let Some(main) = &document.main_tree {
        let _ = write!(out, " main_tree_to_execute=\"{}\"", escape(main));
    }
    attributes(&mut out, &document.attributes);
    out.push_str(">\n");
    for include in &document.includes {
        let _ = write!(out, "  <include path=\"{}\"", escape(&include.path));
        if let Some(package) = &include.ros_pkg {
            let _ = write!(out, " ros_pkg=\"{}\"", escape(package));
        }
        out.push_str("/>\n");
    }
    for tree in &document.trees {
        out.push_str("  <BehaviorTree");
        if !tree.id.is_empty() {
            let _ = write!(out, " ID=\"{}\"", escape(&tree.id));
        }
        attributes(&mut out, &tree.attributes);
        out.push_str(">\n");
        node(&mut out, &tree.root, 2);
        out.push_str("  </BehaviorTree>\n");
    }
    if !document.models.is_empty() {
        out.push_str("  <TreeNodesModel>\n");
        for def in &document.models {
            model(&mut out, def);
        }
        out.push_str("  </TreeNodesModel>\n");
    }
    out.push_str("</root>\n");
    out
}
