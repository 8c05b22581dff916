//! The node: a named participant of the graph that owns publishers, subscriptions,
//! services, clients, timers and parameters (rclcpp's `rclcpp::Node`).

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;
use std::time::Duration;

use crate::action::{
    ActionClient, ActionServer, ActionType, CancelResponse, GoalResponse, ServerGoalHandle,
};
use crate::client::Client;
use crate::clock::NodeClock;
use crate::dds::DdsNode;
use crate::error::{Error, Result};
use crate::executor::{Backend, Core};
use crate::msg::builtin_interfaces::Time;
use crate::msg::rosgraph_msgs::Clock;
use crate::msg::{Message, ServiceType};
use crate::names;
use crate::parameter::{ParameterType, ParameterValue};
use crate::publisher::Publisher;
use crate::qos::Qos;
use crate::service::{Service, ServiceResponder};
use crate::subscription::Subscription;
use crate::timer::Timer;

/// Options of a new node (rclcpp's `NodeOptions`).
#[derive(Debug, Clone)]
pub struct NodeOptions {
    namespace: String,
    use_sim_time: bool,
    parameter_overrides: BTreeMap<String, ParameterValue>,
}

impl Default for NodeOptions {
    /// Root namespace, simulated time, no parameter overrides.
    fn default() -> Self {
        NodeOptions {
            namespace: "/".into(),
            use_sim_time: true,
            parameter_overrides: BTreeMap::new(),
        }
    }
}

impl NodeOptions {
    /// The default options.
    pub fn new() -> NodeOptions {
        NodeOptions::default()
    }

    /// The node's namespace (absolute, such as `/robot1`).
    pub fn namespace(mut self, namespace: &str) -> NodeOptions {
        namespace.clone_into(&mut self.namespace);
        self
    }

    /// Whether the node's time is the simulated time of `/clock` (the default, as in every
    /// simulation launch file) or the system clock.
    pub fn use_sim_time(mut self, use_sim_time: bool) -> NodeOptions {
        self.use_sim_time = use_sim_time;
        self
    }

    /// A value that overrides a parameter's default when it is declared (like
    /// `--ros-args -p name:=value`).
    pub fn parameter_override(
        mut self,
        name: &str,
        value: impl Into<ParameterValue>,
    ) -> NodeOptions {
        self.parameter_overrides
            .insert(name.to_owned(), value.into());
        self
    }
}

/// What a node's entities need of it (they hold this, not the node, so a node's own
/// entities do not keep it alive in a cycle).
#[derive(Clone)]
pub(crate) struct NodeContext {
    /// The executor's shared state.
    pub(crate) core: Rc<Core>,
    /// The node's clock.
    pub(crate) clock: Rc<NodeClock>,
    /// The node's fully qualified name.
    pub(crate) fully_qualified_name: Rc<str>,
    /// The DDS participant and node, over DDS.
    pub(crate) dds: Option<Rc<DdsNode>>,
    namespace: Rc<str>,
    name: Rc<str>,
}

impl NodeContext {
    /// Resolves a topic or service name against the node's namespace.
    pub(crate) fn resolve(&self, name: &str) -> Result<String> {
        names::resolve(&self.namespace, &self.name, name)
    }
}

/// A node's state.
struct NodeInner {
    context: NodeContext,
    parameters: RefCell<BTreeMap<String, ParameterValue>>,
    overrides: BTreeMap<String, ParameterValue>,
    clock_subscription: RefCell<Option<Subscription<Clock>>>,
}

/// A node. Cloning gives another handle to the same node.
///
/// Entities (publishers, subscriptions, timers, services, clients) stay active as long as
/// their handle lives, as with rclcpp's shared pointers: keep them in the node's struct.
#[derive(Clone)]
pub struct Node {
    inner: Rc<NodeInner>,
}

impl std::fmt::Debug for Node {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Node")
            .field("name", &self.inner.context.fully_qualified_name)
            .finish_non_exhaustive()
    }
}

