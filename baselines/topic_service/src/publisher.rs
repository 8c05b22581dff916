//! Typed publishers.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use std::time::Duration;

use crate::cdr;
use crate::dds::{self, DdsNode, WriterPort};
use crate::error::{Error, Result};
use crate::inproc::PublisherHistory;
use crate::msg::Message;
use crate::node::NodeContext;
use crate::qos::{Durability, Qos};
use crate::tap::TapRecord;

enum Backend<M: Message> {
    InProcess(Rc<PublisherHistory>),
    Dds(WriterPort<M>),
}

/// Makes the DDS endpoint of a publisher, given the node's DDS half and the resolved topic.
pub(crate) type MakeWriterPort<M> = Box<dyn FnOnce(&DdsNode, &str) -> Result<WriterPort<M>>>;

struct Inner<M: Message> {
    node: NodeContext,
    topic: String,
    qos: Qos,
    backend: Backend<M>,
}

/// Publishes messages of type `M` on one topic. Cloning gives another handle to the same
/// publisher, for use inside callbacks.
pub struct Publisher<M: Message> {
    inner: Rc<Inner<M>>,
}

impl<M: Message> Clone for Publisher<M> {
    fn clone(&self) -> Self {
        Publisher {
            inner: Rc::clone(&self.inner),
        }
    }
}

impl<M: Message> std::fmt::Debug for Publisher<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Publisher")
            .field("topic", &self.inner.topic)
            .field("type", &M::TYPE_NAME)
            .field("qos", &self.inner.qos)
            .finish()
    }
}

impl<M: Message> Publisher<M> {
    /// A publisher whose DDS endpoint is an ordinary ros2-client publisher.
    pub(crate) fn new(node: &NodeContext, topic: &str, qos: Qos) -> Result<Publisher<M>> {
        Publisher::with_port(
            node,
            topic,
            qos,
            Box::new(move |dds_node, topic| {
                let dds_topic = dds_node.topic::<M>(topic, qos)?;
                let publisher = dds_node
                    .node
                    .borrow_mut()
                    .create_publisher(&dds_topic, None)
                    .map_err(|e| Error::dds(format!("create a publisher on {topic}"), e))?;
                Ok(dds::plain_writer(publisher, topic))
            }),
        )
    }

    /// A publisher whose DDS endpoint `make_port` makes.
    pub(crate) fn with_port(
        node: &NodeContext,
        topic: &str,
        qos: Qos,
        make_port: MakeWriterPort<M>,
    ) -> Result<Publisher<M>> {
        node.core.check_running()?;
        let topic = node.resolve(topic)?;
        let backend = if let Some(bus) = node.core.bus() {
            let history = Rc::new(PublisherHistory {
                qos,
                messages: RefCell::new(VecDeque::new()),
            });
            bus.add_publisher(&topic, M::TYPE_NAME, &history)?;
            Backend::InProcess(history)
        } else {
            let dds_node = node.dds.as_ref().ok_or(Error::Shutdown)?;
            Backend::Dds(make_port(dds_node, &topic)?)
        };
        Ok(Publisher {
            inner: Rc::new(Inner {
                node: node.clone(),
                topic,
                qos,
                backend,
            }),
        })
    }

    /// The fully qualified topic name.
    pub fn topic_name(&self) -> &str {
        &self.inner.topic
    }

    /// The publisher's QoS.
    pub fn qos(&self) -> Qos {
        self.inner.qos
    }

    /// Publishes a message: in-process it is queued at once for every matching
    /// subscription; over DDS it is written to the participant.
    pub fn publish(&self, message: &M) -> Result<()> {
        let inner = &self.inner;
        let core = &inner.node.core;
        core.check_running()?;
        if core.has_tap() {
            core.tap(&TapRecord {
                topic: inner.topic.clone(),
                type_name: M::TYPE_NAME,
                node: inner.node.fully_qualified_name.to_string(),
                stamp: inner.node.clock.now(),
                cdr: cdr::encode(message)?,
            });
        }
        match &inner.backend {
            Backend::InProcess(history) => {
                if inner.qos.durability == Durability::TransientLocal {
                    let mut kept = history.messages.borrow_mut();
                    kept.push_back(Rc::new(message.clone()));
                    while kept.len() > inner.qos.depth {
                        kept.pop_front();
                    }
                }
                let bus = core.bus().ok_or(Error::Shutdown)?;
                for subscription in bus.subscribers(&inner.topic, &inner.qos) {
                    subscription.deliver(core.next_seq(), message);
                }
                Ok(())
            }
            Backend::Dds(port) => port(message),
        }
    }

    /// How many subscriptions currently match (over DDS: discovered on the domain).
    pub fn subscription_count(&self) -> usize {
        let inner = &self.inner;
        match &inner.backend {
            Backend::InProcess(_) => inner
                .node
                .core
                .bus()
                .map_or(0, |bus| bus.subscribers(&inner.topic, &inner.qos).len()),
            Backend::Dds(_) => inner
                .node
                .dds
                .as_ref()
                .map_or(0, |d| d.readers_of(&dds::topic_dds_name(&inner.topic))),
        }
    }

    /// Waits until at least `count` subscriptions match, so that nothing published next is
    /// lost to discovery (volatile durability drops what nobody reads yet). In-process it
    /// only checks. [`Error::Timeout`] if they do not appear within `timeout`.
    ///
    /// Over DDS, discovery of a reader precedes RustDDS's matching of it to this writer by a
    /// few milliseconds; the wait covers that too. For state that late subscribers must see
    /// whatever the timing, use transient-local durability as well.
    pub fn wait_for_subscriptions(&self, count: usize, timeout: Duration) -> Result<()> {
        let what = || format!("{count} subscription(s) on {}", self.inner.topic);
        if self.inner.node.core.bus().is_some() {
            return if self.subscription_count() >= count {
                Ok(())
            } else {
                Err(Error::Timeout {
                    what: what(),
                    waited: Duration::ZERO,
                })
            };
        }
        dds::wait_until(what, timeout, || self.subscription_count() >= count)?;
        dds::settle_match();
        Ok(())
    }
}
