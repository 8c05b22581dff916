//! Introspection of the Rust types behind a built tree's nodes: [`Tree::rust_types`] lists
//! them for a tree at hand, and [`BuildWatch`] collects them for every tree built on the
//! current thread while it lives, with the node models of the factory that built it, so a
//! test or a tool can see the trees that code it does not control builds (the reuse
//! analysis's cross-check compares them with the node types it counts from the source, and
//! `harness reuse` checks tree files against the models).
//!
//! ```
//! use classical_bt::{BuildWatch, Factory};
//!
//! let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
//!   <Sequence><AlwaysSuccess/></Sequence></BehaviorTree></root>"#;
//! let watch = BuildWatch::start();
//! let tree = Factory::new().build_from_xml(xml, "<doc>").unwrap();
//! assert_eq!(tree.rust_types()[1], "classical_bt::leaves::always::AlwaysSuccess");
//! assert_eq!(watch.trees(), vec![tree.rust_types()]);
//! ```

use std::cell::{Cell, RefCell};

use crate::factory::{Factory, NodeModel};
use crate::node::TreeNode;
use crate::tree::Tree;

/// The Rust type of a node, as [`std::any::type_name`] gives it (the full path of its
/// definition, with type arguments; const arguments are left out). Every [`TreeNode`] has it: it is implemented for all of them and
/// cannot be overridden, so a node cannot misreport its type.
pub trait RustType {
    /// The node's type name, such as
    /// `classical_bt::leaves::stateful::StatefulNode<my_crate::Navigate>`.
    fn rust_type(&self) -> &'static str;
}

impl<T: TreeNode> RustType for T {
    fn rust_type(&self) -> &'static str {
        std::any::type_name::<T>()
    }
}

impl Tree {
    /// The Rust type of every node, in depth-first order (index = uid, as in
    /// [`Tree::nodes`]).
    pub fn rust_types(&self) -> Vec<&'static str> {
        self.slots
            .iter()
            .map(|slot| slot.node.rust_type())
            .collect()
    }
}

/// What one watch saw of one built tree: its node types, and the models of the node types
/// its factory had registered.
struct Built {
    types: Vec<&'static str>,
    models: Vec<NodeModel>,
}

/// The trees one watch saw.
type Seen = Vec<Built>;

thread_local! {
    /// The watches alive on this thread, each by id with the trees it saw.
    static WATCHES: RefCell<Vec<(u64, Seen)>> = const { RefCell::new(Vec::new()) };
    /// The id of the next watch.
    static NEXT_ID: Cell<u64> = const { Cell::new(0) };
}

/// While it lives, records [`Tree::rust_types`] of every tree a [`crate::Factory`] builds on
/// this thread, and the factory's node models ([`Factory::models`]); several watches may
/// be alive: each sees the trees built during its own life. Without a watch, building a
/// tree costs one thread-local check.
#[derive(Debug)]
pub struct BuildWatch {
    id: u64,
}

impl BuildWatch {
    /// Starts watching.
    pub fn start() -> BuildWatch {
        let id = NEXT_ID.with(|next| next.replace(next.get() + 1));
        WATCHES.with(|w| w.borrow_mut().push((id, Vec::new())));
        BuildWatch { id }
    }

    /// The node types of the trees built so far, in build order.
    pub fn trees(&self) -> Vec<Vec<&'static str>> {
        self.seen(|built| built.types.clone())
    }

    /// For each tree built so far, in build order, the models of every node type its
    /// factory had registered (built-in ones included), sorted by ID: with
    /// [`Factory::register_stub`] they make a factory that loads and checks tree files as
    /// that factory would, without the code behind its nodes.
    pub fn models(&self) -> Vec<Vec<NodeModel>> {
        self.seen(|built| built.models.clone())
    }

    fn seen<T>(&self, f: impl Fn(&Built) -> T) -> Vec<T> {
        WATCHES.with(|w| {
            let w = w.borrow();
            let (_, trees) = w.iter().find(|(id, _)| *id == self.id).expect("alive");
            trees.iter().map(f).collect()
        })
    }
}

