//! Service clients, and the futures their requests return.

use std::any::Any;
use std::cell::RefCell;
use std::collections::{BTreeMap, VecDeque};
use std::rc::{Rc, Weak};
use std::time::Duration;

use ros2_client::{RmwRequestId, ServiceMapping};

use crate::dds::{self, ClientPort, DdsNode};
use crate::error::{Error, Result};
use crate::executor::{Core, Entity, Readiness};
use crate::inproc::{ReplyTo, ResponseSink};
use crate::msg::ServiceType;
use crate::node::NodeContext;
use crate::qos::Qos;

/// Which request a response answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum RequestKey {
    InProcess(u64),
    Dds(RmwRequestId),
}

struct ResponseQueue<S: ServiceType> {
    items: RefCell<VecDeque<(u64, RequestKey, S::Response)>>,
}

impl<S: ServiceType> ResponseSink for ResponseQueue<S> {
    fn deliver(&self, seq: u64, request_id: u64, response: Box<dyn Any>) {
        if let Ok(response) = response.downcast::<S::Response>() {
            self.items
                .borrow_mut()
                .push_back((seq, RequestKey::InProcess(request_id), *response));
        }
    }
}

/// Where a response lands.
pub(crate) type Slot<R> = RefCell<Option<R>>;

/// A callback run with the response.
type ResponseCallback<R> = Box<dyn FnOnce(&R)>;

struct Pending<R> {
    slot: Weak<Slot<R>>,
    callback: Option<ResponseCallback<R>>,
}

/// Makes the DDS endpoint of a client, given the node's DDS half and the resolved name.
pub(crate) type MakeClientPort<S> = Box<
    dyn FnOnce(
        &DdsNode,
        &str,
    )
        -> Result<ClientPort<<S as ServiceType>::Request, <S as ServiceType>::Response>>,
>;

struct ClientEntity<S: ServiceType> {
    node: NodeContext,
    name: String,
    queue: Rc<ResponseQueue<S>>,
    pending: RefCell<BTreeMap<RequestKey, Pending<S::Response>>>,
    dds: Option<ClientPort<S::Request, S::Response>>,
}

impl<S: ServiceType> Entity for ClientEntity<S> {
    fn fetch(&self, core: &Core) -> Result<()> {
        if let Some(port) = &self.dds {
            while let Some((id, response)) = (port.receive)()? {
                self.queue.items.borrow_mut().push_back((
                    core.next_seq(),
                    RequestKey::Dds(id),
                    response,
                ));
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
        let Some((_, key, response)) = next else {
            return Ok(());
        };
        // A response to nobody's request (another client's, over DDS) is dropped.
        let pending = self.pending.borrow_mut().remove(&key);
        if let Some(pending) = pending {
            if let Some(callback) = pending.callback {
                callback(&response);
            }
            if let Some(slot) = pending.slot.upgrade() {
                *slot.borrow_mut() = Some(response);
            }
        }
        Ok(())
    }
}

/// The eventual response to one request: poll it with [`ResponseFuture::is_ready`] and
/// [`ResponseFuture::take`], or wait for it with
/// [`Executor::spin_until_future_complete`](crate::Executor::spin_until_future_complete).
pub struct ResponseFuture<R> {
    slot: Rc<Slot<R>>,
    service: String,
}

impl<R> std::fmt::Debug for ResponseFuture<R> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ResponseFuture")
            .field("service", &self.service)
            .field("ready", &self.is_ready())
            .finish()
    }
}

impl<R> ResponseFuture<R> {
    /// An empty future for a response from `service`, and the slot that fills it.
    pub(crate) fn pending(service: &str) -> (ResponseFuture<R>, Rc<Slot<R>>) {
        let slot = Rc::new(RefCell::new(None));
        let future = ResponseFuture {
            slot: Rc::clone(&slot),
            service: service.to_owned(),
        };
        (future, slot)
    }

    /// Whether the response has arrived and not been taken.
    pub fn is_ready(&self) -> bool {
        self.slot.borrow().is_some()
    }

    /// The response, if it has arrived; taking it leaves the future empty.
    pub fn take(&self) -> Option<R> {
        self.slot.borrow_mut().take()
    }

    /// The service the request went to.
    pub fn service_name(&self) -> &str {
        &self.service
    }
}

/// A client of a service of type `S`.
pub struct Client<S: ServiceType> {
    entity: Rc<ClientEntity<S>>,
}

