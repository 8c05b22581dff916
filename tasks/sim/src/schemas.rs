//! The schemas of the recorded channels. The high-rate channels are ROS 2 messages in CDR
//! (schema encoding `ros2msg`): each schema is the message's `.msg` definition with its
//! dependencies appended, each after a line of 80 `=` and a `MSG: package/Type` line, as
//! rosbag2 writes them and the official readers parse them. The map, the moving scene and
//! the event streams are JSON (schema encoding `jsonschema`): Foxglove's
//! `foxglove.SceneUpdate` and this crate's `sim.Event`.

use serde_json::{Value, json};

/// The line between a definition and each of its dependencies.
const SEPARATOR: &str =
    "================================================================================";

const TIME: (&str, &str) = ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
const HEADER: (&str, &str) = (
    "std_msgs/Header",
    "builtin_interfaces/Time stamp\nstring frame_id\n",
);
const POINT: (&str, &str) = ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n");
const VECTOR3: (&str, &str) = ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n");
const QUATERNION: (&str, &str) = (
    "geometry_msgs/Quaternion",
    "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
);
const POSE: (&str, &str) = (
    "geometry_msgs/Pose",
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
);
const TRANSFORM: (&str, &str) = (
    "geometry_msgs/Transform",
    "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
);
const TRANSFORM_STAMPED: (&str, &str) = (
    "geometry_msgs/TransformStamped",
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
);
const TWIST: (&str, &str) = (
    "geometry_msgs/Twist",
    "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n",
);
const DETECTION: (&str, &str) = (
    "robot_msgs/Detection",
    "string label\nfloat64 bearing\nfloat64 range\ngeometry_msgs/Point position\n",
);

/// A definition followed by its dependencies in the concatenated `ros2msg` form.
fn concatenated(definition: &str, dependencies: &[(&str, &str)]) -> String {
    let mut text = definition.to_owned();
    for (name, dependency) in dependencies {
        text.push_str(&format!("{SEPARATOR}\nMSG: {name}\n{dependency}"));
    }
    text
}

/// `geometry_msgs/msg/PoseStamped`.
pub fn pose_stamped() -> String {
    concatenated(
        "std_msgs/Header header\ngeometry_msgs/Pose pose\n",
        &[HEADER, TIME, POSE, POINT, QUATERNION],
    )
}

/// `tf2_msgs/msg/TFMessage`.
pub fn tf_message() -> String {
    concatenated(
        "geometry_msgs/TransformStamped[] transforms\n",
        &[
            TRANSFORM_STAMPED,
            HEADER,
            TIME,
            TRANSFORM,
            VECTOR3,
            QUATERNION,
        ],
    )
}

/// `sensor_msgs/msg/LaserScan`.
pub fn laser_scan() -> String {
    concatenated(
        "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\n\
         float32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\n\
         float32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
        &[HEADER, TIME],
    )
}

/// `geometry_msgs/msg/TwistStamped`.
pub fn twist_stamped() -> String {
    concatenated(
        "std_msgs/Header header\ngeometry_msgs/Twist twist\n",
        &[HEADER, TIME, TWIST, VECTOR3],
    )
}

/// `robot_msgs/msg/DetectionArray` (this project's own package, see
/// [`topic_service::msg::robot_msgs`]).
pub fn detection_array() -> String {
    concatenated(
        "std_msgs/Header header\nbool valid\nrobot_msgs/Detection[] detections\n",
        &[HEADER, TIME, DETECTION, POINT],
    )
}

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

/// `sim.Event`: an arbitrary event (behavior-tree status change, topic traffic, ...).
pub fn event() -> Value {
    json!({"title": "sim.Event", "type": "object", "properties": {
        "timestamp": time(), "data": {}}})
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_definition_lists_each_dependency_after_a_separator() {
        let text = pose_stamped();
        let parts: Vec<&str> = text.split(&format!("{SEPARATOR}\n")).collect();
        assert_eq!(
            parts[0],
            "std_msgs/Header header\ngeometry_msgs/Pose pose\n"
        );
        let names: Vec<&str> = parts[1..]
            .iter()
            .map(|p| p.lines().next().unwrap())
            .collect();
        assert_eq!(
            names,
            [
                "MSG: std_msgs/Header",
                "MSG: builtin_interfaces/Time",
                "MSG: geometry_msgs/Pose",
                "MSG: geometry_msgs/Point",
                "MSG: geometry_msgs/Quaternion"
            ]
        );
        assert!(laser_scan().contains("float32[] ranges\nfloat32[] intensities\n"));
    }
}
