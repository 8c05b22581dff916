//! The DDS side of the transport: one RustDDS participant and ros2-client node per node,
//! bound to the configured interfaces (loopback only by default), ROS 2 topic and type
//! naming, and the discovery checks behind the "wait for a match" calls.

use std::cell::RefCell;
use std::time::{Duration, Instant};

use ros2_client::RmwRequestId;
use ros2_client::dds::rustdds::DomainParticipantBuilder;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::msg::{Message, split_type_name};
use crate::qos::Qos;
use crate::transport::DdsOptions;

/// How often discovery waits re-check.
const DISCOVERY_POLL: Duration = Duration::from_millis(5);

/// A message as ros2-client carries it: serialized field by field, like the message itself.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(transparent)]
pub(crate) struct Wire<M>(pub(crate) M);

impl<M: Message> ros2_client::Message for Wire<M> {}

/// Takes the next message of a kind, with its request id, if one has arrived.
type Receive<T> = Box<dyn Fn() -> Result<Option<(RmwRequestId, T)>>>;

/// The DDS endpoint of a service server: an ordinary ros2-client server, or a part of a
/// ros2-client action server (whose endpoints carry ROS 2's action type names).
pub(crate) struct ServerPort<Req, Resp> {
    /// Takes the next request, if one has arrived.
    pub(crate) receive: Receive<Req>,
    /// Sends the response to a request.
    pub(crate) respond: Box<dyn Fn(RmwRequestId, Resp) -> Result<()>>,
}

impl<Req: Message, Resp: Message> ServerPort<Req, Resp> {
    /// The port of an ordinary server of the service `name`.
    pub(crate) fn plain(
        server: ros2_client::Server<Wire<Req>, Wire<Resp>>,
        name: &str,
    ) -> ServerPort<Req, Resp> {
        let server = std::rc::Rc::new(server);
        let reader = std::rc::Rc::clone(&server);
        let (read_name, write_name) = (name.to_owned(), name.to_owned());
        ServerPort {
            receive: Box::new(move || {
                Ok(reader
                    .receive_request()
                    .map_err(|e| Error::dds(format!("read a request to {read_name}"), e))?
                    .map(|(id, Wire(request))| (id, request)))
            }),
            respond: Box::new(move |id, response| {
                server
                    .send_response(id, Wire(response))
                    .map_err(|e| Error::dds(format!("respond on {write_name}"), e))
            }),
        }
    }
}

/// Sends a request and returns its id.
type Send<T> = Box<dyn Fn(&T) -> Result<RmwRequestId>>;

/// The DDS endpoint of a service client (see [`ServerPort`]).
pub(crate) struct ClientPort<Req, Resp> {
    /// Sends a request and returns its id.
    pub(crate) send: Send<Req>,
    /// Takes the next response, to this client's request or another's.
    pub(crate) receive: Receive<Resp>,
}

impl<Req: Message, Resp: Message> ClientPort<Req, Resp> {
    /// The port of an ordinary client of the service `name`.
    pub(crate) fn plain(
        client: ros2_client::Client<Wire<Req>, Wire<Resp>>,
        name: &str,
    ) -> ClientPort<Req, Resp> {
        let client = std::rc::Rc::new(client);
        let reader = std::rc::Rc::clone(&client);
        let (read_name, write_name) = (name.to_owned(), name.to_owned());
        ClientPort {
            send: Box::new(move |request| {
                client
                    .send_request(Wire(request.clone()))
                    .map_err(|e| Error::dds(format!("send a request to {write_name}"), e))
            }),
            receive: Box::new(move || {
                Ok(reader
                    .receive_response()
                    .map_err(|e| Error::dds(format!("read a response from {read_name}"), e))?
                    .map(|(id, Wire(response))| (id, response)))
            }),
        }
    }
}

/// The DDS endpoint of a publisher: writes one message (see [`ServerPort`]).
pub(crate) type WriterPort<M> = Box<dyn Fn(&M) -> Result<()>>;

/// The DDS endpoint of a subscription: takes the next message (see [`ServerPort`]).
pub(crate) type ReaderPort<M> = Box<dyn Fn() -> Result<Option<M>>>;

/// The port of an ordinary publisher on `topic`.
pub(crate) fn plain_writer<M: Message>(
    publisher: ros2_client::Publisher<Wire<M>>,
    topic: &str,
) -> WriterPort<M> {
    let topic = topic.to_owned();
    Box::new(move |message| {
        publisher
            .publish(Wire(message.clone()))
            .map_err(|e| Error::dds(format!("publish on {topic}"), e))
    })
}

/// The port of an ordinary subscription to `topic`.
pub(crate) fn plain_reader<M: Message>(
    subscription: ros2_client::Subscription<Wire<M>>,
    topic: &str,
) -> ReaderPort<M> {
    let topic = topic.to_owned();
    Box::new(move || {
        Ok(subscription
            .take()
            .map_err(|e| Error::dds(format!("read {topic}"), e))?
            .map(|(Wire(message), _info)| message))
    })
}

/// The DDS half of a node: its own participant (a ros2-client `Context`) and node.
pub(crate) struct DdsNode {
    /// The participant's context (kept for discovery queries).
    context: ros2_client::Context,
    /// The ros2-client node; creating entities needs it mutably.
    pub(crate) node: RefCell<ros2_client::Node>,
}

