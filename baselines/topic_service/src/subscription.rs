//! Typed subscriptions and their bounded message queues.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::rc::{Rc, Weak};
use std::time::Duration;

use crate::dds::{self, DdsNode, ReaderPort};
use crate::error::{Error, Result};
use crate::executor::{Core, Entity, Readiness};
use crate::inproc::TopicSink;
use crate::msg::Message;
use crate::node::NodeContext;
use crate::qos::Qos;

/// Received messages waiting for the callback: keep last `depth`, oldest dropped first.
pub(crate) struct MessageQueue<M> {
    qos: Qos,
    items: RefCell<VecDeque<(u64, M)>>,
    dropped: Cell<u64>,
}

impl<M> MessageQueue<M> {
    fn push(&self, seq: u64, message: M) {
        let mut items = self.items.borrow_mut();
        items.push_back((seq, message));
        while items.len() > self.qos.depth {
            items.pop_front();
            self.dropped.set(self.dropped.get() + 1);
        }
    }
}

impl<M: Message> TopicSink for MessageQueue<M> {
    fn qos(&self) -> Qos {
        self.qos
    }

    fn deliver(&self, seq: u64, message: &dyn Any) {
        if let Some(message) = message.downcast_ref::<M>() {
            self.push(seq, message.clone());
        }
    }
}

type Callback<M> = Box<dyn FnMut(&M)>;

/// Makes the DDS endpoint of a subscription, given the node's DDS half and the topic.
pub(crate) type MakeReaderPort<M> = Box<dyn FnOnce(&DdsNode, &str) -> Result<ReaderPort<M>>>;

struct SubscriptionEntity<M: Message> {
    node: NodeContext,
    topic: String,
    queue: Rc<MessageQueue<M>>,
    callback: RefCell<Callback<M>>,
    dds: Option<ReaderPort<M>>,
}

impl<M: Message> Entity for SubscriptionEntity<M> {
    fn fetch(&self, core: &Core) -> Result<()> {
        if let Some(port) = &self.dds {
            while let Some(message) = port()? {
                self.queue.push(core.next_seq(), message);
            }
        }
        Ok(())
    }

    fn readiness(&self) -> Option<Readiness> {
        self.queue
            .items
            .borrow()
            .front()
            .map(|(seq, _)| Readiness::Message(*seq))
    }

    fn execute(&self, _core: &Core) -> Result<()> {
        let next = self.queue.items.borrow_mut().pop_front();
        if let Some((_, message)) = next {
            (self.callback.borrow_mut())(&message);
        }
        Ok(())
    }
}

/// A subscription to a topic of type `M`; its callback runs in the executor.
pub struct Subscription<M: Message> {
    entity: Rc<SubscriptionEntity<M>>,
}

impl<M: Message> std::fmt::Debug for Subscription<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Subscription")
            .field("topic", &self.entity.topic)
            .field("type", &M::TYPE_NAME)
            .finish_non_exhaustive()
    }
}

impl<M: Message> Subscription<M> {
    /// A subscription whose DDS endpoint is an ordinary ros2-client subscription.
    pub(crate) fn new(
        node: &NodeContext,
        topic: &str,
        qos: Qos,
        callback: Callback<M>,
    ) -> Result<Subscription<M>> {
        Subscription::with_port(
            node,
            topic,
            qos,
            callback,
            Box::new(move |dds_node, topic| {
                let dds_topic = dds_node.topic::<M>(topic, qos)?;
                let subscription = dds_node
                    .node
                    .borrow_mut()
                    .create_subscription(&dds_topic, None)
                    .map_err(|e| Error::dds(format!("subscribe to {topic}"), e))?;
                Ok(dds::plain_reader(subscription, topic))
            }),
        )
    }

    /// A subscription whose DDS endpoint `make_port` makes.
    pub(crate) fn with_port(
        node: &NodeContext,
        topic: &str,
        qos: Qos,
        callback: Callback<M>,
        make_port: MakeReaderPort<M>,
    ) -> Result<Subscription<M>> {
        node.core.check_running()?;
        let topic = node.resolve(topic)?;
        let queue = Rc::new(MessageQueue {
            qos,
            items: RefCell::new(VecDeque::new()),
            dropped: Cell::new(0),
        });
        let dds = if let Some(bus) = node.core.bus() {
            let sink: Rc<dyn TopicSink> = queue.clone();
            let latched = bus.add_subscription(&topic, M::TYPE_NAME, Rc::downgrade(&sink), qos)?;
            for message in latched {
                if let Some(message) = message.downcast_ref::<M>() {
                    queue.push(node.core.next_seq(), message.clone());
                }
            }
            None
        } else {
            let dds_node = node.dds.as_ref().ok_or(Error::Shutdown)?;
            Some(make_port(dds_node, &topic)?)
        };
        let entity = Rc::new(SubscriptionEntity {
            node: node.clone(),
            topic,
            queue,
            callback: RefCell::new(callback),
            dds,
        });
        let weak: Weak<dyn Entity> = Rc::downgrade(&(entity.clone() as Rc<dyn Entity>));
        node.core.register(weak);
        Ok(Subscription { entity })
    }

    /// The fully qualified topic name.
    pub fn topic_name(&self) -> &str {
        &self.entity.topic
    }

    /// How many messages were dropped because the queue was full (QoS depth overflow).
    pub fn dropped_count(&self) -> u64 {
        self.entity.queue.dropped.get()
    }

    /// How many messages wait for the callback.
    pub fn queued_count(&self) -> usize {
        self.entity.queue.items.borrow().len()
    }

    /// How many publishers of the topic exist (over DDS: discovered on the domain).
    pub fn publisher_count(&self) -> usize {
        let entity = &self.entity;
        match &entity.node.dds {
            None => usize::from(self.has_inproc_publisher()),
            Some(dds_node) => dds_node.writers_of(&dds::topic_dds_name(&entity.topic)),
        }
    }

    fn has_inproc_publisher(&self) -> bool {
        // In-process there is no discovery delay; "publisher count" reports whether any
        // publisher exists, which is all a discovery wait needs.
        self.entity
            .node
            .core
            .bus()
            .is_some_and(|bus| bus.has_publisher(&self.entity.topic))
    }

    /// Waits until a publisher of the topic is discovered. In-process it only checks.
    pub fn wait_for_publishers(&self, timeout: Duration) -> Result<()> {
        let what = || format!("a publisher on {}", self.entity.topic);
        if self.entity.node.dds.is_none() {
            return if self.publisher_count() > 0 {
                Ok(())
            } else {
                Err(Error::Timeout {
                    what: what(),
                    waited: Duration::ZERO,
                })
            };
        }
        dds::wait_until(what, timeout, || self.publisher_count() > 0)?;
        dds::settle_match();
        Ok(())
    }
}
