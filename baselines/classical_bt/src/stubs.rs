//! Stub nodes for the node types a factory lacks, so that a project's trees can be loaded
//! and built offline, without its node library (`harness bt check --stub-unknown`): each
//! stub takes its kind and ports from the project's `<TreeNodesModel>`, or, for a node type
//! no model describes, from how the trees use it.

use std::collections::{BTreeMap, BTreeSet};

use crate::context::TickCtx;
use crate::controls::Sequence;
use crate::document::{ModelDef, NodeSpec, TreeDocument};
use crate::error::BtError;
use crate::factory::{Factory, NodeModel, is_port_name};
use crate::leaves::AlwaysSuccess;
use crate::node::{NodeKind, TreeNode};
use crate::ports::{PortDecl, PortDirection, inout_port_any, input_port_any, output_port_any};
use crate::status::Status;

/// A decorator stub: returns its child's status.
#[derive(Debug, Default)]
struct PassThrough;

impl TreeNode for PassThrough {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> Result<Status, BtError> {
        ctx.tick_child(0)
    }
}

/// How the trees use one node type: the most children it has, and its port attributes.
#[derive(Default)]
struct Use {
    children: usize,
    ports: BTreeSet<String>,
}

fn collect_uses(spec: &NodeSpec, uses: &mut BTreeMap<String, Use>) {
    if spec.node_type != "SubTree" {
        let entry = uses.entry(spec.node_type.clone()).or_default();
        entry.children = entry.children.max(spec.children.len());
        let ports = spec
            .attributes
            .iter()
            .map(|(k, _)| k)
            .filter(|k| is_port_name(k));
        entry.ports.extend(ports.cloned());
    }
    for child in &spec.children {
        collect_uses(child, uses);
    }
}

fn stub_port(direction: PortDirection, name: &str) -> PortDecl {
    match direction {
        PortDirection::Input => input_port_any(name),
        PortDirection::Output => output_port_any(name),
        PortDirection::InOut => inout_port_any(name),
    }
    .optional()
}

/// The stub model of `id` from its `<TreeNodesModel>` entry: the model's kind and ports
/// (of any type, optional, with the model's defaults, type names and descriptions).
fn from_model(def: &ModelDef) -> NodeModel {
    let kind = match def.kind.as_str() {
        "Condition" => NodeKind::Condition,
        "Control" => NodeKind::Control,
        "Decorator" => NodeKind::Decorator,
        _ => NodeKind::Action,
    };
    let ports = def
        .ports
        .iter()
        .map(|p| {
            let mut port = stub_port(p.direction, &p.name).described(&p.description);
            if let Some(default) = &p.default {
                port = port.with_default(default);
            }
            if let Some(type_name) = &p.type_name {
                port = port.with_btcpp_type(type_name);
            }
            port
        })
        .collect();
    NodeModel::new(&def.id, kind, ports)
}

/// The stub model of `id` from its uses: an action when it never has children, a
/// decorator when it has at most one, a control otherwise; its ports are the port
/// attributes it is given, inputs of any type.
fn from_use(id: &str, usage: &Use) -> NodeModel {
    let kind = match usage.children {
        0 => NodeKind::Action,
        1 => NodeKind::Decorator,
        _ => NodeKind::Control,
    };
    let ports = usage
        .ports
        .iter()
        .map(|name| stub_port(PortDirection::Input, name))
        .collect();
    NodeModel::new(id, kind, ports)
}

impl Factory {
    /// Registers a stub for every node type that the trees of `docs` use and this factory
    /// lacks, and returns their IDs, sorted. A stub's kind and ports come from the node's
    /// model in the `<TreeNodesModel>` of any of `docs` (the last one, if several describe
    /// it), else from its uses (see the module docs); its ports take values of any type
    /// and may be left out. An action or condition stub succeeds, a decorator stub returns
    /// its child's status, and a control stub runs its children as a Sequence.
    pub fn register_stubs(&mut self, docs: &[TreeDocument]) -> Vec<String> {
        let mut uses = BTreeMap::new();
        for doc in docs {
            for tree in &doc.trees {
                collect_uses(&tree.root, &mut uses);
            }
        }
        let models: BTreeMap<&str, &ModelDef> = docs
            .iter()
            .flat_map(|d| &d.models)
            .filter(|m| m.kind != "SubTree")
            .map(|m| (m.id.as_str(), m))
            .collect();
        let mut stubbed = Vec::new();
        for (id, usage) in &uses {
            if self.model(id).is_some() {
                continue;
            }
            let model = match models.get(id.as_str()) {
                Some(def) => from_model(def),
                None => from_use(id, usage),
            };
            self.register_stub(model);
            stubbed.push(id.clone());
        }
        stubbed
    }

    /// Registers a stub under `model` (replacing any node type of its ID): its ports, with
    /// their types, defaults and whether they may be left out, are the model's, so a tree
    /// builds with it exactly when it would with the node the model describes (but for
    /// what that node's own builder checks). An action or condition stub succeeds, a
    /// decorator stub returns its child's status, and a control stub runs its children as
    /// a Sequence.
    pub fn register_stub(&mut self, model: NodeModel) {
        match model.kind {
            NodeKind::Control => {
                self.register(model, |_| Ok(Box::new(Sequence::<false>::default())))
            }
            NodeKind::Decorator | NodeKind::SubTree => {
                self.register(model, |_| Ok(Box::new(PassThrough)))
            }
            NodeKind::Action | NodeKind::Condition => {
                self.register(model, |_| Ok(Box::new(AlwaysSuccess)))
            }
        }
    }
}
