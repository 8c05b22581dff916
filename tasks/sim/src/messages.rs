//! The typed JSON messages of a recording, one struct per recorded schema (see
//! [`crate::schemas`]): the recorder serializes them borrowing the simulator's data (no
//! intermediate JSON tree), and the reader deserializes the same structs.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::types::{Detection, LaserScan, Pose2};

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

/// `foxglove.Vector3` and `foxglove.Quaternion` have the fields of ROS's
/// `geometry_msgs` types (`x`, `y`, `z` and `x`, `y`, `z`, `w`), so the bridge's types serve.
pub use topic_service::msg::geometry_msgs::{Quaternion, Vector3};

/// `foxglove.Pose`: a planar pose as a 3D position and a rotation about z.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position (z = 0).
    pub position: Vector3,
    /// Orientation (a rotation about z).
    pub orientation: Quaternion,
}

impl Pose {
    /// The 3D form of a planar pose.
    pub fn from_pose2(p: &Pose2) -> Pose {
        let h = p.heading / 2.0;
        Pose {
            position: Vector3 {
                x: p.position.x,
                y: p.position.y,
                z: 0.0,
            },
            orientation: Quaternion {
                x: 0.0,
                y: 0.0,
                z: h.sin(),
                w: h.cos(),
            },
        }
    }

    /// The pose at `(x, y)` with heading `heading`.
    pub fn planar(x: f64, y: f64, heading: f64) -> Pose {
        Pose::from_pose2(&Pose2::new(x, y, heading))
    }

    /// The planar pose (position x, y and the heading of the rotation about z).
    pub fn to_pose2(&self) -> Pose2 {
        let q = &self.orientation;
        Pose2::new(self.position.x, self.position.y, 2.0 * q.z.atan2(q.w))
    }
}

/// `foxglove.PoseInFrame`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PoseInFrame<'a> {
    /// Time of the pose.
    pub timestamp: Time,
    /// Frame of the pose.
    #[serde(borrow)]
    pub frame_id: Cow<'a, str>,
    /// The pose.
    pub pose: Pose,
}

/// `foxglove.FrameTransform`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTransform<'a> {
    /// Time of the transform.
    pub timestamp: Time,
    /// Parent frame.
    #[serde(borrow)]
    pub parent_frame_id: Cow<'a, str>,
    /// Child frame.
    #[serde(borrow)]
    pub child_frame_id: Cow<'a, str>,
    /// Translation of the child frame in the parent frame.
    pub translation: Vector3,
    /// Rotation of the child frame in the parent frame.
    pub rotation: Quaternion,
}

/// `foxglove.LaserScan` with this crate's extra fields, so a scan reads back exactly: a beam
/// without a valid range is `null` in `ranges` (as Foxglove expects), and `dropped` lists
/// the beams among them that were dropouts (NaN), the others being no-returns (+inf).
/// Ranges are 32-bit floats, like ROS's `sensor_msgs/LaserScan`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserScanMsg<'a> {
    /// Time of the scan.
    pub timestamp: Time,
    /// Frame of the scan (`base_link`).
    #[serde(borrow)]
    pub frame_id: Cow<'a, str>,
    /// Origin of the scan in its frame.
    pub pose: Pose,
    /// Angle of the first beam.
    pub start_angle: f64,
    /// Angle of the last beam.
    pub end_angle: f64,
    /// One range per beam: finite ranges as `f32`, the others `null` (read back as NaN
    /// before `dropped` is applied).
    #[serde(with = "f32_ranges")]
    pub ranges: Cow<'a, [f64]>,
    /// Intensities (none).
    pub intensities: Vec<f32>,
    /// Angle between consecutive beams (not in Foxglove's schema).
    pub angle_increment: f64,
    /// Shortest range reported (not in Foxglove's schema).
    pub range_min: f64,
    /// Longest range reported (not in Foxglove's schema).
    pub range_max: f64,
    /// Indices of the dropped beams, ascending (not in Foxglove's schema).
    pub dropped: Vec<u32>,
}

impl<'a> LaserScanMsg<'a> {
    /// The message of `scan`, borrowing its ranges.
    pub fn from_scan(scan: &'a LaserScan) -> LaserScanMsg<'a> {
        LaserScanMsg {
            timestamp: Time::from_seconds(scan.stamp),
            frame_id: Cow::Borrowed("base_link"),
            pose: Pose::planar(0.0, 0.0, 0.0),
            start_angle: scan.angle_min,
            end_angle: scan.angle(scan.ranges.len().saturating_sub(1)),
            ranges: Cow::Borrowed(&scan.ranges),
            intensities: Vec::new(),
            angle_increment: scan.angle_increment,
            range_min: scan.range_min,
            range_max: scan.range_max,
            dropped: (0..scan.ranges.len() as u32)
                .filter(|&i| scan.ranges[i as usize].is_nan())
                .collect(),
        }
    }

    /// The scan back: `null` beams are NaN when listed in `dropped`, +inf otherwise.
    /// Ranges come back as the `f32` they were recorded as, the stamp to the nanosecond.
    pub fn to_scan(&self) -> LaserScan {
        let mut ranges: Vec<f64> = self
            .ranges
            .iter()
            .map(|r| if r.is_nan() { f64::INFINITY } else { *r })
            .collect();
        for &i in &self.dropped {
            if let Some(r) = ranges.get_mut(i as usize) {
                *r = f64::NAN;
            }
        }
        LaserScan {
            stamp: self.timestamp.seconds(),
            angle_min: self.start_angle,
            angle_increment: self.angle_increment,
            range_min: self.range_min,
            range_max: self.range_max,
            ranges,
        }
    }
}

/// Ranges as a JSON array of `f32` numbers, `null` for non-finite ones.
mod f32_ranges {
    use std::borrow::Cow;

    use serde::ser::SerializeSeq;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(ranges: &[f64], s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(ranges.len()))?;
        for r in ranges.iter() {
            seq.serialize_element(&r.is_finite().then_some(*r as f32))?;
        }
        seq.end()
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Cow<'static, [f64]>, D::Error> {
        let ranges = Vec::<Option<f32>>::deserialize(d)?;
        Ok(Cow::Owned(
            ranges
                .into_iter()
                .map(|r| r.map_or(f64::NAN, f64::from))
                .collect(),
        ))
    }
}

/// `sim.Twist`: a velocity command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwistMsg {
    /// Time of the command.
    pub timestamp: Time,
    /// Forward speed, m/s.
    pub v: f64,
    /// Turn rate, rad/s.
    pub omega: f64,
}

/// `sim.Detections`: one camera frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DetectionsMsg<'a> {
    /// Time of the frame.
    pub timestamp: Time,
    /// Whether the camera produced a valid frame.
    pub valid: bool,
    /// The detections.
    pub items: Cow<'a, [Detection]>,
}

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
            pose: Pose::planar(x, y, 0.0),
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
