//! This crate's own MCAP reader: loads a recording's messages (topic, schema, encoding,
//! time, bytes) and decodes the simulator's own channels back into its types: the ROS 2
//! channels from CDR into [`topic_service::msg`]'s types and through
//! [`crate::bridge::convert`], the event streams from JSON with [`crate::messages`]. A
//! message that does not decode (corrupt, foreign, or in another encoding) is an error
//! naming its topic, index and log time, never a default value.

use std::path::Path;

use serde::Deserialize;
use serde_json::Value;
use topic_service::cdr;
use topic_service::msg::Message;
use topic_service::msg::geometry_msgs::{PoseStamped, TwistStamped};
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;

use crate::bridge::convert;
use crate::error::{DecodeError, SimError};
use crate::messages::EventMsg;
use crate::record;
use crate::types::{Detections, LaserScan, Pose2, Twist};

/// One recorded message, as stored.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedMessage {
    /// Its topic.
    pub topic: String,
    /// Its schema's name (for example `sensor_msgs/msg/LaserScan`).
    pub schema: String,
    /// Its channel's message encoding (`cdr` or `json`).
    pub encoding: String,
    /// Log time, nanoseconds of simulation time.
    pub log_time: u64,
    /// Its position in the file (0-based, all topics counted).
    pub index: usize,
    /// The encoded message.
    pub data: Vec<u8>,
}

impl RecordedMessage {
    /// Decodes a JSON message as `T`, or says which message did not decode.
    pub fn decode_json<'a, T: Deserialize<'a>>(&'a self) -> Result<T, SimError> {
        self.expect_encoding(record::JSON)?;
        serde_json::from_slice(&self.data).map_err(|e| self.error(e.into()))
    }

    /// Decodes a CDR message as `M`, or says which message did not decode.
    pub fn decode_cdr<M: Message>(&self) -> Result<M, SimError> {
        self.expect_encoding(record::CDR)?;
        cdr::decode(&self.data).map_err(|e| self.error(e.into()))
    }

    fn expect_encoding(&self, expected: &'static str) -> Result<(), SimError> {
        if self.encoding == expected {
            Ok(())
        } else {
            Err(self.error(DecodeError::Encoding {
                found: self.encoding.clone(),
                expected,
            }))
        }
    }

    fn error(&self, source: DecodeError) -> SimError {
        SimError::Decode {
            topic: self.topic.clone(),
            index: self.index,
            log_time: self.log_time,
            source,
        }
    }
}

/// A whole recording, messages in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Recording {
    /// The messages.
    pub messages: Vec<RecordedMessage>,
}

impl Recording {
    /// Reads a recording from bytes (the messages are decoded by the typed accessors).
    pub fn from_bytes(bytes: &[u8]) -> Result<Recording, SimError> {
        let mut messages = Vec::new();
        for (index, m) in mcap::MessageStream::new(bytes)?.enumerate() {
            let m = m?;
            messages.push(RecordedMessage {
                topic: m.channel.topic.clone(),
                schema: m
                    .channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
                encoding: m.channel.message_encoding.clone(),
                log_time: m.log_time,
                index,
                data: m.data.into_owned(),
            });
        }
        Ok(Recording { messages })
    }

    /// Reads a recording file.
    pub fn load(path: &Path) -> Result<Recording, SimError> {
        let bytes = std::fs::read(path).map_err(|source| SimError::Io {
            action: "read",
            path: path.to_owned(),
            source,
        })?;
        Recording::from_bytes(&bytes)
    }

    /// The messages of one topic.
    pub fn topic<'a>(&'a self, topic: &'a str) -> impl Iterator<Item = &'a RecordedMessage> + 'a {
        self.messages.iter().filter(move |m| m.topic == topic)
    }

    /// Decodes every CDR message of `topic` as `M` and maps it with `f`.
    fn decode_all<M: Message, R>(
        &self,
        topic: &str,
        f: impl Fn(M) -> R,
    ) -> Result<Vec<R>, SimError> {
        self.topic(topic).map(|m| m.decode_cdr().map(&f)).collect()
    }

    /// The poses of a `geometry_msgs/msg/PoseStamped` topic ([`record::GROUND_TRUTH`],
    /// [`record::POSE`], [`record::ODOM`]), with their stamps.
    pub fn poses(&self, topic: &str) -> Result<Vec<(f64, Pose2)>, SimError> {
        self.decode_all(topic, |p: PoseStamped| {
            (convert::seconds(&p.header.stamp), convert::planar(&p.pose))
        })
    }

    /// The laser scans, rebuilt as recorded (see [`convert::scan`]).
    pub fn scans(&self) -> Result<Vec<LaserScan>, SimError> {
        self.decode_all(record::SCAN, |s: LaserScanMsg| convert::scan(&s))
    }

    /// The velocity commands with their times.
    pub fn commands(&self) -> Result<Vec<(f64, Twist)>, SimError> {
        self.decode_all(record::CMD_VEL, |c: TwistStamped| {
            (
                convert::seconds(&c.header.stamp),
                convert::command(&c.twist),
            )
        })
    }

    /// The camera frames.
    pub fn detections(&self) -> Result<Vec<Detections>, SimError> {
        self.decode_all(record::DETECTIONS, |d: DetectionArray| {
            convert::detections_from(&d)
        })
    }

    /// The events of stream `/events/<stream>`: time and data.
    pub fn events(&self, stream: &str) -> Result<Vec<(f64, Value)>, SimError> {
        let topic = format!("{}{stream}", record::EVENTS_PREFIX);
        self.topic(&topic)
            .map(|m| {
                m.decode_json()
                    .map(|e: EventMsg<'_>| (e.timestamp.seconds(), e.data.into_owned()))
            })
            .collect()
    }
}
