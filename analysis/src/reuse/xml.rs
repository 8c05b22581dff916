//! Tree XML (BehaviorTree.CPP v4 format): every element is an instantiation of the node type
//! it names. The node type is the element's tag, or its `ID` attribute for the generic
//! `<Action ID="..">`, `<Condition ID="..">`, `<Control ID="..">` and `<Decorator ID="..">`
//! forms. Reading is linear in the text: element positions come from one forward pass, and
//! elements nested deeper than [`MAX_DEPTH`] are refused with their position.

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
    /// Each attribute's value, in the order of `attributes`.
    pub values: Vec<String>,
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

/// Deepest element nesting a tree file may have (the analyzer's Rust reader refuses the
/// same depth of brackets, [`super::parse::MAX_NESTING`]).
pub const MAX_DEPTH: usize = super::parse::MAX_NESTING;

/// Parses tree XML text.
pub fn parse(text: &str) -> Result<TreeFile, (usize, usize, String)> {
    let doc = roxmltree::Document::parse(text).map_err(|err| {
        let pos = err.pos();
        (pos.row as usize, pos.col as usize, err.to_string())
    })?;
    let mut cursor = Cursor::default();
    // depth by node id; a node's parent comes before it in document order
    let mut depth = vec![0usize; doc.descendants().count() + 1];
    let mut elements = Vec::new();
    for node in doc.descendants() {
        let id = node.id().get_usize();
        depth[id] = node.parent().map_or(0, |p| {
            depth[p.id().get_usize()] + usize::from(node.is_element())
        });
        if !node.is_element() {
            continue;
        }
        let (line, column) = cursor.advance(text, node.range().start);
        if depth[id] > MAX_DEPTH {
            return Err((
                line,
                column,
                format!("elements nest deeper than {MAX_DEPTH} levels here"),
            ));
        }
        let tag = node.tag_name().name();
        let name = match (tag, node.attribute("ID")) {
            ("Action" | "Condition" | "Control" | "Decorator", Some(id)) => id,
            _ => tag,
        };
        elements.push(Element {
            name: name.to_string(),
            line,
            column,
            attributes: node.attributes().map(|a| a.name().to_string()).collect(),
            values: node.attributes().map(|a| a.value().to_string()).collect(),
        });
    }
    Ok(TreeFile {
        elements,
        code_lines: LineCounter::xml(text.to_string()).whole(),
    })
}

/// A position in a text that only moves forward: 1-based line and column (in characters)
/// of a byte offset, each character passed once.
#[derive(Debug)]
struct Cursor {
    offset: usize,
    line: usize,
    column: usize,
}

impl Default for Cursor {
    fn default() -> Self {
        Cursor {
            offset: 0,
            line: 1,
            column: 1,
        }
    }
}

impl Cursor {
    /// Moves to `offset` (not before the current one) and returns its line and column.
    fn advance(&mut self, text: &str, offset: usize) -> (usize, usize) {
        let offset = offset.clamp(self.offset, text.len());
        for c in text[self.offset..offset].chars() {
            if c == '\n' {
                self.line += 1;
                self.column = 1;
            } else {
                self.column += 1;
            }
        }
        self.offset = offset;
        (self.line, self.column)
    }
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
        assert_eq!(tree.elements[3].values, ["MoveTo"]);
        assert_eq!(tree.code_lines, 8);
    }

    #[test]
    fn positions_match_roxmltree_on_a_large_tree_in_linear_time() {
        // 80,000 elements on many lines and one long line: the quadratic position lookup
        // took tens of seconds on this; the forward cursor passes each character once
        let mut text = String::from("<root>\n<BehaviorTree ID=\"Main\">\n<Sequence>\n");
        for i in 0..40_000 {
            text.push_str(&format!("  <Action ID=\"A{i}\"/>\n"));
        }
        text.push_str("<Sequence>");
        for i in 0..40_000 {
            text.push_str(&format!("<Wait é=\"{i}\"/>"));
        }
        text.push_str("</Sequence>\n</Sequence>\n</BehaviorTree>\n</root>\n");
        let tree = parse(&text).unwrap();
        assert_eq!(tree.elements.len(), 80_004);
        let doc = roxmltree::Document::parse(&text).unwrap();
        let expected: Vec<(usize, usize)> = doc
            .descendants()
            .filter(|n| n.is_element())
            .enumerate()
            .filter(|(k, _)| k % 997 == 0 || *k > 80_000)
            .map(|(_, n)| {
                let p = doc.text_pos_at(n.range().start);
                (p.row as usize, p.col as usize)
            })
            .collect();
        let ours: Vec<(usize, usize)> = tree
            .elements
            .iter()
            .enumerate()
            .filter(|(k, _)| k % 997 == 0 || *k > 80_000)
            .map(|(_, e)| (e.line, e.column))
            .collect();
        assert_eq!(ours, expected);
    }

    #[test]
    fn nesting_deeper_than_the_limit_is_refused_with_its_position() {
        let deep = |levels: usize| {
            let mut text = "<a>\n".repeat(levels);
            text.push_str(&"</a>".repeat(levels));
            text
        };
        assert_eq!(parse(&deep(MAX_DEPTH)).unwrap().elements.len(), MAX_DEPTH);
        let (line, column, message) = parse(&deep(20_000)).unwrap_err();
        assert_eq!((line, column), (MAX_DEPTH + 1, 1));
        assert!(message.contains("deeper than 256 levels"), "{message}");
    }

    #[test]
    fn malformed_xml_has_a_position() {
        let (line, _, message) = parse("<root>\n<Sequence>\n</root>\n").unwrap_err();
        assert_eq!(line, 3);
        assert!(!message.is_empty());
    }
}
