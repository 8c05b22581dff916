//! The registry of node builders (BehaviorTree.CPP's `BehaviorTreeFactory`) and the
//! instantiation of a [`TreeDocument`] into a [`Tree`].

use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::rc::Rc;

use crate::blackboard::{Blackboard, Declared};
use crate::clock::{Clock, SystemClock};
use crate::context::TickCtx;
use crate::document::{ModelDef, NodeSpec, TreeDef, TreeDocument};
use crate::error::{BtError, LoadError, LoadErrorKind};
use crate::leaves::{SimpleAction, SimpleCondition, StatefulAction, StatefulNode};
use crate::node::{NodeKind, TreeNode};
use crate::ports::{FromPortStr, PortDecl, PortDirection, PortKind, blackboard_key};
use crate::script::{Enums, Script};
use crate::status::Status;
use crate::subtree::SubTreeNode;
use crate::tree::{Binding, Head, Links, NodeInfo, PortBinding, Shared, Slot, Tree};

/// What a builder sees of the node it builds.
#[derive(Debug)]
pub struct BuildArgs<'a> {
    /// The registered type being built.
    pub node_type: &'a str,
    /// The `name` attribute, if given.
    pub name: Option<&'a str>,
    /// The node's attributes as written (port values before parsing).
    pub attributes: &'a [(String, String)],
    /// The descriptions of its children, for control nodes whose configuration depends on
    /// what their children are (for example which child handles which operator).
    pub children: &'a [NodeSpec],
}

impl BuildArgs<'_> {
    /// Number of children.
    pub fn child_count(&self) -> usize {
        self.children.len()
    }

    /// The literal text of attribute `key`, if given.
    pub fn attribute(&self, key: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

type BuildFn = Box<dyn Fn(&BuildArgs<'_>) -> Result<Box<dyn TreeNode>, String>>;

/// The registered model of a node type: its kind, ports and allowed number of children.
#[derive(Clone, Debug)]
pub struct NodeModel {
    /// The registered type name.
    pub id: String,
    /// Action, condition, control or decorator.
    pub kind: NodeKind,
    /// Its ports.
    pub ports: Vec<PortDecl>,
    /// Fewest children.
    pub min_children: usize,
    /// Most children (None: no limit).
    pub max_children: Option<usize>,
}

impl NodeModel {
    /// A model with the kind's usual number of children.
    pub fn new(id: &str, kind: NodeKind, ports: Vec<PortDecl>) -> Self {
        let (min_children, max_children) = kind.children();
        Self {
            id: id.to_owned(),
            kind,
            ports,
            min_children,
            max_children,
        }
    }

    /// Restricts the number of children (for example 2 or 3 for IfThenElse).
    pub fn with_children(mut self, min: usize, max: Option<usize>) -> Self {
        self.min_children = min;
        self.max_children = max;
        self
    }
}

struct Registration {
    model: NodeModel,
    build: BuildFn,
}

/// BehaviorTree.CPP v4 node types that this engine does not provide; loading them is an
/// "unsupported" error rather than an unknown type.
const UNSUPPORTED_NODES: &[&str] = &["ManualSelector", "SubTreePlus", "PopFromQueue", "TryCatch"];

/// A registry of node builders. [`Factory::new`] registers the built-in nodes under their
/// BehaviorTree.CPP names; users register their own actions and conditions, then build
/// trees from XML or from a [`TreeDocument`].
pub struct Factory {
    registry: HashMap<String, Registration>,
    clock: Rc<dyn Clock>,
    pub(crate) enums: Enums,
    /// The documents registered for [`Factory::build_tree`], in order.
    pub(crate) documents: Vec<TreeDocument>,
    /// How many unnamed trees were registered (the next is `BehaviorTree_N`).
    pub(crate) unnamed_trees: usize,
}

impl std::fmt::Debug for Factory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut ids: Vec<&String> = self.registry.keys().collect();
        ids.sort();
        f.debug_struct("Factory").field("nodes", &ids).finish()
    }
}

impl Default for Factory {
    fn default() -> Self {
        Self::new()
    }
}

impl Factory {
    /// A factory with all built-in nodes registered and the system clock.
    pub fn new() -> Self {
        let mut factory = Self {
            registry: HashMap::new(),
            clock: Rc::new(SystemClock::new()),
            enums: Enums::default(),
            documents: Vec::new(),
            unnamed_trees: 0,
        };
        crate::builtins::register_builtins(&mut factory);
        factory
    }

