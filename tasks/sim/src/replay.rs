//! This crate's own MCAP reader: loads a recording's messages (topic, schema, time, JSON)
//! and decodes the simulator's own channels back into its types with the typed structs of
//! [`crate::messages`]; a message that does not decode is an error naming its topic, index
//! and log time, never a default value.

use std::path::Path;

use serde::Deserialize;
use serde_json::Value;

use crate::error::SimError;
use crate::messages::{DetectionsMsg, EventMsg, LaserScanMsg, PoseInFrame, TwistMsg};
use crate::record;
use crate::types::{Detections, LaserScan, Pose2, Twist};

/// One recorded message.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedMessage {
    /// Its topic.
    pub topic: String,
    /// Its schema's name (for example `foxglove.LaserScan`).
    pub schema: String,
    /// Log time, nanoseconds of simulation time.
    pub log_time: u64,
    /// Its position in the file (0-based, all topics counted).
    pub index: usize,
    /// The decoded JSON.
    pub data: Value,
}

impl RecordedMessage {
    /// Decodes the message as `T`, or says which message did not decode.
    pub fn decode<'a, T: Deserialize<'a>>(&'a self) -> Result<T, SimError> {
        T::deserialize(&self.data).map_err(|source| self.error(source))
    }

    fn error(&self, source: serde_json::Error) -> SimError {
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
    /// Reads a recording from bytes; a message that is not JSON is an error naming it.
    pub fn from_bytes(bytes: &[u8]) -> Result<Recording, SimError> {
        let mut messages = Vec::new();
        for (index, m) in mcap::MessageStream::new(bytes)?.enumerate() {
            let m = m?;
            let mut message = RecordedMessage {
                topic: m.channel.topic.clone(),
                schema: m
                    .channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
                log_time: m.log_time,
                index,
                data: Value::Null,
            };
            message.data = serde_json::from_slice(&m.data).map_err(|e| message.error(e))?;
            messages.push(message);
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

    /// Decodes every message of `topic` as `T` and maps it with `f`.
    fn decode_all<'a, T: Deserialize<'a>, R>(
        &'a self,
        topic: &'a str,
        f: impl Fn(T) -> R,
    ) -> Result<Vec<R>, SimError> {
        self.topic(topic).map(|m| m.decode().map(&f)).collect()
    }

    /// The poses of a `foxglove.PoseInFrame` topic, with their stamps.
    pub fn poses(&self, topic: &str) -> Result<Vec<(f64, Pose2)>, SimError> {
        self.decode_all(topic, |p: PoseInFrame<'_>| {
            (p.timestamp.seconds(), p.pose.to_pose2())
        })
    }

    /// The laser scans, rebuilt as recorded (see [`LaserScanMsg::to_scan`]).
    pub fn scans(&self) -> Result<Vec<LaserScan>, SimError> {
        self.decode_all(record::SCAN, |s: LaserScanMsg<'_>| s.to_scan())
    }

    /// The velocity commands with their times.
    pub fn commands(&self) -> Result<Vec<(f64, Twist)>, SimError> {
        self.decode_all(record::CMD_VEL, |c: TwistMsg| {
            (c.timestamp.seconds(), Twist::new(c.v, c.omega))
        })
    }

    /// The camera frames.
    pub fn detections(&self) -> Result<Vec<Detections>, SimError> {
        self.decode_all(record::DETECTIONS, |d: DetectionsMsg<'_>| Detections {
            stamp: d.timestamp.seconds(),
            valid: d.valid,
            items: d.items.into_owned(),
        })
    }

    /// The events of stream `/events/<stream>`: time and data.
    pub fn events(&self, stream: &str) -> Result<Vec<(f64, Value)>, SimError> {
        let topic = format!("{}{stream}", record::EVENTS_PREFIX);
        self.decode_all(&topic, |e: EventMsg<'_>| {
            (e.timestamp.seconds(), e.data.into_owned())
        })
    }
}
