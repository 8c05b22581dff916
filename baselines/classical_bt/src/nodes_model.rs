//! Writing a factory's node models as the `<TreeNodesModel>` that Groot2 loads, so that the
//! editor knows the project's custom nodes with their kinds and ports.

use crate::builtins::BUILTIN_NODES;
use crate::document::{ModelDef, ModelPort, TreeDocument};
use crate::factory::Factory;

impl Factory {
    /// The node models of every registered node type that is not built in, sorted by ID,
    /// as a BehaviorTree.CPP v4 document holding one `<TreeNodesModel>` (what
    /// BehaviorTree.CPP's `writeTreeNodesModelXML` writes): each node's kind and ports with
    /// their directions, BehaviorTree.CPP type names ([`crate::PortDecl::btcpp_type`]),
    /// defaults and descriptions. [`crate::xml::parse_document`] reads it back.
    pub fn tree_nodes_model(&self) -> String {
        let mut document = TreeDocument::new("<model>");
        for model in self.models() {
            if BUILTIN_NODES.contains(&model.id.as_str()) {
                continue;
            }
            document.models.push(ModelDef {
                kind: model.kind.as_str().to_owned(),
                id: model.id.clone(),
                attributes: Vec::new(),
                ports: model
                    .ports
                    .iter()
                    .map(|port| ModelPort {
                        direction: port.direction(),
                        name: port.name().to_owned(),
                        type_name: Some(port.btcpp_type()),
                        default: port.default_value().map(str::to_owned),
                        description: port.description().to_owned(),
                    })
                    .collect(),
                metadata: Vec::new(),
                line: 0,
                column: 0,
            });
        }
        crate::xml::to_xml(&document)
    }
}
