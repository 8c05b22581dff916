//! Service servers: a callback that turns each request into a response, at once or later
//! through a [`ServiceResponder`] (rclcpp's deferred responses).

use std::any::Any;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::{Rc, Weak};

use ros2_client::{RmwRequestId, ServiceMapping};

use crate::dds::{self, DdsNode, ServerPort};
use crate::error::{Error, Result};
use crate::executor::{Core, Entity, Readiness};
use crate::inproc::{ReplyTo, RequestSink};
use crate::msg::ServiceType;
use crate::node::NodeContext;
use crate::qos::Qos;

/// Where a request's response goes.
enum Reply {
    InProcess(ReplyTo),
    Dds(RmwRequestId),
}

struct RequestQueue<S: ServiceType> {
    items: RefCell<VecDeque<(u64, S::Request, Reply)>>,
}

impl<S: ServiceType> RequestSink for RequestQueue<S> {
    fn deliver(&self, seq: u64, request: &dyn Any, reply: ReplyTo) {
        if let Some(request) = request.downcast_ref::<S::Request>() {
            self.items
                .borrow_mut()
                .push_back((seq, request.clone(), Reply::InProcess(reply)));
        }
    }
}

/// A service's callback: gets each request with the responder that answers it; an error
/// (from answering at once) ends the executor's spin.
pub(crate) type Handler<S> =
    Box<dyn FnMut(&<S as ServiceType>::Request, ServiceResponder<S>) -> Result<()>>;

/// Makes the DDS endpoint of a service, given the node's DDS half and the resolved name.
pub(crate) type MakeServerPort<S> = Box<
    dyn FnOnce(
        &DdsNode,
        &str,
    )
        -> Result<ServerPort<<S as ServiceType>::Request, <S as ServiceType>::Response>>,
>;

struct ServiceEntity<S: ServiceType> {
    node: NodeContext,
    name: String,
    queue: Rc<RequestQueue<S>>,
    callback: RefCell<Handler<S>>,
    dds: Option<ServerPort<S::Request, S::Response>>,
    this: Weak<ServiceEntity<S>>,
}

impl<S: ServiceType> ServiceEntity<S> {
    fn respond(&self, reply: Reply, response: S::Response) -> Result<()> {
        self.node.core.check_running()?;
        match reply {
            Reply::InProcess(reply) => {
                if let Some(client) = reply.client.upgrade() {
                    client.deliver(
                        self.node.core.next_seq(),
                        reply.request_id,
                        Box::new(response),
                    );
                }
                Ok(())
            }
            Reply::Dds(id) => match &self.dds {
                Some(port) => (port.respond)(id, response),
                None => Ok(()),
            },
        }
    }
}

impl<S: ServiceType> Entity for ServiceEntity<S> {
    fn fetch(&self, core: &Core) -> Result<()> {
        if let Some(port) = &self.dds {
            while let Some((id, request)) = (port.receive)()? {
                self.queue
                    .items
                    .borrow_mut()
                    .push_back((core.next_seq(), request, Reply::Dds(id)));
            }
        }
        Ok(())
    }

    fn readiness(&self) -> Option<Readiness> {
        self.queue
            .items
            .borrow()
            .front()
            .map(|(seq, _, _)| Readiness::Message(*seq))
    }

    fn execute(&self, _core: &Core) -> Result<()> {
        let next = self.queue.items.borrow_mut().pop_front();
        let Some((_, request, reply)) = next else {
            return Ok(());
        };
        let responder = ServiceResponder {
            service: self.this.clone(),
            reply,
        };
        (self.callback.borrow_mut())(&request, responder)
    }
}

/// The right to answer one request, handed to a deferred service's callback (see
/// [`Node::create_deferred_service`](crate::Node::create_deferred_service)); keep it and
/// call [`ServiceResponder::send`] when the response is ready, from any later callback.
/// Dropping it unanswered leaves the client waiting, as in rclcpp.
pub struct ServiceResponder<S: ServiceType> {
    service: Weak<ServiceEntity<S>>,
    reply: Reply,
}

impl<S: ServiceType> std::fmt::Debug for ServiceResponder<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ServiceResponder")
            .field("type", &S::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<S: ServiceType> ServiceResponder<S> {
    /// Sends the response. If the service has been dropped meanwhile, nothing is sent (the
    /// client sees a server that went away).
    pub fn send(self, response: S::Response) -> Result<()> {
        match self.service.upgrade() {
            Some(service) => service.respond(self.reply, response),
            None => Ok(()),
        }
    }
}

/// A service server of type `S`; its callback runs in the executor while the handle lives.
pub struct Service<S: ServiceType> {
    entity: Rc<ServiceEntity<S>>,
}

impl<S: ServiceType> std::fmt::Debug for Service<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Service")
            .field("name", &self.entity.name)
            .field("type", &S::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<S: ServiceType> Service<S> {
    /// A service whose DDS endpoint is an ordinary ros2-client server.
    pub(crate) fn new(node: &NodeContext, name: &str, callback: Handler<S>) -> Result<Service<S>> {
        Service::with_port(
            node,
            name,
            callback,
            Box::new(|dds_node, name| {
                let qos = Qos::services().to_ros2();
                let server = dds_node
                    .node
                    .borrow_mut()
                    .create_server(
                        ServiceMapping::Enhanced,
                        &dds::ros_name(name)?,
                        &dds::service_type_name(S::TYPE_NAME),
                        qos.clone(),
                        qos,
                    )
                    .map_err(|e| Error::dds(format!("create the service {name}"), e))?;
                Ok(ServerPort::plain(server, name))
            }),
        )
    }

    /// A service whose DDS endpoint `make_port` makes.
    pub(crate) fn with_port(
        node: &NodeContext,
        name: &str,
        callback: Handler<S>,
        make_port: MakeServerPort<S>,
    ) -> Result<Service<S>> {
        node.core.check_running()?;
        let name = node.resolve(name)?;
        let queue = Rc::new(RequestQueue::<S> {
            items: RefCell::new(VecDeque::new()),
        });
        let dds = if let Some(bus) = node.core.bus() {
            let sink: Rc<dyn RequestSink> = queue.clone();
            bus.add_service(&name, S::TYPE_NAME, Rc::downgrade(&sink))?;
            None
        } else {
            let dds_node = node.dds.as_ref().ok_or(Error::Shutdown)?;
            let (request_topic, reply_topic) = dds::service_dds_names(&name);
            if dds_node.writers_of(&reply_topic) > 0 && dds_node.readers_of(&request_topic) > 0 {
                return Err(Error::DuplicateService { name });
            }
            Some(make_port(dds_node, &name)?)
        };
        let entity = Rc::new_cyclic(|this| ServiceEntity {
            node: node.clone(),
            name,
            queue,
            callback: RefCell::new(callback),
            dds,
            this: this.clone(),
        });
        let weak: Weak<dyn Entity> = Rc::downgrade(&(entity.clone() as Rc<dyn Entity>));
        node.core.register(weak);
        Ok(Service { entity })
    }

    /// The fully qualified service name.
    pub fn service_name(&self) -> &str {
        &self.entity.name
    }
}
