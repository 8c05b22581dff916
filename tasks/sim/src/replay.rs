//! This crate's own MCAP reader: loads a recording's messages (topic, schema, time, JSON)
//! and decodes the simulator's own channels back into its types.

use std::path::Path;

use serde_json::Value;

use crate::error::SimError;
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
    /// The decoded JSON.
    pub data: Value,
}

/// A whole recording, messages in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Recording {
    /// The messages.
    pub messages: Vec<RecordedMessage>,
}

fn time_of(v: &Value) -> f64 {
    let sec = v["sec"].as_u64().unwrap_or(0);
    let nsec = v["nsec"].as_u64().unwrap_or(0);
    sec as f64 + nsec as f64 * 1e-9
}

fn pose_of(v: &Value) -> Pose2 {
    let p = &v["position"];
    let q = &v["orientation"];
    let heading = 2.0
        * q["z"]
            .as_f64()
            .unwrap_or(0.0)
            .atan2(q["w"].as_f64().unwrap_or(1.0));
    Pose2::new(
        p["x"].as_f64().unwrap_or(0.0),
        p["y"].as_f64().unwrap_or(0.0),
        heading,
    )
}

impl Recording {
    /// Reads a recording from bytes.
    pub fn from_bytes(bytes: &[u8]) -> Result<Recording, SimError> {
        let mut messages = Vec::new();
        for m in mcap::MessageStream::new(bytes)? {
            let m = m?;
            messages.push(RecordedMessage {
                topic: m.channel.topic.clone(),
                schema: m
                    .channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
                log_time: m.log_time,
                data: serde_json::from_slice(&m.data)?,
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

    /// The poses of a `foxglove.PoseInFrame` topic, with their stamps.
    pub fn poses(&self, topic: &str) -> Vec<(f64, Pose2)> {
        self.topic(topic)
            .map(|m| (time_of(&m.data["timestamp"]), pose_of(&m.data["pose"])))
            .collect()
    }

    /// The laser scans (beams recorded as `null` come back as NaN).
    pub fn scans(&self) -> Vec<LaserScan> {
        self.topic(record::SCAN)
            .map(|m| {
                let d = &m.data;
                let ranges: Vec<f64> = d["ranges"]
                    .as_array()
                    .map(|a| a.iter().map(|r| r.as_f64().unwrap_or(f64::NAN)).collect())
                    .unwrap_or_default();
                let start = d["start_angle"].as_f64().unwrap_or(0.0);
                let end = d["end_angle"].as_f64().unwrap_or(0.0);
                let increment = if ranges.len() > 1 {
                    (end - start) / (ranges.len() - 1) as f64
                } else {
                    0.0
                };
                LaserScan {
                    stamp: time_of(&d["timestamp"]),
                    angle_min: start,
                    angle_increment: increment,
                    range_min: 0.0,
                    range_max: f64::INFINITY,
                    ranges,
                }
            })
            .collect()
    }

    /// The velocity commands with their times.
    pub fn commands(&self) -> Vec<(f64, Twist)> {
        self.topic(record::CMD_VEL)
            .map(|m| {
                let d = &m.data;
                (
                    time_of(&d["timestamp"]),
                    Twist::new(
                        d["v"].as_f64().unwrap_or(0.0),
                        d["omega"].as_f64().unwrap_or(0.0),
                    ),
                )
            })
            .collect()
    }

    /// The camera frames.
    pub fn detections(&self) -> Result<Vec<Detections>, SimError> {
        self.topic(record::DETECTIONS)
            .map(|m| {
                Ok(Detections {
                    stamp: time_of(&m.data["timestamp"]),
                    valid: m.data["valid"].as_bool().unwrap_or(false),
                    items: serde_json::from_value(m.data["items"].clone())?,
                })
            })
            .collect()
    }

    /// The events of stream `/events/<stream>`: time and data.
    pub fn events(&self, stream: &str) -> Vec<(f64, Value)> {
        let topic = format!("{}{stream}", record::EVENTS_PREFIX);
        self.messages
            .iter()
            .filter(|m| m.topic == topic)
            .map(|m| (time_of(&m.data["timestamp"]), m.data["data"].clone()))
            .collect()
    }
}
