//! The typed JSON messages of a recording (the map and moving scene as
//! `foxglove.SceneUpdate`, the event streams as `sim.Event`, see [`crate::schemas`]): the
//! recorder serializes them borrowing the simulator's data (no intermediate JSON tree), and
//! the reader deserializes the events with the same struct. The other channels are ROS 2
//! messages in CDR, [`topic_service::msg`]'s types made by [`crate::bridge::convert`].

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::bridge::convert;
use crate::types::Pose2;

/// Nanoseconds of a simulation time.
pub fn nanos(t: f64) -> u64 {
    (t * 1e9).round() as u64
}

/// `foxglove.Time`: a time as seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: u64,
    /// Nanoseconds past `sec`.
    pub nsec: u64,
}

impl Time {
    /// The time `t` seconds, rounded to the nanosecond.
    pub fn from_seconds(t: f64) -> Time {
        let ns = nanos(t);
        Time {
            sec: ns / 1_000_000_000,
            nsec: ns % 1_000_000_000,
        }
    }

    /// The time in seconds (the nearest `f64` to the nanosecond count).
    pub fn seconds(&self) -> f64 {
        (self.sec as u128 * 1_000_000_000 + self.nsec as u128) as f64 / 1e9
    }
}

/// `foxglove.Vector3`, `foxglove.Quaternion` and `foxglove.Pose` have the fields of ROS's
/// `geometry_msgs` types (`x`, `y`, `z`; `x`, `y`, `z`, `w`; `position`, `orientation`), so
/// the bridge's types serve.
pub use topic_service::msg::geometry_msgs::{Pose, Quaternion, Vector3};

/// `sim.Event`: an event of an arbitrary stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EventMsg<'a> {
    /// Time of the event.
    pub timestamp: Time,
    /// The event's data.
    pub data: Cow<'a, Value>,
}

/// `foxglove.Color`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Color {
    /// Red, 0 to 1.
    pub r: f64,
    /// Green, 0 to 1.
    pub g: f64,
    /// Blue, 0 to 1.
    pub b: f64,
    /// Opacity, 0 to 1.
    pub a: f64,
}

impl Color {
    /// An opaque colour.
    pub const fn rgb(r: f64, g: f64, b: f64) -> Color {
        Color { r, g, b, a: 1.0 }
    }
}

/// `foxglove.CubePrimitive` and `foxglove.SpherePrimitive` (same fields).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShapePrimitive {
    /// Centre and orientation.
    pub pose: Pose,
    /// Extent along each axis.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

impl ShapePrimitive {
    /// A sphere of `radius` at `(x, y)`.
    pub fn sphere(x: f64, y: f64, radius: f64, color: Color) -> ShapePrimitive {
        let d = 2.0 * radius;
        ShapePrimitive {
            pose: convert::pose(&Pose2::new(x, y, 0.0)),
            size: Vector3 { x: d, y: d, z: d },
            color,
        }
    }
}

/// `foxglove.LinePrimitive` (one colour for the whole line).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinePrimitive {
    /// 0 strip, 1 loop, 2 list.
    #[serde(rename = "type")]
    pub kind: u8,
    /// Origin of the points.
    pub pose: Pose,
    /// Line width, metres.
    pub thickness: f64,
    /// Whether the width is in pixels.
    pub scale_invariant: bool,
    /// The points.
    pub points: Vec<Vector3>,
    /// The colour.
    pub color: Color,
    /// Per-point colours (none).
    pub colors: [Color; 0],
    /// Indices into the points (none: all in order).
    pub indices: [u32; 0],
}

/// `foxglove.Duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i64,
    /// Nanoseconds past `sec`.
    pub nsec: u32,
}

/// `foxglove.SceneEntity` with the primitives this crate draws.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneEntity<'a> {
    /// Time of the entity.
    pub timestamp: Time,
    /// Frame of the entity (`map`).
    pub frame_id: &'a str,
    /// Identifier (a later entity with the same id replaces it).
    pub id: &'a str,
    /// How long it is shown (zero: until replaced).
    pub lifetime: Duration,
    /// Whether it moves with its frame.
    pub frame_locked: bool,
    /// Key-value metadata (none).
    pub metadata: [(); 0],
    /// Cubes.
    pub cubes: &'a [ShapePrimitive],
    /// Spheres.
    pub spheres: &'a [ShapePrimitive],
    /// Lines.
    pub lines: &'a [LinePrimitive],
}

impl<'a> SceneEntity<'a> {
    /// An entity in frame `map`, shown until replaced.
    pub fn in_map(t: f64, id: &'a str) -> SceneEntity<'a> {
        SceneEntity {
            timestamp: Time::from_seconds(t),
            frame_id: "map",
            id,
            lifetime: Duration { sec: 0, nsec: 0 },
            frame_locked: false,
            metadata: [],
            cubes: &[],
            spheres: &[],
            lines: &[],
        }
    }
}

/// `foxglove.SceneUpdate` (entities only, no deletions).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneUpdate<'a> {
    /// Deletions (none).
    pub deletions: [(); 0],
    /// Entities added or replaced.
    pub entities: &'a [SceneEntity<'a>],
}
