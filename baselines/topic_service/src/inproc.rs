//! The in-process transport: a bus of topics and services inside one executor. Publishing
//! copies the message into the queue of every matching subscription at once, each delivery
//! stamped with the executor's next sequence number, which fixes the order callbacks run in.

use std::any::Any;
use std::cell::RefCell;
use std::collections::{BTreeMap, VecDeque};
use std::rc::{Rc, Weak};

use crate::error::{Error, Result};
use crate::qos::{Durability, Qos};

/// Something that receives messages of a topic: a subscription's queue.
pub(crate) trait TopicSink {
    /// The subscription's QoS.
    fn qos(&self) -> Qos;
    /// Queues a copy of `message` (of the topic's type) under sequence number `seq`.
    fn deliver(&self, seq: u64, message: &dyn Any);
}

/// The retained history of a transient-local publisher.
#[derive(Debug)]
pub(crate) struct PublisherHistory {
    /// The publisher's QoS.
    pub(crate) qos: Qos,
    /// Its last `qos.depth` messages, oldest first.
    pub(crate) messages: RefCell<VecDeque<Rc<dyn Any>>>,
}

#[derive(Default)]
struct TopicEntry {
    type_name: &'static str,
    subscriptions: Vec<Weak<dyn TopicSink>>,
    publishers: Vec<Weak<PublisherHistory>>,
}

impl TopicEntry {
    fn prune(&mut self) {
        self.subscriptions.retain(|s| s.strong_count() > 0);
        self.publishers.retain(|p| p.strong_count() > 0);
    }

    fn is_unused(&self) -> bool {
        self.subscriptions.is_empty() && self.publishers.is_empty()
    }
}

/// Something that receives requests of a service: a service server's queue.
pub(crate) trait RequestSink {
    /// Queues a copy of `request` under `seq`, to be answered through `reply`.
    fn deliver(&self, seq: u64, request: &dyn Any, reply: ReplyTo);
}

/// Something that receives responses: a client's queue.
pub(crate) trait ResponseSink {
    /// Queues `response` to request `request_id` under `seq`.
    fn deliver(&self, seq: u64, request_id: u64, response: Box<dyn Any>);
}

/// Where the response to an in-process request goes.
#[derive(Clone)]
pub(crate) struct ReplyTo {
    /// The client's queue.
    pub(crate) client: Weak<dyn ResponseSink>,
    /// The client's id of the request.
    pub(crate) request_id: u64,
}

struct ServiceEntry {
    type_name: &'static str,
    sink: Weak<dyn RequestSink>,
}

/// All topics and services of one executor's in-process graph.
#[derive(Default)]
pub(crate) struct Bus {
    topics: RefCell<BTreeMap<String, TopicEntry>>,
    services: RefCell<BTreeMap<String, ServiceEntry>>,
}

impl Bus {
    fn check_type(entry: &mut TopicEntry, topic: &str, type_name: &'static str) -> Result<()> {
        entry.prune();
        if entry.is_unused() {
            entry.type_name = type_name;
        }
        if entry.type_name != type_name {
            return Err(Error::TypeMismatch {
                name: topic.to_owned(),
                existing: entry.type_name.to_owned(),
                requested: type_name.to_owned(),
            });
        }
        Ok(())
    }

    /// Registers a publisher; it keeps its history only if transient-local.
    pub(crate) fn add_publisher(
        &self,
        topic: &str,
        type_name: &'static str,
        history: &Rc<PublisherHistory>,
    ) -> Result<()> {
        let mut topics = self.topics.borrow_mut();
        let entry = topics.entry(topic.to_owned()).or_default();
        Self::check_type(entry, topic, type_name)?;
        entry.publishers.push(Rc::downgrade(history));
        Ok(())
    }

    /// Registers a subscription and returns the latched messages it gets at once, in the
    /// order of the publishers' creation (for a transient-local subscription).
    pub(crate) fn add_subscription(
        &self,
        topic: &str,
        type_name: &'static str,
        sink: Weak<dyn TopicSink>,
        qos: Qos,
    ) -> Result<Vec<Rc<dyn Any>>> {
        let mut topics = self.topics.borrow_mut();
        let entry = topics.entry(topic.to_owned()).or_default();
        Self::check_type(entry, topic, type_name)?;
        entry.subscriptions.push(sink);
        let mut latched = Vec::new();
        if qos.durability == Durability::TransientLocal {
            for publisher in entry.publishers.iter().filter_map(Weak::upgrade) {
                if publisher.qos.matches(&qos) {
                    latched.extend(publisher.messages.borrow().iter().cloned());
                }
            }
        }
        Ok(latched)
    }

    /// The live subscriptions of `topic` that match a publisher with `qos`, in creation order.
    pub(crate) fn subscribers(&self, topic: &str, qos: &Qos) -> Vec<Rc<dyn TopicSink>> {
        let mut topics = self.topics.borrow_mut();
        let Some(entry) = topics.get_mut(topic) else {
            return Vec::new();
        };
        entry.prune();
        entry
            .subscriptions
            .iter()
            .filter_map(Weak::upgrade)
            .filter(|s| qos.matches(&s.qos()))
            .collect()
    }

    /// Whether a live publisher exists on `topic`.
    pub(crate) fn has_publisher(&self, topic: &str) -> bool {
        self.topics
            .borrow()
            .get(topic)
            .is_some_and(|entry| entry.publishers.iter().any(|p| p.strong_count() > 0))
    }

    /// Registers a service server; an error if a live one has the name already.
    pub(crate) fn add_service(
        &self,
        name: &str,
        type_name: &'static str,
        sink: Weak<dyn RequestSink>,
    ) -> Result<()> {
        let mut services = self.services.borrow_mut();
        if let Some(existing) = services.get(name)
            && existing.sink.strong_count() > 0
        {
            return Err(Error::DuplicateService {
                name: name.to_owned(),
            });
        }
        services.insert(name.to_owned(), ServiceEntry { type_name, sink });
        Ok(())
    }

    /// The live server of a service, if any, with its type name.
    pub(crate) fn service(&self, name: &str) -> Option<(&'static str, Rc<dyn RequestSink>)> {
        let services = self.services.borrow();
        let entry = services.get(name)?;
        Some((entry.type_name, entry.sink.upgrade()?))
    }
}