impl Node {
    pub(crate) fn new(core: &Rc<Core>, name: &str, options: NodeOptions) -> Result<Node> {
        core.check_running()?;
        names::validate_node_name(name)?;
        let namespace = names::normalize_namespace(&options.namespace)?;
        let fully_qualified_name = if namespace == "/" {
            format!("/{name}")
        } else {
            format!("{namespace}/{name}")
        };
        let dds = match &core.backend {
            Backend::InProcess(_) => None,
            Backend::Dds(dds_options) => {
                Some(Rc::new(DdsNode::new(dds_options, &namespace, name)?))
            }
        };
        let node = Node {
            inner: Rc::new(NodeInner {
                context: NodeContext {
                    core: Rc::clone(core),
                    clock: Rc::new(NodeClock::new(options.use_sim_time)),
                    fully_qualified_name: fully_qualified_name.into(),
                    dds,
                    namespace: namespace.into(),
                    name: name.into(),
                },
                parameters: RefCell::new(BTreeMap::new()),
                overrides: options.parameter_overrides,
                clock_subscription: RefCell::new(None),
            }),
        };
        node.declare_parameter("use_sim_time", options.use_sim_time)?;
        if options.use_sim_time {
            let clock = Rc::clone(&node.inner.context.clock);
            let subscription =
                node.create_subscription("/clock", Qos::clock(), move |m: &Clock| {
                    clock.set_simulated(m.clock);
                })?;
            *node.inner.clock_subscription.borrow_mut() = Some(subscription);
        }
        Ok(node)
    }

    /// The node's name.
    pub fn name(&self) -> &str {
        &self.inner.context.name
    }

    /// The node's namespace.
    pub fn namespace(&self) -> &str {
        &self.inner.context.namespace
    }

    /// The node's fully qualified name, such as `/robot1/wander`.
    pub fn fully_qualified_name(&self) -> &str {
        &self.inner.context.fully_qualified_name
    }

    /// The node's current time: simulated (latest `/clock`, zero before the first) or
    /// system time, as configured.
    pub fn now(&self) -> Time {
        self.inner.context.clock.now()
    }

    /// Resolves a topic or service name as the node's entities do.
    pub fn resolve_name(&self, name: &str) -> Result<String> {
        self.inner.context.resolve(name)
    }

    /// Creates a publisher of `M` on `topic`.
    pub fn create_publisher<M: Message>(&self, topic: &str, qos: Qos) -> Result<Publisher<M>> {
        Publisher::new(&self.inner.context, topic, qos)
    }

    /// Creates a subscription to `topic`; `callback` runs, in the executor, for each message.
    pub fn create_subscription<M: Message>(
        &self,
        topic: &str,
        qos: Qos,
        callback: impl FnMut(&M) + 'static,
    ) -> Result<Subscription<M>> {
        Subscription::new(&self.inner.context, topic, qos, Box::new(callback))
    }

    /// Creates a service server; `callback` computes the response to each request.
    pub fn create_service<S: ServiceType>(
        &self,
        name: &str,
        mut callback: impl FnMut(&S::Request) -> S::Response + 'static,
    ) -> Result<Service<S>> {
        Service::new(
            &self.inner.context,
            name,
            Box::new(move |request, responder| responder.send(callback(request))),
        )
    }

    /// Creates a service server that answers later: `callback` gets each request with a
    /// [`ServiceResponder`], which it keeps until the response is ready (rclcpp's deferred
    /// responses). Requests are answered in whatever order their responders are used.
    pub fn create_deferred_service<S: ServiceType>(
        &self,
        name: &str,
        mut callback: impl FnMut(&S::Request, ServiceResponder<S>) + 'static,
    ) -> Result<Service<S>> {
        Service::new(
            &self.inner.context,
            name,
            Box::new(move |request, responder| {
                callback(request, responder);
                Ok(())
            }),
        )
    }

    /// Creates a client of a service.
    pub fn create_client<S: ServiceType>(&self, name: &str) -> Result<Client<S>> {
        Client::new(&self.inner.context, name)
    }