impl Drop for BuildWatch {
    fn drop(&mut self) {
        WATCHES.with(|w| w.borrow_mut().retain(|(id, _)| *id != self.id));
    }
}

/// Called by `factory` for every tree it built.
pub(crate) fn built(factory: &Factory, tree: &Tree) {
    WATCHES.with(|w| {
        let mut w = w.borrow_mut();
        if !w.is_empty() {
            let types = tree.rust_types();
            let models: Vec<NodeModel> = factory.models().into_iter().cloned().collect();
            for (_, trees) in w.iter_mut() {
                trees.push(Built {
                    types: types.clone(),
                    models: models.clone(),
                });
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BtError, Factory, NodeSpec, StatefulAction, Status, TickCtx, TreeDocument};

    struct Wait;

    impl StatefulAction for Wait {
        fn on_start(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
            Ok(Status::Running)
        }

        fn on_running(&mut self, _: &mut TickCtx<'_>) -> Result<Status, BtError> {
            Ok(Status::Success)
        }
    }

    fn build(leaf: &str) -> Tree {
        let mut factory = Factory::new();
        factory.register_stateful_action("Wait", vec![], || Wait);
        let root = NodeSpec::new("Fallback")
            .child(NodeSpec::new("Wait"))
            .child(NodeSpec::new("Inverter").child(NodeSpec::new(leaf)));
        factory.build(TreeDocument::single("Main", root)).unwrap()
    }

    #[test]
    fn lists_the_concrete_type_of_every_node_with_its_generic_arguments() {
        let tree = build("AlwaysFailure");
        assert_eq!(
            tree.rust_types(),
            [
                "classical_bt::controls::fallback::Fallback",
                "classical_bt::leaves::stateful::StatefulNode<classical_bt::introspect::tests::Wait>",
                "classical_bt::decorators::inverter::Inverter",
                "classical_bt::leaves::always::AlwaysFailure",
            ]
        );
        assert_eq!(tree.rust_types().len(), tree.nodes().len());
    }

    #[test]
    fn stubs_from_a_watch_s_models_check_trees_as_the_watched_factory_would() {
        let watch = BuildWatch::start();
        let mut factory = Factory::new();
        factory.register_simple_action("Go", vec![crate::input_port::<i32>("speed")], |_| {
            Ok(Status::Success)
        });
        let ok = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
            <Sequence><Go speed="3"/></Sequence></BehaviorTree></root>"#;
        factory.build_from_xml(ok, "<ok>").unwrap();
        let models = watch.models();
        assert_eq!(models.len(), 1);
        let go = models[0].iter().find(|m| m.id == "Go").expect("Go's model");
        let mut stubs = Factory::new();
        stubs.register_stub(go.clone());
        stubs.build_from_xml(ok, "<ok>").unwrap();
        for (bad, error) in [
            ("<Go/>", "needs port `speed`"),
            (r#"<Go speed="fast"/>"#, "fast"),
            (r#"<Go speed="3" slow="1"/>"#, "slow"),
            ("<Stop/>", "Stop"),
        ] {
            let xml = format!(
                r#"<root BTCPP_format="4"><BehaviorTree ID="Main">{bad}</BehaviorTree></root>"#
            );
            for f in [&factory, &stubs] {
                let message = f.build_from_xml(&xml, "<bad>").unwrap_err().to_string();
                assert!(message.contains(error), "{bad}: {message}");
            }
        }
    }

    #[test]
    fn a_watch_sees_the_trees_built_during_its_life_only() {
        let success = build("AlwaysSuccess").rust_types();
        let failure = build("AlwaysFailure").rust_types();
        let outer = BuildWatch::start();
        build("AlwaysSuccess");
        let inner = BuildWatch::start();
        build("AlwaysFailure");
        assert_eq!(inner.trees(), std::slice::from_ref(&failure));
        // dropped out of order: the inner watch goes on alone
        drop(outer);
        build("AlwaysSuccess");
        assert_eq!(inner.trees(), [failure.clone(), success.clone()]);
        drop(inner);
        let late = BuildWatch::start();
        assert!(late.trees().is_empty());
        build("AlwaysFailure");
        assert_eq!(late.trees(), [failure]);
    }
}
