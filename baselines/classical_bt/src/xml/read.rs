//! Reading BehaviorTree.CPP v4 XML into a [`TreeDocument`], with file, line and column in
//! every error, leniently where BehaviorTree.CPP's reader is lenient (with a warning).

use crate::document::{Include, LoadWarning, ModelDef, ModelPort, NodeSpec, TreeDef, TreeDocument};
use crate::error::{LoadError, LoadErrorKind, Position};
use crate::ports::PortDirection;
use crate::xml::lenient::{Repaired, repair};

/// The deepest nesting of elements a document may have, `<root>` counting as the first
/// level: BehaviorTree.CPP 4.8.2's XML reader (tinyxml2) refuses deeper documents too.
pub const MAX_NESTING: usize = 499;

/// The element names of node models in `<TreeNodesModel>`.
const MODEL_KINDS: &[&str] = &["Action", "Condition", "Control", "Decorator", "SubTree"];

/// Element names of BehaviorTree.CPP's explicit form `<Action ID="MyAction"/>`.
const EXPLICIT_KINDS: &[&str] = &["Action", "Condition", "Control", "Decorator"];

struct Reader<'a> {
    text: &'a str,
    /// Byte offset of the start of each line, so a position costs a binary search
    /// (roxmltree's own `text_pos_at` scans from the start of the text every time).
    line_starts: Vec<usize>,
    source: &'a str,
    repaired: &'a Repaired,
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

    fn value(&self, attribute: roxmltree::Attribute<'_, '_>) -> String {
        self.repaired.original(attribute.value()).into_owned()
    }

    fn structure(&self, node: roxmltree::Node<'_, '_>, message: String) -> LoadError {
        self.err(node, LoadErrorKind::Structure(message))
    }

    fn warning(&self, offset: usize, message: String) -> LoadWarning {
        let (line, column) = self.pos_at(offset);
        LoadWarning {
            position: Position {
                source: self.source.to_owned(),
                line,
                column,
            },
            message,
        }
    }

    fn element_children<'n>(
        &self,
        node: roxmltree::Node<'n, 'n>,
    ) -> impl Iterator<Item = roxmltree::Node<'n, 'n>> {
        node.children().filter(roxmltree::Node::is_element)
    }

    fn node(&self, el: roxmltree::Node<'_, '_>, depth: usize) -> Result<NodeSpec, LoadError> {
        if depth > MAX_NESTING {
            return Err(self.structure(
                el,
                format!(
                    "elements are nested more than {MAX_NESTING} levels deep (BehaviorTree.CPP \
                     refuses such documents too)"
                ),
            ));
        }
        let tag = el.tag_name().name();
        let mut node_type = tag.to_owned();
        if EXPLICIT_KINDS.contains(&tag) {
            node_type = el
                .attribute("ID")
                .ok_or_else(|| self.structure(el, format!("<{tag}> needs an `ID` attribute")))?
                .to_owned();
        } else if tag != "SubTree" && el.attribute("ID").is_some() {
            return Err(self.structure(
                el,
                format!(
                    "attribute `ID` is not allowed in <{tag}> (it names the node type only \
                     in <Action ID=...>, <Condition ID=...>, <Control ID=...>, \
                     <Decorator ID=...> and <SubTree ID=...>)"
                ),
            ));
        }
        let (line, column) = self.pos(el);
        let mut spec = NodeSpec::new(&node_type);
        spec.line = line;
        spec.column = column;
        for attr in el.attributes() {
            match attr.name() {
                "name" => spec.name = Some(self.value(attr)),
                "ID" if node_type != "SubTree" => {}
                key => {
                    spec.attributes.push((key.to_owned(), self.value(attr)));
                    spec.attribute_positions
                        .push(self.pos_at(attr.range().start));
                }
            }
        }
        for child in self.element_children(el) {
            spec.children.push(self.node(child, depth + 1)?);
        }
        Ok(spec)
    }

    /// A `<BehaviorTree>`; `alone` says whether it is the only element of `<root>`, as an
    /// unnamed tree must be.
    fn tree(&self, el: roxmltree::Node<'_, '_>, alone: bool) -> Result<TreeDef, LoadError> {
        let id = match el.attribute("ID") {
            Some(id) => id.to_owned(),
            None if alone => String::new(),
            None => {
                return Err(self.structure(
                    el,
                    "<BehaviorTree> needs an `ID` attribute unless it is the only element of \
                     <root>"
                        .to_owned(),
                ));
            }
        };
        let shown = if id.is_empty() { "(unnamed)" } else { &id };
        let mut roots = self.element_children(el);
        let root = roots.next().ok_or_else(|| {
            self.structure(el, format!("BehaviorTree `{shown}` has no root node"))
        })?;
        if let Some(extra) = roots.next() {
            return Err(self.structure(
                extra,
                format!("BehaviorTree `{shown}` must have exactly one root node"),
            ));
        }
        let (line, column) = self.pos(el);
        let attributes = el
            .attributes()
            .filter(|a| a.name() != "ID")
            .map(|a| (a.name().to_owned(), self.value(a)))
            .collect();
        Ok(TreeDef {
            id,
            root: self.node(root, 3)?,
            attributes,
            line,
            column,
        })
    }

    /// The node models of a `<TreeNodesModel>`.
    fn models(&self, el: roxmltree::Node<'_, '_>) -> Result<Vec<ModelDef>, LoadError> {
        let mut models = Vec::new();
        for model in self.element_children(el) {
            let kind = model.tag_name().name();
            if !MODEL_KINDS.contains(&kind) {
                continue;
            }
            let id = model.attribute("ID").ok_or_else(|| {
                self.structure(model, format!("<{kind}> needs an `ID` attribute"))
            })?;
            let (line, column) = self.pos(model);
            let mut def = ModelDef {
                kind: kind.to_owned(),
                id: id.to_owned(),
                attributes: model
                    .attributes()
                    .filter(|a| a.name() != "ID")
                    .map(|a| (a.name().to_owned(), self.value(a)))
                    .collect(),
                ports: Vec::new(),
                metadata: Vec::new(),
                line,
                column,
            };
            for item in self.element_children(model) {
                let direction = match item.tag_name().name() {
                    "input_port" => PortDirection::Input,
                    "output_port" => PortDirection::Output,
                    "inout_port" => PortDirection::InOut,
                    "metadata" => {
                        for entry in self.element_children(item) {
                            if let (Some(k), Some(v)) =
                                (entry.attribute("key"), entry.attribute("value"))
                            {
                                def.metadata.push((k.to_owned(), v.to_owned()));
                            }
                        }
                        continue;
                    }
                    _ => continue,
                };
                let name = item.attribute("name").ok_or_else(|| {
                    self.structure(
                        item,
                        format!("a port of the model of `{id}` needs a `name` attribute"),
                    )
                })?;
                let text = item.text().map(str::trim).unwrap_or_default();
                let description = if text.is_empty() {
                    item.attribute("description").unwrap_or_default()
                } else {
                    text
                };
                def.ports.push(ModelPort {
                    direction,
                    name: name.to_owned(),
                    type_name: item.attribute("type").map(str::to_owned),
                    default: item.attribute("default").map(str::to_owned),
                    description: self.repaired.original(description).into_owned(),
                });
            }
            models.push(def);
        }
        Ok(models)
    }
}