    /// Creates an action server (rclcpp_action's `create_server`): `handle_goal` accepts or
    /// rejects each new goal, `handle_cancel` each request to cancel an active one, and
    /// `handle_accepted` gets the handle of every accepted goal, to keep and finish later
    /// (see [`action`](crate::action)).
    pub fn create_action_server<A: ActionType>(
        &self,
        name: &str,
        handle_goal: impl FnMut(&crate::msg::unique_identifier_msgs::UUID, &A::Goal) -> GoalResponse
        + 'static,
        handle_cancel: impl FnMut(&ServerGoalHandle<A>) -> CancelResponse + 'static,
        handle_accepted: impl FnMut(ServerGoalHandle<A>) + 'static,
    ) -> Result<ActionServer<A>> {
        ActionServer::new(
            &self.inner.context,
            name,
            Box::new(handle_goal),
            Box::new(handle_cancel),
            Box::new(handle_accepted),
        )
    }

    /// Creates an action client (rclcpp_action's `create_client`).
    pub fn create_action_client<A: ActionType>(&self, name: &str) -> Result<ActionClient<A>> {
        ActionClient::new(&self.inner.context, name)
    }

    /// Creates a timer that calls `callback` every `period` of node time (simulated time by
    /// default). The first call is one period after creation; when time jumps by several
    /// periods, the callback runs once and the missed calls are skipped, as in rclcpp.
    pub fn create_timer(
        &self,
        period: Duration,
        callback: impl FnMut() + 'static,
    ) -> Result<Timer> {
        Timer::new(&self.inner.context, period, Box::new(callback))
    }

    /// Declares a parameter with a typed default and returns its value: the override given
    /// in [`NodeOptions::parameter_override`] if any (which must have the same type), else
    /// the default.
    pub fn declare_parameter<T: ParameterType>(&self, name: &str, default: T) -> Result<T> {
        let mut parameters = self.inner.parameters.borrow_mut();
        if parameters.contains_key(name) {
            return Err(Error::ParameterAlreadyDeclared {
                name: name.to_owned(),
            });
        }
        let value = match self.inner.overrides.get(name) {
            Some(value) => T::from_value(value).ok_or_else(|| Error::ParameterType {
                name: name.to_owned(),
                expected: T::TYPE_NAME,
                found: value.type_name(),
            })?,
            None => default,
        };
        let stored = value.into_value();
        let result = T::from_value(&stored).ok_or_else(|| Error::ParameterType {
            name: name.to_owned(),
            expected: T::TYPE_NAME,
            found: stored.type_name(),
        })?;
        parameters.insert(name.to_owned(), stored);
        Ok(result)
    }

    /// Whether a parameter is declared.
    pub fn has_parameter(&self, name: &str) -> bool {
        self.inner.parameters.borrow().contains_key(name)
    }

    /// The value of a declared parameter, as type `T`.
    pub fn get_parameter<T: ParameterType>(&self, name: &str) -> Result<T> {
        let parameters = self.inner.parameters.borrow();
        let value = parameters
            .get(name)
            .ok_or_else(|| Error::ParameterNotDeclared {
                name: name.to_owned(),
            })?;
        T::from_value(value).ok_or_else(|| Error::ParameterType {
            name: name.to_owned(),
            expected: value.type_name(),
            found: T::TYPE_NAME,
        })
    }

    /// Sets a declared parameter; the value must have the parameter's type.
    pub fn set_parameter(&self, name: &str, value: impl Into<ParameterValue>) -> Result<()> {
        let value = value.into();
        let mut parameters = self.inner.parameters.borrow_mut();
        let current = parameters
            .get_mut(name)
            .ok_or_else(|| Error::ParameterNotDeclared {
                name: name.to_owned(),
            })?;
        if current.type_name() != value.type_name() {
            return Err(Error::ParameterType {
                name: name.to_owned(),
                expected: current.type_name(),
                found: value.type_name(),
            });
        }
        *current = value;
        Ok(())
    }

    /// The names of the parameter overrides the node was created with, sorted (what
    /// rclcpp's `automatically_declare_parameters_from_overrides` would declare).
    pub(crate) fn override_names(&self) -> Vec<String> {
        self.inner.overrides.keys().cloned().collect()
    }

    /// The names of the declared parameters, sorted.
    pub fn list_parameters(&self) -> Vec<String> {
        self.inner.parameters.borrow().keys().cloned().collect()
    }
}
