//! `foxglove_msgs`: Foxglove's 3D scene (entities made of primitives) as ROS 2 messages, so
//! that recordings Foxglove draws can carry it in CDR like the other topics.

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::{Duration, Time};
use super::geometry_msgs::{Point, Pose, Vector3};
use crate::impl_message;

/// `foxglove_msgs/msg/Color`: an RGBA colour, each component from 0 to 1.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Color {
    /// Red.
    pub r: f64,
    /// Green.
    pub g: f64,
    /// Blue.
    pub b: f64,
    /// Opacity.
    pub a: f64,
}

impl Color {
    /// An opaque colour.
    pub const fn rgb(r: f64, g: f64, b: f64) -> Color {
        Color { r, g, b, a: 1.0 }
    }
}

/// `foxglove_msgs/msg/CubePrimitive` and `foxglove_msgs/msg/SpherePrimitive`, which have the
/// same fields: a box or an ellipsoid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ShapePrimitive {
    /// Centre and orientation.
    pub pose: Pose,
    /// Extent (diameter, for a sphere) along each axis.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

/// `foxglove_msgs/msg/LinePrimitive`: points joined by lines.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LinePrimitive {
    /// [`LinePrimitive::LINE_STRIP`], [`LinePrimitive::LINE_LOOP`] or
    /// [`LinePrimitive::LINE_LIST`].
    #[serde(rename = "type")]
    pub kind: u8,
    /// Origin of the points.
    pub pose: Pose,
    /// Line width.
    pub thickness: f64,
    /// Whether the width is in screen pixels rather than metres.
    pub scale_invariant: bool,
    /// The points.
    pub points: Vec<Point>,
    /// The colour of the whole line (when `colors` is empty).
    pub color: Color,
    /// Per-point colours, or none.
    pub colors: Vec<Color>,
    /// Indices into `points`, or none (all in order).
    pub indices: Vec<u32>,
}

impl LinePrimitive {
    /// Segments 0-1, 1-2, ...
    pub const LINE_STRIP: u8 = 0;
    /// A closed polygon: a strip and n-0.
    pub const LINE_LOOP: u8 = 1;
    /// Separate segments 0-1, 2-3, ...
    pub const LINE_LIST: u8 = 2;
}

/// A primitive that these types do not carry (arrows, cylinders, triangle lists, texts,
/// models): its sequences in [`SceneEntity`] are always empty, and a message with one of
/// them does not decode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Unsupported {}

/// `foxglove_msgs/msg/KeyValuePair`: one metadata entry.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValuePair {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `foxglove_msgs/msg/SceneEntity`: one visual element, made of primitives that share its
/// frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SceneEntity {
    /// Time of the entity.
    pub timestamp: Time,
    /// Frame of the primitives.
    pub frame_id: String,
    /// Identifier: an entity replaces any earlier one with the same id on its topic.
    pub id: String,
    /// How long it is shown after `timestamp`; zero until replaced.
    pub lifetime: Duration,
    /// Whether it follows `frame_id` as that frame moves.
    pub frame_locked: bool,
    /// Metadata.
    pub metadata: Vec<KeyValuePair>,
    /// Arrows (none).
    pub arrows: Vec<Unsupported>,
    /// Cubes.
    pub cubes: Vec<ShapePrimitive>,
    /// Spheres.
    pub spheres: Vec<ShapePrimitive>,
    /// Cylinders (none).
    pub cylinders: Vec<Unsupported>,
    /// Lines.
    pub lines: Vec<LinePrimitive>,
    /// Triangle lists (none).
    pub triangles: Vec<Unsupported>,
    /// Texts (none).
    pub texts: Vec<Unsupported>,
    /// Models (none).
    pub models: Vec<Unsupported>,
}

/// `foxglove_msgs/msg/SceneEntityDeletion`: removes earlier entities.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SceneEntityDeletion {
    /// Only entities earlier than this are removed.
    pub timestamp: Time,
    /// [`SceneEntityDeletion::MATCHING_ID`] or [`SceneEntityDeletion::ALL`].
    #[serde(rename = "type")]
    pub kind: u8,
    /// The id to remove, for [`SceneEntityDeletion::MATCHING_ID`].
    pub id: String,
}

impl SceneEntityDeletion {
    /// Removes the entity with the given id.
    pub const MATCHING_ID: u8 = 0;
    /// Removes all entities.
    pub const ALL: u8 = 1;
}

/// `foxglove_msgs/msg/SceneUpdate`: entities to remove, then entities to add or replace.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SceneUpdate {
    /// Deletions.
    pub deletions: Vec<SceneEntityDeletion>,
    /// Entities added or replaced.
    pub entities: Vec<SceneEntity>,
}

impl_message!(SceneUpdate => "foxglove_msgs/msg/SceneUpdate");

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cdr;

    #[test]
    fn a_scene_round_trips_and_a_foreign_primitive_does_not_decode() {
        let update = SceneUpdate {
            deletions: Vec::new(),
            entities: vec![SceneEntity {
                id: "moving".into(),
                spheres: vec![ShapePrimitive {
                    color: Color::rgb(1.0, 0.0, 0.0),
                    ..ShapePrimitive::default()
                }],
                ..SceneEntity::default()
            }],
        };
        let mut bytes = cdr::encode(&update).unwrap();
        assert_eq!(cdr::decode::<SceneUpdate>(&bytes).unwrap(), update);
        // After the encapsulation header (4), the deletion and entity counts (4 + 4), the
        // entity's stamp (8), frame id (4 + 1, padded to 8), id (4 + 7, padded to 12),
        // lifetime (8), frame_locked (1, padded to 4) and metadata count (4) comes its arrow
        // count: one arrow is more than these types carry.
        let arrows = 4 + 4 + 4 + 8 + 8 + 12 + 8 + 4 + 4;
        assert_eq!(bytes[arrows..arrows + 8], [0, 0, 0, 0, 0, 0, 0, 0]);
        assert_eq!(bytes[arrows + 8..arrows + 12], [1, 0, 0, 0], "one sphere");
        bytes[arrows] = 1;
        let e = cdr::decode::<SceneUpdate>(&bytes).unwrap_err();
        assert!(e.to_string().contains("SceneUpdate"), "{e}");
    }
}
