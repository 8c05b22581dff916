//! JSON Schemas of the recorded messages: Foxglove's `foxglove.PoseInFrame`,
//! `foxglove.FrameTransform`, `foxglove.LaserScan` and `foxglove.SceneUpdate` (so Foxglove
//! displays them), and this crate's own `sim.Twist`, `sim.Detections` and `sim.Event`.

use serde_json::{Value, json};

fn time() -> Value {
    json!({"type": "object", "properties": {
        "sec": {"type": "integer", "minimum": 0},
        "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}})
}

fn vector3() -> Value {
    json!({"type": "object", "properties": {
        "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}}})
}

fn quaternion() -> Value {
    json!({"type": "object", "properties": {
        "x": {"type": "number"}, "y": {"type": "number"},
        "z": {"type": "number"}, "w": {"type": "number"}}})
}

fn pose() -> Value {
    json!({"type": "object", "properties": {"position": vector3(), "orientation": quaternion()}})
}

fn color() -> Value {
    json!({"type": "object", "properties": {
        "r": {"type": "number"}, "g": {"type": "number"},
        "b": {"type": "number"}, "a": {"type": "number"}}})
}

/// `foxglove.PoseInFrame`.
pub fn pose_in_frame() -> Value {
    json!({"title": "foxglove.PoseInFrame", "type": "object", "properties": {
        "timestamp": time(), "frame_id": {"type": "string"}, "pose": pose()}})
}

/// `foxglove.FrameTransform`.
pub fn frame_transform() -> Value {
    json!({"title": "foxglove.FrameTransform", "type": "object", "properties": {
        "timestamp": time(),
        "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"},
        "translation": vector3(),
        "rotation": quaternion()}})
}

/// `foxglove.LaserScan`; a beam without a valid return is `null`. Beyond Foxglove's
/// fields, `angle_increment`, `range_min`, `range_max` and `dropped` (the indices of the
/// `null` beams that were dropouts rather than no-returns) let the scan be read back exactly.
pub fn laser_scan() -> Value {
    json!({"title": "foxglove.LaserScan", "type": "object", "properties": {
        "timestamp": time(), "frame_id": {"type": "string"}, "pose": pose(),
        "start_angle": {"type": "number"}, "end_angle": {"type": "number"},
        "ranges": {"type": "array", "items": {"type": ["number", "null"]}},
        "intensities": {"type": "array", "items": {"type": "number"}},
        "angle_increment": {"type": "number"},
        "range_min": {"type": "number"},
        "range_max": {"type": "number"},
        "dropped": {"type": "array", "items": {"type": "integer", "minimum": 0}}}})
}

/// `foxglove.SceneUpdate` with the primitives this crate uses (cubes, spheres, lines).
pub fn scene_update() -> Value {
    let primitive = |extra: Value| {
        let mut p = json!({"pose": pose(), "color": color()});
        p.as_object_mut()
            .expect("an object")
            .extend(extra.as_object().expect("an object").clone());
        json!({"type": "object", "properties": p})
    };
    let entity = json!({"type": "object", "properties": {
        "timestamp": time(), "frame_id": {"type": "string"}, "id": {"type": "string"},
        "lifetime": {"type": "object", "properties": {
            "sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
        "frame_locked": {"type": "boolean"},
        "metadata": {"type": "array", "items": {"type": "object", "properties": {
            "key": {"type": "string"}, "value": {"type": "string"}}}},
        "cubes": {"type": "array", "items": primitive(json!({"size": vector3()}))},
        "spheres": {"type": "array", "items": primitive(json!({"size": vector3()}))},
        "lines": {"type": "array", "items": primitive(json!({
            "type": {"type": "integer", "enum": [0, 1, 2]},
            "thickness": {"type": "number"},
            "scale_invariant": {"type": "boolean"},
            "points": {"type": "array", "items": vector3()},
            "colors": {"type": "array", "items": color()},
            "indices": {"type": "array", "items": {"type": "integer"}}}))}}});
    json!({"title": "foxglove.SceneUpdate", "type": "object", "properties": {
        "deletions": {"type": "array", "items": {"type": "object", "properties": {
            "timestamp": time(), "type": {"type": "integer"}, "id": {"type": "string"}}}},
        "entities": {"type": "array", "items": entity}}})
}

/// `sim.Twist`: a velocity command.
pub fn twist() -> Value {
    json!({"title": "sim.Twist", "type": "object", "properties": {
        "timestamp": time(), "v": {"type": "number"}, "omega": {"type": "number"}}})
}

/// `sim.Detections`: one camera frame's detections.
pub fn detections() -> Value {
    json!({"title": "sim.Detections", "type": "object", "properties": {
        "timestamp": time(), "valid": {"type": "boolean"},
        "items": {"type": "array", "items": {"type": "object", "properties": {
            "label": {"type": "string"}, "bearing": {"type": "number"},
            "distance": {"type": "number"}}}}}})
}

/// `sim.Event`: an arbitrary event (behavior-tree status change, topic traffic, ...).
pub fn event() -> Value {
    json!({"title": "sim.Event", "type": "object", "properties": {
        "timestamp": time(), "data": {}}})
}
