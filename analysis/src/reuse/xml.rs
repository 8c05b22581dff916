//! Tree XML (BehaviorTree.CPP v4 format): every element is an instantiation of the node type
//! it names. The node type is the element's tag, or its `ID` attribute for the generic
//! `<Action ID="..">`, `<Condition ID="..">`, `<Control ID="..">` and `<Decorator ID="..">`
//! forms.

use std::path::Path;

use super::diagnostics::{Diagnostic, Kind};
use super::lines::LineCounter;

/// A node element of a tree file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Element {
    /// The node type name.
    pub name: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// Its attribute names (`_skipIf`, `num_attempts`, ...).
    pub attributes: Vec<String>,
}

/// A parsed tree file.
#[derive(Debug)]
pub struct TreeFile {
    /// Its elements in document order.
    pub elements: Vec<Element>,
    /// Its code lines.
    pub code_lines: usize,
}

/// Reads a tree file (display path relative to `root`); an unreadable or malformed file
/// gives its diagnostic instead.
pub fn read(root: &Path, display: &Path) -> Result<TreeFile, Diagnostic> {
    let bytes = std::fs::read(root.join(display)).map_err(|err| {
        Diagnostic::warning(
            Kind::MissingFile,
            format!("cannot read tree file {}: {err}", display.display()),
        )
        .at(display, 0, 0)
    })?;
    let text = String::from_utf8(bytes).map_err(|err| {
        let valid = &err.as_bytes()[..err.utf8_error().valid_up_to()];
        let valid = std::str::from_utf8(valid).unwrap_or_default();
        let (line, column) = super::config::line_column(valid, valid.len());
        Diagnostic::warning(
            Kind::NotUtf8,
            "tree file is not valid UTF-8 (first invalid byte here); its elements are not counted",
        )
        .at(display, line, column)
    })?;
    parse(&text).map_err(|(line, column, message)| {
        Diagnostic::warning(
            Kind::ParseError,
            format!("tree XML does not parse ({message}); its elements are not counted"),
        )
        .at(display, line, column)
    })
}

/// Parses tree XML text.
pub fn parse(text: &str) -> Result<TreeFile, (usize, usize, String)> {
    let doc = roxmltree::Document::parse(text).map_err(|err| {
        let pos = err.pos();
        (pos.row as usize, pos.col as usize, err.to_string())
    })?;
    let elements = doc
        .descendants()
        .filter(|n| n.is_element())
        .map(|node| {
            let tag = node.tag_name().name();
            let name = match (tag, node.attribute("ID")) {
                ("Action" | "Condition" | "Control" | "Decorator", Some(id)) => id,
                _ => tag,
            };
            let pos = doc.text_pos_at(node.range().start);
            Element {
                name: name.to_string(),
                line: pos.row as usize,
                column: pos.col as usize,
                attributes: node.attributes().map(|a| a.name().to_string()).collect(),
            }
        })
        .collect();
    Ok(TreeFile {
        elements,
        code_lines: LineCounter::xml(text.to_string()).whole(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_and_generic_ids() {
        let tree = parse(
            "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n      <Action ID=\"MoveTo\"/>\n      <Inverter><IsBlocked/></Inverter>\n    </Sequence>\n  </BehaviorTree>\n</root>\n",
        )
        .unwrap();
        let names: Vec<&str> = tree.elements.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "root",
                "BehaviorTree",
                "Sequence",
                "MoveTo",
                "Inverter",
                "IsBlocked"
            ]
        );
        assert_eq!((tree.elements[3].line, tree.elements[3].column), (4, 7));
        assert_eq!(tree.elements[3].attributes, ["ID"]);
        assert_eq!(tree.code_lines, 8);
    }

    #[test]
    fn malformed_xml_has_a_position() {
        let (line, _, message) = parse("<root>\n<Sequence>\n</root>\n").unwrap_err();
        assert_eq!(line, 3);
        assert!(!message.is_empty());
    }
}
