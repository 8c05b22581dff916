//! Reading BehaviorTree.CPP v4 XML into a [`TreeDocument`], with file, line and column in
//! every error.

use crate::document::{NodeSpec, TreeDef, TreeDocument};
use crate::error::{LoadError, LoadErrorKind, Position};

/// Element names of BehaviorTree.CPP's explicit form `<Action ID="MyAction"/>`.
const EXPLICIT_KINDS: &[&str] = &["Action", "Condition", "Control", "Decorator"];

struct Reader<'a> {
    text: &'a str,
    /// Byte offset of the start of each line, so a position costs a binary search
    /// (roxmltree's own `text_pos_at` scans from the start of the text every time).
    line_starts: Vec<usize>,
    source: &'a str,
}

impl Reader<'_> {
    fn pos(&self, node: roxmltree::Node<'_, '_>) -> (u32, u32) {
        self.pos_at(node.range().start)
    }

    fn pos_at(&self, offset: usize) -> (u32, u32) {
        let line = self.line_starts.partition_point(|&s| s <= offset);
        let start = self.line_starts[line - 1];
        let column = self.text[start..offset].chars().count() + 1;
        (line as u32, column as u32)
    }

    fn err(&self, node: roxmltree::Node<'_, '_>, kind: LoadErrorKind) -> LoadError {
        let (line, column) = self.pos(node);
        LoadError {
            position: Position {
                source: self.source.to_owned(),
                line,
                column,
            },
            kind,
        }
    }

    fn element_children<'n>(
        &self,
        node: roxmltree::Node<'n, 'n>,
    ) -> impl Iterator<Item = roxmltree::Node<'n, 'n>> {
        node.children().filter(roxmltree::Node::is_element)
    }

    fn node(&self, el: roxmltree::Node<'_, '_>) -> Result<NodeSpec, LoadError> {
        let tag = el.tag_name().name();
        let mut node_type = tag.to_owned();
        if EXPLICIT_KINDS.contains(&tag) {
            node_type = el
                .attribute("ID")
                .ok_or_else(|| {
                    self.err(
                        el,
                        LoadErrorKind::Structure(format!("<{tag}> needs an `ID` attribute")),
                    )
                })?
                .to_owned();
        }
        let (line, column) = self.pos(el);
        let mut spec = NodeSpec::new(&node_type);
        spec.line = line;
        spec.column = column;
        for attr in el.attributes() {
            match attr.name() {
                "name" => spec.name = Some(attr.value().to_owned()),
                "ID" if node_type != "SubTree" => {}
                key => {
                    spec.attributes
                        .push((key.to_owned(), attr.value().to_owned()));
                    spec.attribute_positions
                        .push(self.pos_at(attr.range().start));
                }
            }
        }
        for child in self.element_children(el) {
            spec.children.push(self.node(child)?);
        }
        Ok(spec)
    }

    fn tree(&self, el: roxmltree::Node<'_, '_>) -> Result<TreeDef, LoadError> {
        let id = el.attribute("ID").ok_or_else(|| {
            self.err(
                el,
                LoadErrorKind::Structure("<BehaviorTree> needs an `ID` attribute".to_owned()),
            )
        })?;
        let mut roots = self.element_children(el);
        let root = roots.next().ok_or_else(|| {
            self.err(
                el,
                LoadErrorKind::Structure(format!("BehaviorTree `{id}` has no root node")),
            )
        })?;
        if let Some(extra) = roots.next() {
            return Err(self.err(
                extra,
                LoadErrorKind::Structure(format!(
                    "BehaviorTree `{id}` must have exactly one root node"
                )),
            ));
        }
        let (line, column) = self.pos(el);
        Ok(TreeDef {
            id: id.to_owned(),
            root: self.node(root)?,
            line,
            column,
        })
    }
}

/// Parses BehaviorTree.CPP v4 XML text; `source` (a file name, or `<string>`) is used in
/// error positions.
pub fn parse_document(xml: &str, source: &str) -> Result<TreeDocument, LoadError> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| {
        let p = e.pos();
        LoadError {
            position: Position {
                source: source.to_owned(),
                line: p.row,
                column: p.col,
            },
            kind: LoadErrorKind::Xml(e.to_string()),
        }
    })?;
    let line_starts = std::iter::once(0)
        .chain(xml.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let reader = Reader {
        text: xml,
        line_starts,
        source,
    };
    let root = doc.root_element();
    if root.tag_name().name() != "root" {
        return Err(reader.err(
            root,
            LoadErrorKind::Structure(format!(
                "the document element must be <root>, found <{}>",
                root.tag_name().name()
            )),
        ));
    }
    if let Some(format) = root.attribute("BTCPP_format")
        && format != "4"
    {
        return Err(reader.err(
            root,
            LoadErrorKind::Unsupported(format!("BTCPP_format=\"{format}\" (only 4 is read)")),
        ));
    }
    let mut document = TreeDocument::new(source);
    document.main_tree = root.attribute("main_tree_to_execute").map(str::to_owned);
    for el in reader.element_children(root) {
        match el.tag_name().name() {
            "BehaviorTree" => {
                let tree = reader.tree(el)?;
                if document.tree(&tree.id).is_some() {
                    return Err(reader.err(
                        el,
                        LoadErrorKind::Structure(format!(
                            "duplicate BehaviorTree ID `{}`",
                            tree.id
                        )),
                    ));
                }
                document.trees.push(tree);
            }
            name @ ("TreeNodesModel" | "include") => {
                return Err(
                    reader.err(el, LoadErrorKind::Unsupported(format!("<{name}> elements")))
                );
            }
            other => {
                return Err(reader.err(
                    el,
                    LoadErrorKind::Structure(format!(
                        "unexpected <{other}> in <root> (expected <BehaviorTree>)"
                    )),
                ));
            }
        }
    }
    if document.trees.is_empty() {
        return Err(reader.err(
            root,
            LoadErrorKind::Structure("no <BehaviorTree> in the document".to_owned()),
        ));
    }
    Ok(document)
}