    /// Sets the clock given to the trees this factory builds.
    pub fn set_clock(&mut self, clock: Rc<dyn Clock>) {
        self.clock = clock;
    }

    /// Registers an enum name for scripts (BehaviorTree.CPP's `registerScriptingEnum`):
    /// `name` then means `value` in every script of the trees built afterwards. Registering
    /// a name again with another value is an error.
    pub fn register_scripting_enum(&mut self, name: &str, value: i32) -> Result<(), LoadErrorKind> {
        match self.enums.get(name) {
            Some(&first) if first != value => Err(LoadErrorKind::Builder(format!(
                "scripting enum `{name}` registered as {first} and again as {value}"
            ))),
            Some(_) => Ok(()),
            None => {
                Rc::make_mut(&mut self.enums).insert(name.to_owned(), value);
                Ok(())
            }
        }
    }

    /// Registers (or replaces) a node type with a builder that makes one node instance.
    pub fn register(
        &mut self,
        model: NodeModel,
        build: impl Fn(&BuildArgs<'_>) -> Result<Box<dyn TreeNode>, String> + 'static,
    ) {
        self.registry.insert(
            model.id.clone(),
            Registration {
                model,
                build: Box::new(build),
            },
        );
    }

    /// Registers a synchronous action: `tick` returns Success or Failure (Running is an
    /// error). Each node instance gets its own clone of the closure.
    pub fn register_simple_action<F>(&mut self, id: &str, ports: Vec<PortDecl>, tick: F)
    where
        F: FnMut(&mut TickCtx<'_>) -> Result<Status, BtError> + Clone + 'static,
    {
        self.register(NodeModel::new(id, NodeKind::Action, ports), move |_| {
            Ok(Box::new(SimpleAction::new(tick.clone())))
        });
    }

    /// Registers a condition: `check` answers true (Success) or false (Failure).
    pub fn register_simple_condition<F>(&mut self, id: &str, ports: Vec<PortDecl>, check: F)
    where
        F: FnMut(&mut TickCtx<'_>) -> Result<bool, BtError> + Clone + 'static,
    {
        self.register(NodeModel::new(id, NodeKind::Condition, ports), move |_| {
            Ok(Box::new(SimpleCondition::new(check.clone())))
        });
    }

    /// Registers a stateful action (on_start / on_running / on_halted); `make` creates the
    /// state of each node instance.
    pub fn register_stateful_action<A, M>(&mut self, id: &str, ports: Vec<PortDecl>, make: M)
    where
        A: StatefulAction + 'static,
        M: Fn() -> A + 'static,
    {
        self.register(NodeModel::new(id, NodeKind::Action, ports), move |_| {
            Ok(Box::new(StatefulNode::new(make())))
        });
    }

    /// The model of a registered node type.
    pub fn model(&self, id: &str) -> Option<&NodeModel> {
        self.registry.get(id).map(|r| &r.model)
    }

    /// All registered models, sorted by ID.
    pub fn models(&self) -> Vec<&NodeModel> {
        let sorted: BTreeMap<&String, &NodeModel> =
            self.registry.iter().map(|(k, r)| (k, &r.model)).collect();
        sorted.into_values().collect()
    }

    /// Builds the main tree of BehaviorTree.CPP v4 XML text; `source` names it in errors.
    /// Its `<include>` paths are read relative to the current directory.
    pub fn build_from_xml(&self, xml: &str, source: &str) -> Result<Tree, LoadError> {
        let doc = crate::xml::parse_document(xml, source)?;
        self.build(doc)
    }

    /// Reads and builds a BehaviorTree.CPP v4 XML file, with the files it includes
    /// (relative to it).
    pub fn build_from_file(&self, path: &Path) -> Result<Tree, LoadError> {
        let docs = crate::project::read_with_includes(path)?;
        self.build_main(docs)
    }

    /// Instantiates the document's main tree: `main_tree_to_execute`, or its only tree.
    /// Its `<include>` paths are read relative to the current directory.
    pub fn build(&self, document: TreeDocument) -> Result<Tree, LoadError> {
        let docs = crate::project::with_includes(document, Path::new("."))?;
        self.build_main(docs)
    }

    /// Builds the main tree of `docs` (included documents first, the document itself last)
    /// as BehaviorTree.CPP does: the one its `main_tree_to_execute` names, or the only tree.
    fn build_main(&self, docs: Vec<TreeDocument>) -> Result<Tree, LoadError> {
        let document = docs.last().expect("the document itself");
        let set = TreeSet::new(docs.iter());
        let main = match &document.main_tree {
            Some(id) => set.tree(id).ok_or_else(|| LoadError {
                position: document.position(1, 1),
                kind: LoadErrorKind::UnknownSubtree(id.clone()),
            })?,
            None if set.trees.len() == 1 => *set.trees.values().next().expect("one tree"),
            None => {
                let message = if set.trees.is_empty() {
                    "no <BehaviorTree> in the document".to_owned()
                } else {
                    format!(
                        "{} trees and no main_tree_to_execute (build one by ID with \
                         Factory::register_behavior_tree_from_text and Factory::build_tree)",
                        set.trees.len()
                    )
                };
                return Err(LoadError {
                    position: document.position(1, 1),
                    kind: LoadErrorKind::Structure(message),
                });
            }
        };
        self.instantiate(&set, main)
    }

    /// The registration of the node type of `spec`, with a fitting number of children.
    fn registration(&self, spec: &NodeSpec) -> Result<&Registration, LoadErrorKind> {
        let Some(reg) = self.registry.get(&spec.node_type) else {
            return Err(if UNSUPPORTED_NODES.contains(&spec.node_type.as_str()) {
                LoadErrorKind::Unsupported(format!(
                    "BehaviorTree.CPP node `{}` is not provided by this engine",
                    spec.node_type
                ))
            } else {
                LoadErrorKind::UnknownNodeType(spec.node_type.clone())
            });
        };
        let model = &reg.model;
        let n = spec.children.len();
        if n < model.min_children || model.max_children.is_some_and(|max| n > max) {
            let expected = match (model.min_children, model.max_children) {
                (0, Some(0)) => "is a leaf and takes no children",
                (1, Some(1)) => "takes exactly one child",
                (2, Some(3)) => "takes two or three children",
                (3, Some(3)) => "takes exactly three children (two cases and the default)",
                (4, Some(4)) => "takes exactly four children (three cases and the default)",
                (5, Some(5)) => "takes exactly five children (four cases and the default)",
                (6, Some(6)) => "takes exactly six children (five cases and the default)",
                (7, Some(7)) => "takes exactly seven children (six cases and the default)",
                (_, None) => "takes at least one child",
                _ => "takes another number of children",
            };
            return Err(LoadErrorKind::ChildCount {
                node: spec.node_type.clone(),
                expected,
                found: n,
            });
        }
        Ok(reg)
    }

    /// Checks the structure of a document's trees as BehaviorTree.CPP does when it
    /// registers them: every node type is registered and has a fitting number of children,
    /// a SubTree has no child elements, and no tree or SubTree ID is a node type's name.
    pub(crate) fn verify(&self, document: &TreeDocument) -> Result<(), LoadError> {
        let at = |line, column, kind| LoadError {
            position: document.position(line, column),
            kind,
        };
        for tree in &document.trees {
            if self.registry.contains_key(&tree.id) {
                let message = format!(
                    "the BehaviorTree ID `{}` is the name of a registered node type",
                    tree.id
                );
                return Err(at(
                    tree.line,
                    tree.column,
                    LoadErrorKind::Structure(message),
                ));
            }
            let mut stack = vec![&tree.root];
            while let Some(spec) = stack.pop() {
                let problem = if spec.node_type == "SubTree" {
                    let id = spec.attribute("ID").unwrap_or_default();
                    if !spec.children.is_empty() {
                        Some(LoadErrorKind::ChildCount {
                            node: "SubTree".to_owned(),
                            expected: "takes no child elements (its child is the tree it names)",
                            found: spec.children.len(),
                        })
                    } else if self.registry.contains_key(id) {
                        Some(LoadErrorKind::Structure(format!(
                            "the SubTree ID `{id}` is the name of a registered node type"
                        )))
                    } else {
                        None
                    }
                } else {
                    self.registration(spec).err()
                };
                if let Some(kind) = problem {
                    return Err(at(spec.line, spec.column, kind));
                }
                stack.extend(spec.children.iter().rev());
            }
        }
        Ok(())
    }

    /// Instantiates tree `main` with the trees and SubTree models of `set`.
    pub(crate) fn instantiate(
        &self,
        set: &TreeSet<'_>,
        (doc, main): (&TreeDocument, &TreeDef),
    ) -> Result<Tree, LoadError> {
        if self.registry.contains_key(&main.id) {
            return Err(LoadError {
                position: doc.position(main.line, main.column),
                kind: LoadErrorKind::Structure(format!(
                    "the BehaviorTree ID `{}` is the name of a registered node type",
                    main.id
                )),
            });
        }
        let mut builder = Builder {
            factory: self,
            set,
            doc,
            slots: Vec::new(),
            children: Vec::new(),
            ports: Vec::new(),
            links: Vec::new(),
            bb: Blackboard::default(),
            meta: Vec::new(),
            stack: vec![main.id.clone()],
        };
        let scope = builder.bb.new_scope();
        builder.node(&main.root, scope, None, "")?;
        let Builder {
            slots,
            children,
            ports,
            links,
            bb,
            meta,
            ..
        } = builder;
        let tree = Tree {
            slots,
            shared: Shared {
                children,
                ports,
                links,
                bb,
                meta,
                observer: None,
                clock: self.clock.clone(),
                wake_up: false,
                halted_self: false,
            },
            document: doc.clone(),
        };
        crate::introspect::built(self, &tree);
        Ok(tree)
    }
}

/// The trees and SubTree models that one build can use: those of a document and the
/// documents it includes, or of every document registered in a factory. A later document's
/// tree or model replaces an earlier one's of the same ID, as in BehaviorTree.CPP.
pub(crate) struct TreeSet<'a> {
    pub(crate) trees: HashMap<&'a str, (&'a TreeDocument, &'a TreeDef)>,
    models: HashMap<&'a str, &'a ModelDef>,
}

impl<'a> TreeSet<'a> {
    pub(crate) fn new(docs: impl IntoIterator<Item = &'a TreeDocument>) -> Self {
        let mut set = Self {
            trees: HashMap::new(),
            models: HashMap::new(),
        };
        for doc in docs {
            for tree in &doc.trees {
                set.trees.insert(tree.id.as_str(), (doc, tree));
            }
            for model in doc.models.iter().filter(|m| m.kind == "SubTree") {
                set.models.insert(model.id.as_str(), model);
            }
        }
        set
    }

    pub(crate) fn tree(&self, id: &str) -> Option<(&'a TreeDocument, &'a TreeDef)> {
        self.trees.get(id).copied()
    }
}

/// The deepest a built tree may be, SubTrees expanded (ticking recurses once per level).
pub const MAX_TREE_DEPTH: usize = 2000;

/// The state of one [`Factory::build`]: the nodes made so far. Its methods are here, except
/// that the script engine's modules add the parsing of scripts (`script::load`) and the
/// wrapping of nodes in their conditions (`conditions`).
pub(crate) struct Builder<'f> {
    pub(crate) factory: &'f Factory,
    set: &'f TreeSet<'f>,
    /// The document of the tree being built, whose file errors name.
    pub(crate) doc: &'f TreeDocument,
    slots: Vec<Slot>,
    children: Vec<u32>,
    ports: Vec<PortBinding>,
    links: Vec<Links>,
    pub(crate) bb: Blackboard,
    meta: Vec<NodeInfo>,
    stack: Vec<String>,
}

impl Builder<'_> {
    fn err(&self, spec: &NodeSpec, kind: LoadErrorKind) -> LoadError {
        LoadError {
            position: self.doc.position(spec.line, spec.column),
            kind,
        }
    }

