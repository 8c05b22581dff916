//! Service servers: a callback that turns each request into a response.

use std::any::Any;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::{Rc, Weak};

use ros2_client::{RmwRequestId, ServiceMapping};

use crate::dds::{self, Wire};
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

type Handler<S> = Box<dyn FnMut(&<S as ServiceType>::Request) -> <S as ServiceType>::Response>;
type DdsServer<S> =
    ros2_client::Server<Wire<<S as ServiceType>::Request>, Wire<<S as ServiceType>::Response>>;

struct ServiceEntity<S: ServiceType> {
    /// Keeps the node's participant alive while the service lives.
    _node: NodeContext,
    name: String,
    queue: Rc<RequestQueue<S>>,
    callback: RefCell<Handler<S>>,
    dds: Option<DdsServer<S>>,
}

impl<S: ServiceType> Entity for ServiceEntity<S> {
    fn fetch(&self, core: &Core) -> Result<()> {
        if let Some(server) = &self.dds {
            while let Some((id, Wire(request))) = server
                .receive_request()
                .map_err(|e| Error::dds(format!("read a request to {}", self.name), e))?
            {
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

    fn execute(&self, core: &Core) -> Result<()> {
        let next = self.queue.items.borrow_mut().pop_front();
        let Some((_, request, reply)) = next else {
            return Ok(());
        };
        let response = (self.callback.borrow_mut())(&request);
        match reply {
            Reply::InProcess(reply) => {
                if let Some(client) = reply.client.upgrade() {
                    client.deliver(core.next_seq(), reply.request_id, Box::new(response));
                }
                Ok(())
            }
            Reply::Dds(id) => match &self.dds {
                Some(server) => server
                    .send_response(id, Wire(response))
                    .map_err(|e| Error::dds(format!("respond on {}", self.name), e)),
                None => Ok(()),
            },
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
    pub(crate) fn new(node: &NodeContext, name: &str, callback: Handler<S>) -> Result<Service<S>> {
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
            let (request_topic, _) = dds::service_dds_names(&name);
            if dds_node.writers_of(&dds::service_dds_names(&name).1) > 0
                && dds_node.readers_of(&request_topic) > 0
            {
                return Err(Error::DuplicateService { name });
            }
            let qos = Qos::services().to_ros2();
            let server = dds_node
                .node
                .borrow_mut()
                .create_server(
                    ServiceMapping::Enhanced,
                    &dds::ros_name(&name)?,
                    &dds::service_type_name(S::TYPE_NAME),
                    qos.clone(),
                    qos,
                )
                .map_err(|e| Error::dds(format!("create the service {name}"), e))?;
            Some(server)
        };
        let entity = Rc::new(ServiceEntity {
            _node: node.clone(),
            name,
            queue,
            callback: RefCell::new(callback),
            dds,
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