impl<S: ServiceType> std::fmt::Debug for Client<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Client")
            .field("service", &self.entity.name)
            .field("type", &S::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<S: ServiceType> Client<S> {
    /// A client whose DDS endpoint is an ordinary ros2-client client.
    pub(crate) fn new(node: &NodeContext, name: &str) -> Result<Client<S>> {
        Client::with_port(
            node,
            name,
            Box::new(|dds_node, name| {
                let qos = Qos::services().to_ros2();
                let client = dds_node
                    .node
                    .borrow_mut()
                    .create_client(
                        ServiceMapping::Enhanced,
                        &dds::ros_name(name)?,
                        &dds::service_type_name(S::TYPE_NAME),
                        qos.clone(),
                        qos,
                    )
                    .map_err(|e| Error::dds(format!("create a client of {name}"), e))?;
                Ok(ClientPort::plain(client, name))
            }),
        )
    }

    /// A client whose DDS endpoint `make_port` makes.
    pub(crate) fn with_port(
        node: &NodeContext,
        name: &str,
        make_port: MakeClientPort<S>,
    ) -> Result<Client<S>> {
        node.core.check_running()?;
        let name = node.resolve(name)?;
        let dds = match &node.dds {
            None => {
                if let Some((existing, _)) = node.core.bus().and_then(|bus| bus.service(&name))
                    && existing != S::TYPE_NAME
                {
                    return Err(Error::TypeMismatch {
                        name,
                        existing: existing.to_owned(),
                        requested: S::TYPE_NAME.to_owned(),
                    });
                }
                None
            }
            Some(dds_node) => Some(make_port(dds_node, &name)?),
        };
        let entity = Rc::new(ClientEntity {
            node: node.clone(),
            name,
            queue: Rc::new(ResponseQueue {
                items: RefCell::new(VecDeque::new()),
            }),
            pending: RefCell::new(BTreeMap::new()),
            dds,
        });
        let weak: Weak<dyn Entity> = Rc::downgrade(&(entity.clone() as Rc<dyn Entity>));
        node.core.register(weak);
        Ok(Client { entity })
    }

    /// The fully qualified service name.
    pub fn service_name(&self) -> &str {
        &self.entity.name
    }

    /// Whether a server of the service is available (over DDS: its request reader and
    /// reply writer are discovered).
    pub fn service_is_ready(&self) -> bool {
        let entity = &self.entity;
        match &entity.node.dds {
            None => entity
                .node
                .core
                .bus()
                .and_then(|bus| bus.service(&entity.name))
                .is_some_and(|(type_name, _)| type_name == S::TYPE_NAME),
            Some(dds_node) => {
                let (request_topic, reply_topic) = dds::service_dds_names(&entity.name);
                dds_node.readers_of(&request_topic) > 0 && dds_node.writers_of(&reply_topic) > 0
            }
        }
    }

    /// Waits until a server is available; [`Error::Timeout`] if none appears within
    /// `timeout` (in-process: if there is none now).
    pub fn wait_for_service(&self, timeout: Duration) -> Result<()> {
        let what = || format!("the service {}", self.entity.name);
        if self.entity.node.dds.is_none() {
            return if self.service_is_ready() {
                Ok(())
            } else {
                Err(Error::Timeout {
                    what: what(),
                    waited: Duration::ZERO,
                })
            };
        }
        dds::wait_until(what, timeout, || self.service_is_ready())?;
        dds::settle_match();
        Ok(())
    }

    /// Sends a request; the response arrives in the returned future when the executor runs.
    /// Without a server the request is lost, and waiting for the future times out.
    pub fn async_send_request(&self, request: &S::Request) -> Result<ResponseFuture<S::Response>> {
        self.send(request, None)
    }

    /// Sends a request; `callback` runs in the executor with the response, which also
    /// arrives in the returned future.
    pub fn async_send_request_with_callback(
        &self,
        request: &S::Request,
        callback: impl FnOnce(&S::Response) + 'static,
    ) -> Result<ResponseFuture<S::Response>> {
        self.send(request, Some(Box::new(callback)))
    }

    fn send(
        &self,
        request: &S::Request,
        callback: Option<ResponseCallback<S::Response>>,
    ) -> Result<ResponseFuture<S::Response>> {
        let entity = &self.entity;
        let core = &entity.node.core;
        core.check_running()?;
        let key = match &entity.dds {
            None => {
                let id = core.next_id();
                if let Some((type_name, server)) =
                    core.bus().and_then(|bus| bus.service(&entity.name))
                    && type_name == S::TYPE_NAME
                {
                    let sink: Rc<dyn ResponseSink> = entity.queue.clone();
                    server.deliver(
                        core.next_seq(),
                        request,
                        ReplyTo {
                            client: Rc::downgrade(&sink),
                            request_id: id,
                        },
                    );
                }
                RequestKey::InProcess(id)
            }
            Some(port) => RequestKey::Dds((port.send)(request)?),
        };
        let (future, slot) = ResponseFuture::pending(&entity.name);
        entity.pending.borrow_mut().insert(
            key,
            Pending {
                slot: Rc::downgrade(&slot),
                callback,
            },
        );
        Ok(future)
    }
}