    fn node(
        &mut self,
        spec: &NodeSpec,
        scope: usize,
        parent: Option<usize>,
        parent_path: &str,
    ) -> Result<usize, LoadError> {
        let depth = parent.map_or(0, |p| self.meta[p].depth + 1);
        if depth >= MAX_TREE_DEPTH {
            let message =
                format!("the tree is more than {MAX_TREE_DEPTH} levels deep, SubTrees expanded");
            return Err(self.err(spec, LoadErrorKind::Structure(message)));
        }
        let uid = self.slots.len();
        let display = spec.name.clone().unwrap_or_else(|| spec.node_type.clone());
        let path = if parent_path.is_empty() {
            display.clone()
        } else {
            format!("{parent_path}/{display}")
        };
        let first_port = self.ports.len();
        let (kind, node, child_scope): (NodeKind, Box<dyn TreeNode>, usize) =
            if spec.node_type == "SubTree" {
                let child_scope = self.subtree_scope(spec, scope)?;
                (NodeKind::SubTree, Box::new(SubTreeNode), child_scope)
            } else {
                let (kind, node) = self.registered(spec, scope)?;
                (kind, node, scope)
            };
        let node = self.conditioned(spec, node, scope)?;
        self.slots.push(Slot {
            node,
            head: Head {
                status: Status::Idle,
                first_child: 0,
                child_count: 0,
            },
        });
        self.links.push(Links {
            first_port: first_port as u32,
            port_count: (self.ports.len() - first_port) as u32,
            scope: scope as u32,
        });
        self.meta.push(NodeInfo {
            uid,
            node_type: spec.node_type.clone(),
            name: display,
            kind,
            path: path.clone(),
            parent,
            depth,
        });
        let mut child_uids = Vec::new();
        if kind == NodeKind::SubTree {
            let id = spec.attribute("ID").unwrap_or_default().to_owned();
            let (doc, def) = self.set.tree(&id).expect("checked in subtree_scope");
            let caller = std::mem::replace(&mut self.doc, doc);
            self.stack.push(id);
            let child = self.node(&def.root, child_scope, Some(uid), &path);
            self.stack.pop();
            self.doc = caller;
            child_uids.push(child? as u32);
        } else {
            for child in &spec.children {
                child_uids.push(self.node(child, scope, Some(uid), &path)? as u32);
            }
        }
        let head = &mut self.slots[uid].head;
        head.first_child = self.children.len() as u32;
        head.child_count = child_uids.len() as u32;
        self.children.extend(child_uids);
        Ok(uid)
    }