/// Parses BehaviorTree.CPP v4 XML text; `source` (a file name, or `<string>`) is used in
/// error positions. What BehaviorTree.CPP reads although strict XML does not (an
/// unescaped `&` or `<` in an attribute, text before `<root>`), or ignores (other elements
/// in `<root>`), is read the same way and listed in [`TreeDocument::warnings`]. Includes
/// are listed, not read: [`crate::Factory::register_behavior_tree_from_file`] reads them.
pub fn parse_document(xml: &str, source: &str) -> Result<TreeDocument, LoadError> {
    let repaired = repair(xml);
    let text = repaired.text.as_str();
    let doc = roxmltree::Document::parse(text).map_err(|e| {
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
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let reader = Reader {
        text,
        line_starts,
        source,
        repaired: &repaired,
    };
    let mut document = TreeDocument::new(source);
    document.warnings = repaired
        .notes
        .iter()
        .map(|(offset, message)| reader.warning(*offset, message.clone()))
        .collect();
    let root = doc.root_element();
    if root.tag_name().name() != "root" {
        return Err(reader.structure(
            root,
            format!(
                "the document element must be <root>, found <{}>",
                root.tag_name().name()
            ),
        ));
    }
    match root.attribute("BTCPP_format") {
        Some("4") => {}
        Some(format) => {
            return Err(reader.err(
                root,
                LoadErrorKind::Unsupported(format!("BTCPP_format=\"{format}\" (only 4 is read)")),
            ));
        }
        None => document.warnings.push(reader.warning(
            root.range().start,
            "<root> has no BTCPP_format attribute; read as version 4".to_owned(),
        )),
    }
    document.main_tree = root.attribute("main_tree_to_execute").map(str::to_owned);
    document.attributes = root
        .attributes()
        .filter(|a| !matches!(a.name(), "BTCPP_format" | "main_tree_to_execute"))
        .map(|a| (a.name().to_owned(), reader.value(a)))
        .collect();
    let alone = reader.element_children(root).count() == 1;
    let mut seen_models = false;
    for el in reader.element_children(root) {
        match el.tag_name().name() {
            "BehaviorTree" => {
                let tree = reader.tree(el, alone)?;
                if document.trees.iter().any(|t| t.id == tree.id) {
                    document.warnings.push(reader.warning(
                        el.range().start,
                        format!(
                            "BehaviorTree `{}` is defined twice; the last definition is used, \
                             as in BehaviorTree.CPP",
                            tree.id
                        ),
                    ));
                }
                document.trees.push(tree);
            }
            "TreeNodesModel" => {
                if seen_models {
                    return Err(reader.structure(
                        el,
                        "only one <TreeNodesModel> is allowed in a document".to_owned(),
                    ));
                }
                seen_models = true;
                document.models = reader.models(el)?;
            }
            "include" => {
                let path = el.attribute("path").ok_or_else(|| {
                    reader.structure(el, "<include> needs a `path` attribute".to_owned())
                })?;
                let (line, column) = reader.pos(el);
                document.includes.push(Include {
                    path: path.to_owned(),
                    ros_pkg: el.attribute("ros_pkg").map(str::to_owned),
                    line,
                    column,
                });
            }
            other => document.warnings.push(reader.warning(
                el.range().start,
                format!("<{other}> in <root> is ignored, as BehaviorTree.CPP ignores it"),
            )),
        }
    }
    Ok(document)
}
