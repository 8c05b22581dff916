//! Parsing the script of a node's attribute while a tree is built, with a syntax error
//! placed at the attribute in the XML file and at its column inside the script.

use crate::document::NodeSpec;
use crate::error::{LoadError, LoadErrorKind};
use crate::factory::Builder;
use crate::ports::blackboard_key;
use crate::script::Script;

impl Builder<'_> {
    /// Parses the script of attribute `attribute` in `scope`.
    pub(crate) fn script(
        &mut self,
        spec: &NodeSpec,
        attribute: &str,
        text: &str,
        scope: usize,
    ) -> Result<Script, LoadError> {
        if blackboard_key(text).is_some() {
            let (line, column) = spec.attribute_position(attribute);
            return Err(LoadError {
                position: self.doc.position(line, column),
                kind: LoadErrorKind::Unsupported(format!(
                    "a script read from the blackboard (`{attribute}=\"{text}\"`): scripts \
                     are parsed when the tree is built, so they must be written out"
                )),
            });
        }
        Script::parse(text, &mut self.bb, scope, &self.factory.enums).map_err(|e| {
            let (line, column) = spec.attribute_position(attribute);
            LoadError {
                position: self.doc.position(line, column),
                kind: LoadErrorKind::Script {
                    attribute: attribute.to_owned(),
                    script: text.to_owned(),
                    column: e.column_in(text),
                    message: e.message,
                },
            }
        })
    }
}