    fn registered(
        &mut self,
        spec: &NodeSpec,
        scope: usize,
    ) -> Result<(NodeKind, Box<dyn TreeNode>), LoadError> {
        let reg = match self.factory.registration(spec) {
            Ok(reg) => reg,
            Err(kind) => return Err(self.err(spec, kind)),
        };
        let model = &reg.model;
        for (key, _) in &spec.attributes {
            if is_port_name(key) && !model.ports.iter().any(|p| &p.name == key) {
                return Err(self.err(
                    spec,
                    LoadErrorKind::UnknownPort {
                        node: spec.node_type.clone(),
                        port: key.clone(),
                    },
                ));
            }
        }
        for port in &model.ports {
            let given = spec.attribute(&port.name).or(port.default.as_deref());
            let binding = match given {
                None if port.direction == PortDirection::Input && !port.optional => {
                    return Err(self.err(
                        spec,
                        LoadErrorKind::MissingPort {
                            node: spec.node_type.clone(),
                            port: port.name.clone(),
                        },
                    ));
                }
                None => Binding::Unbound,
                Some(text) => self.bind(spec, port, text, scope)?,
            };
            self.ports.push(PortBinding {
                name: port.name.clone(),
                type_name: port.type_name,
                parse: port.parse,
                binding,
            });
        }
        let args = BuildArgs {
            node_type: &spec.node_type,
            name: spec.name.as_deref(),
            attributes: &spec.attributes,
            children: &spec.children,
        };
        let node = (reg.build)(&args).map_err(|m| self.err(spec, LoadErrorKind::Builder(m)))?;
        Ok((model.kind, node))
    }

