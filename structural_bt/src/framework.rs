//! The framework's registry: registers the structures and a task's sensors, planners and
//! actors as XML node types, builds trees and lists the framework elements of a built tree.

use std::cell::RefCell;
use std::collections::HashMap;
use std::path::Path;
use std::rc::Rc;

use classical_bt::{
    BuildArgs, Factory, LoadError, NodeKind, NodeModel, Tree, TreeDocument, TreeNode,
};

use crate::actor::Actor;
use crate::failure::{Failure, Reporter};
use crate::introspect::{Element, Role};
use crate::nodes::{ActingNode, PlanningNode, SensingCondition, SensingNode};
use crate::plan::Plan;
use crate::planner::Planner;
use crate::routing::route_children;
use crate::sensor::Sensor;
use crate::structures::{PlanActSense, SenseAct, SensePlan};

/// A classical [`Factory`] with the framework's structures registered (`SensePlan`,
/// `SenseAct`, and a P-A/S node per plan type), plus the roles of the registered node types
/// and the failure observer.
pub struct Framework {
    factory: Factory,
    roles: Rc<RefCell<HashMap<String, Role>>>,
    reporter: Rc<Reporter>,
}

impl std::fmt::Debug for Framework {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Framework")
            .field("roles", &self.roles)
            .finish()
    }
}

impl Default for Framework {
    fn default() -> Self {
        Self::new()
    }
}

impl Framework {
    /// A framework over a new [`Factory`].
    pub fn new() -> Self {
        Self::with_factory(Factory::new())
    }

    /// A framework over `factory` (to keep its clock and registered nodes); registers
    /// `SensePlan` and `SenseAct`.
    pub fn with_factory(factory: Factory) -> Self {
        let mut framework = Self {
            factory,
            roles: Rc::default(),
            reporter: Rc::default(),
        };
        let reporter = framework.reporter.clone();
        let model = NodeModel::new("SensePlan", NodeKind::Control, SensePlan::ports());
        framework.add(
            Role::SensePlan,
            model.with_children(2, Some(2)),
            move |_| Ok(Box::new(SensePlan::new(reporter.clone()))),
        );
        let reporter = framework.reporter.clone();
        let model = NodeModel::new("SenseAct", NodeKind::Control, SenseAct::ports());
        framework.add(Role::SenseAct, model.with_children(2, Some(2)), move |_| {
            Ok(Box::new(SenseAct::new(reporter.clone())))
        });
        framework
    }

    fn add(
        &mut self,
        role: Role,
        model: NodeModel,
        build: impl Fn(&BuildArgs<'_>) -> Result<Box<dyn TreeNode>, String> + 'static,
    ) {
        self.roles.borrow_mut().insert(model.id.clone(), role);
        self.factory.register(model, build);
    }

    /// The underlying factory.
    pub fn factory(&self) -> &Factory {
        &self.factory
    }

    /// The underlying factory, to register classical nodes or set the clock.
    pub fn factory_mut(&mut self) -> &mut Factory {
        &mut self.factory
    }

    /// Registers a sensing action node `id`; `make` creates each instance's sensor.
    pub fn sensor<S>(&mut self, id: &str, make: impl Fn() -> S + 'static) -> &mut Self
    where
        S: Sensor + 'static,
    {
        let reporter = self.reporter.clone();
        let model = NodeModel::new(id, NodeKind::Action, SensingNode::<S>::ports());
        self.add(Role::Sensing, model, move |_| {
            Ok(Box::new(SensingNode::new(make(), reporter.clone())))
        });
        self
    }

    /// Registers a sensing condition node `id` (for S-A structures and goal checks): the
    /// sensor answers `Some(value)` when the condition holds.
    pub fn condition<S, T>(&mut self, id: &str, make: impl Fn() -> S + 'static) -> &mut Self
    where
        S: Sensor<Output = Option<T>> + 'static,
        T: 'static,
    {
        let reporter = self.reporter.clone();
        let ports = SensingCondition::<S, T>::ports();
        let model = NodeModel::new(id, NodeKind::Condition, ports);
        self.add(Role::Condition, model, move |_| {
            Ok(Box::new(SensingCondition::new(make(), reporter.clone())))
        });
        self
    }

    /// Registers a planning action node `id`; `make` creates each instance's planner.
    pub fn planner<P>(&mut self, id: &str, make: impl Fn() -> P + 'static) -> &mut Self
    where
        P: Planner + 'static,
    {
        let reporter = self.reporter.clone();
        let model = NodeModel::new(id, NodeKind::Action, PlanningNode::<P>::ports());
        self.add(Role::Planning, model, move |_| {
            Ok(Box::new(PlanningNode::new(make(), reporter.clone())))
        });
        self
    }

    /// Registers an acting action node `id`; `make` creates each instance's actor.
    pub fn actor<A>(&mut self, id: &str, make: impl Fn() -> A + 'static) -> &mut Self
    where
        A: Actor + 'static,
    {
        let reporter = self.reporter.clone();
        let model = NodeModel::new(id, NodeKind::Action, ActingNode::<A>::ports());
        self.add(Role::Acting, model, move |_| {
            Ok(Box::new(ActingNode::new(make(), reporter.clone())))
        });
        self
    }

    /// Registers the P-A/S structure's root `id` for plans of type `P`.
    pub fn plan_act_sense<P: Plan>(&mut self, id: &str) -> &mut Self {
        let reporter = self.reporter.clone();
        let roles = self.roles.clone();
        let model = NodeModel::new(id, NodeKind::Control, PlanActSense::<P>::ports());
        self.add(Role::PlanActSense, model, move |args| {
            let routes = route_children(args.node_type, args.children, &roles.borrow())?;
            Ok(Box::new(PlanActSense::<P>::new(routes, reporter.clone())))
        });
        self
    }

    /// Installs the failure observer: every failing structure reports its path and reason.
    pub fn on_failure(&mut self, observer: impl FnMut(&Failure) + 'static) -> &mut Self {
        self.reporter.set_observer(Box::new(observer));
        self
    }

    /// The framework role of node type `id`, if it is one of the framework's.
    pub fn role(&self, id: &str) -> Option<Role> {
        self.roles.borrow().get(id).copied()
    }

    /// Builds the main tree of `document`.
    pub fn build(&self, document: TreeDocument) -> Result<Tree, LoadError> {
        self.factory.build(document)
    }

    /// Builds BehaviorTree.CPP v4 XML text; `source` names it in errors.
    pub fn build_xml(&self, xml: &str, source: &str) -> Result<Tree, LoadError> {
        self.factory.build_from_xml(xml, source)
    }

    /// Reads and builds a BehaviorTree.CPP v4 XML file.
    pub fn build_file(&self, path: &Path) -> Result<Tree, LoadError> {
        self.factory.build_from_file(path)
    }

    /// The framework structures and nodes in `tree`, in depth-first order.
    pub fn elements(&self, tree: &Tree) -> Vec<Element> {
        tree.nodes()
            .iter()
            .filter_map(|n| {
                Some(Element {
                    uid: n.uid,
                    path: n.path.clone(),
                    node_type: n.node_type.clone(),
                    role: self.role(&n.node_type)?,
                })
            })
            .collect()
    }
}