impl DdsNode {
    /// Creates a participant restricted to the configured interfaces, and a node in it.
    pub(crate) fn new(options: &DdsOptions, namespace: &str, name: &str) -> Result<DdsNode> {
        let participant = DomainParticipantBuilder::new(options.domain_id)
            .with_only_networks(options.networks.addresses())
            .build()
            .map_err(|e| {
                Error::dds(
                    format!("create a participant on domain {}", options.domain_id),
                    e,
                )
            })?;
        let context = ros2_client::Context::from_domain_participant(participant)
            .map_err(|e| Error::dds("create a ROS 2 context", e))?;
        let node_name = ros2_client::NodeName::new(namespace, name)
            .map_err(|e| Error::dds(format!("name the node {name}"), e))?;
        let node = context
            .new_node(
                node_name,
                ros2_client::NodeOptions::new()
                    .enable_rosout(false)
                    .start_parameter_services(false),
            )
            .map_err(|e| Error::dds(format!("create the node {name}"), e))?;
        Ok(DdsNode {
            context,
            node: RefCell::new(node),
        })
    }

    /// Creates the DDS topic of a ROS topic, failing if the domain already carries the
    /// topic with another type.
    pub(crate) fn topic<M: Message>(
        &self,
        topic: &str,
        qos: Qos,
    ) -> Result<ros2_client::dds::rustdds::Topic> {
        let (package, type_name) = split_type_name(M::TYPE_NAME);
        let type_name = ros2_client::MessageTypeName::new(package, type_name);
        for discovered in self.context.discovered_topics() {
            if discovered.name == topic && discovered.type_name != type_name.dds_msg_type() {
                return Err(Error::TypeMismatch {
                    name: topic.to_owned(),
                    existing: discovered.type_name,
                    requested: M::TYPE_NAME.to_owned(),
                });
            }
        }
        let name = ros_name(topic)?;
        self.node
            .borrow()
            .create_topic(&name, type_name, &qos.to_ros2())
            .map_err(|e| Error::dds(format!("create the topic {topic}"), e))
    }

    /// How many subscriptions on the domain read the DDS topic `dds_topic`.
    pub(crate) fn readers_of(&self, dds_topic: &str) -> usize {
        self.participant()
            .discovered_readers()
            .iter()
            .filter(|r| r.subscription_topic_data.topic_name == dds_topic)
            .count()
    }

    /// How many publishers on the domain write the DDS topic `dds_topic`.
    pub(crate) fn writers_of(&self, dds_topic: &str) -> usize {
        self.participant()
            .discovered_writers()
            .iter()
            .filter(|w| w.publication_topic_data.topic_name == dds_topic)
            .count()
    }

    /// The participant's GUID prefix: 12 bytes unique on the domain.
    pub(crate) fn guid_prefix(&self) -> [u8; 12] {
        use ros2_client::dds::rustdds::RTPSEntity;
        let guid = self.participant().guid().to_bytes();
        let mut prefix = [0; 12];
        prefix.copy_from_slice(&guid[..12]);
        prefix
    }

    fn participant(&self) -> ros2_client::dds::rustdds::DomainParticipant {
        self.context.domain_participant()
    }
}

/// A fully qualified ROS name as ros2-client's `Name`.
pub(crate) fn ros_name(fully_qualified: &str) -> Result<ros2_client::Name> {
    ros2_client::Name::parse(fully_qualified)
        .map_err(|e| Error::dds(format!("parse the name {fully_qualified}"), e))
}

/// The DDS topic of a ROS topic: `/scan` is `rt/scan`.
pub(crate) fn topic_dds_name(topic: &str) -> String {
    format!("rt{topic}")
}

/// The DDS request and reply topics of a ROS service: `rq/<name>Request`, `rr/<name>Reply`.
pub(crate) fn service_dds_names(service: &str) -> (String, String) {
    (format!("rq{service}Request"), format!("rr{service}Reply"))
}

/// The service type name as ros2-client wants it.
pub(crate) fn service_type_name(full: &'static str) -> ros2_client::ServiceTypeName {
    let (package, type_name) = split_type_name(full);
    ros2_client::ServiceTypeName::new(package, type_name)
}

/// How long RustDDS takes, at most, from discovering a remote endpoint to matching it with
/// the local one (its event loop applies discovery results asynchronously).
const MATCH_SETTLE: Duration = Duration::from_millis(100);

/// Waits for RustDDS to match an endpoint that discovery has just reported.
pub(crate) fn settle_match() {
    std::thread::sleep(MATCH_SETTLE);
}

/// Polls `done` until it holds or `timeout` passes.
pub(crate) fn wait_until(
    what: impl FnOnce() -> String,
    timeout: Duration,
    mut done: impl FnMut() -> bool,
) -> Result<()> {
    let started = Instant::now();
    while !done() {
        if started.elapsed() >= timeout {
            return Err(Error::Timeout {
                what: what(),
                waited: started.elapsed(),
            });
        }
        std::thread::sleep(DISCOVERY_POLL);
    }
    Ok(())
}