    fn bind(
        &mut self,
        spec: &NodeSpec,
        port: &PortDecl,
        text: &str,
        scope: usize,
    ) -> Result<Binding, LoadError> {
        if port.type_id == std::any::TypeId::of::<Script>() {
            return self
                .script(spec, &port.name, text, scope)
                .map(|s| Binding::Value(Box::new(s)));
        }
        if port.kind == PortKind::Key {
            let key = blackboard_key(text).unwrap_or(text.trim());
            let key = if key == "=" { port.name.as_str() } else { key };
            return Ok(Binding::Entry(self.bb.entry(scope, key)));
        }
        if let Some(key) = blackboard_key(text) {
            let key = if key == "=" { port.name.as_str() } else { key };
            let id = self.bb.entry(scope, key);
            if port.kind == PortKind::Any {
                return Ok(Binding::Entry(id));
            }
            let declared = Declared {
                type_id: port.type_id,
                type_name: port.type_name,
                parse: port.parse,
                clone: port.clone,
            };
            self.bb.declare(id, declared).map_err(|first| {
                self.err(
                    spec,
                    LoadErrorKind::EntryTypeConflict {
                        key: key.to_owned(),
                        first,
                        second: port.type_name,
                    },
                )
            })?;
            return Ok(Binding::Entry(id));
        }
        let bad = |reason: String| LoadErrorKind::BadValue {
            port: port.name.clone(),
            value: text.to_owned(),
            type_name: port.type_name,
            reason,
        };
        let text_allowed = match port.direction {
            PortDirection::Input => true,
            PortDirection::InOut => port.parse.is_some(),
            PortDirection::Output => false,
        };
        if !text_allowed {
            let reason = "an output port must name a blackboard entry as {key}".to_owned();
            return Err(self.err(spec, bad(reason)));
        }
        let Some(parse) = port.parse else {
            let reason = "this type cannot be written as text; use a {key}".to_owned();
            return Err(self.err(spec, bad(reason)));
        };
        parse(text)
            .map(Binding::Value)
            .map_err(|reason| self.err(spec, bad(reason)))
    }

