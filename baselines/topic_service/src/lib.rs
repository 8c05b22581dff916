//! A ROS 2-style framework of nodes, topics, services, actions, timers and parameters, with
//! an in-process transport and a DDS transport that speaks real ROS 2 on the wire.
//!
//! The API follows rclcpp: an [`Executor`] creates [`Node`]s; a node creates typed
//! [`Publisher`]s and [`Subscription`]s with a [`Qos`], [`Service`]s (answering at once or
//! through a [`ServiceResponder`]) and [`Client`]s, [`action`] servers and clients shaped
//! like rclcpp_action, [`Timer`]s on node time, and typed parameters. Node time is simulated
//! by default: each node follows the `/clock` topic, as a ROS 2 node with `use_sim_time`
//! does. [`msg`] holds the standard messages supported (a subset of ROS 2's, listed there)
//! and the macros that define new messages, services and actions. [`TwistMux`] is ROS 2's
//! `twist_mux`, the velocity-command multiplexer, as a reusable node.
//!
//! Not supported: multi-threaded executors, callback groups, lifecycle nodes, remote
//! parameter services, QoS deadlines, lifespans and liveliness, content-filtered topics,
//! and `.msg` file parsing (types are Rust structs).
//!
//! ```
//! use std::cell::RefCell;
//! use std::rc::Rc;
//! use std::time::Duration;
//! use topic_service::msg::std_msgs::String as RosString;
//! use topic_service::{Executor, Qos, Transport};
//!
//! let executor = Executor::new(Transport::InProcess);
//! let talker = executor.create_node("talker").unwrap();
//! let listener = executor.create_node("listener").unwrap();
//! let heard = Rc::new(RefCell::new(Vec::new()));
//! let sink = Rc::clone(&heard);
//! let _subscription = listener
//!     .create_subscription("chatter", Qos::default(), move |m: &RosString| {
//!         sink.borrow_mut().push(m.data.clone())
//!     })
//!     .unwrap();
//! let publisher = talker.create_publisher::<RosString>("chatter", Qos::default()).unwrap();
//! publisher.publish(&RosString { data: "hello".into() }).unwrap();
//! executor.spin_until(|| !heard.borrow().is_empty(), Duration::from_secs(1)).unwrap();
//! assert_eq!(*heard.borrow(), ["hello"]);
//! ```
//!
//! Over DDS ([`Transport::Dds`]) the same code runs across threads and processes: each node
//! is its own RustDDS participant, bound to loopback unless [`Networks::Only`] says
//! otherwise; topics are `rt/<name>` with ROS 2 type names and CDR encoding. Parameters are
//! local to the node (no remote parameter services).
#![deny(missing_docs)]

pub use serde;

pub mod action;
pub mod cdr;
mod client;
mod clock;
mod dds;
mod error;
mod executor;
mod inproc;
pub mod msg;
mod names;
mod node;
mod parameter;
mod publisher;
mod qos;
mod service;
mod subscription;
mod tap;
mod timer;
mod transport;
mod twist_mux;

pub use action::{ActionClient, ActionServer, ActionType, ActionTypeNames, GoalStatusCode};
pub use client::{Client, ResponseFuture};
pub use error::{Error, Result};
pub use executor::{Executor, ShutdownHandle};
pub use msg::{Message, ServiceType};
pub use node::{Node, NodeOptions};
pub use parameter::{ParameterType, ParameterValue};
pub use publisher::Publisher;
pub use qos::{Durability, Qos, Reliability};
pub use service::{Service, ServiceResponder};
pub use subscription::Subscription;
pub use tap::{Tap, TapRecord};
pub use timer::Timer;
pub use transport::{DdsOptions, Networks, Transport};
pub use twist_mux::TwistMux;