    /// Checks a SubTree element and makes the blackboard scope of its instance.
    fn subtree_scope(&mut self, spec: &NodeSpec, parent_scope: usize) -> Result<usize, LoadError> {
        if !spec.children.is_empty() {
            return Err(self.err(
                spec,
                LoadErrorKind::ChildCount {
                    node: "SubTree".to_owned(),
                    expected: "takes no child elements (its child is the tree it names)",
                    found: spec.children.len(),
                },
            ));
        }
        let Some(id) = spec.attribute("ID") else {
            let msg = "SubTree needs an `ID` attribute".to_owned();
            return Err(self.err(spec, LoadErrorKind::Structure(msg)));
        };
        if self.factory.registry.contains_key(id) {
            let message = format!("the SubTree ID `{id}` is the name of a registered node type");
            return Err(self.err(spec, LoadErrorKind::Structure(message)));
        }
        if self.set.tree(id).is_none() {
            return Err(self.err(spec, LoadErrorKind::UnknownSubtree(id.to_owned())));
        }
        if self.stack.iter().any(|s| s == id) {
            let chain = format!("{} -> {id}", self.stack.join(" -> "));
            return Err(self.err(spec, LoadErrorKind::RecursiveSubtree(chain)));
        }
        let scope = self.bb.new_scope();
        let autoremap = match spec.attribute("_autoremap") {
            Some(text) => self.autoremap(spec, text)?,
            None => false,
        };
        let mut remaps: Vec<(&str, &str)> = spec
            .attributes
            .iter()
            .filter(|(key, _)| key != "ID" && is_port_name(key))
            .map(|(k, v)| (k.as_str(), v.as_str()))
            .collect();
        // A SubTree model's ports that this instance does not remap take their defaults,
        // and one without a default must be remapped (unless the SubTree autoremaps).
        if let Some(model) = self.set.models.get(id).filter(|_| !autoremap) {
            for port in &model.ports {
                if remaps.iter().any(|(k, _)| *k == port.name) {
                    continue;
                }
                let Some(default) = &port.default else {
                    let message = format!(
                        "the <TreeNodesModel> of SubTree `{id}` (line {}) declares port `{}` \
                         without a default, and this SubTree does not remap it",
                        model.line, port.name
                    );
                    return Err(self.err(spec, LoadErrorKind::Structure(message)));
                };
                remaps.push((&port.name, default));
            }
        }
        for (key, value) in remaps {
            match blackboard_key(value) {
                Some(outer) => {
                    let outer = if outer == "=" { key } else { outer };
                    let id = self.bb.entry(parent_scope, outer);
                    self.bb.alias(scope, key, id);
                }
                None => {
                    let id = self.bb.entry(scope, key);
                    self.bb.set_text(id, value);
                }
            }
        }
        if autoremap {
            self.bb.set_autoremap(scope, parent_scope);
        }
        Ok(scope)
    }

    fn autoremap(&self, spec: &NodeSpec, text: &str) -> Result<bool, LoadError> {
        bool::from_port_str(text).map_err(|reason| {
            self.err(
                spec,
                LoadErrorKind::BadValue {
                    port: "_autoremap".to_owned(),
                    value: text.to_owned(),
                    type_name: "bool",
                    reason,
                },
            )
        })
    }
}

/// Whether an attribute is a port (or a SubTree remapping), as BehaviorTree.CPP decides:
/// it starts with a letter and is not `name`, `ID` or a pre- or post-condition. Other
/// attributes starting with `_` (Groot2's `_collapsed`, `_uid`, ...) are ignored.
pub(crate) fn is_port_name(key: &str) -> bool {
    key.starts_with(|c: char| c.is_ascii_alphabetic()) && key != "name" && key != "ID"
}
