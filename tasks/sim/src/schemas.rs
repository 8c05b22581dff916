//! The schemas of the recorded channels. All but the event streams are ROS 2 messages in
//! CDR (schema encoding `ros2msg`): each schema is the message's `.msg` definition with its
//! dependencies appended, each after a line of 80 `=` and a `MSG: package/Type` line, as
//! rosbag2 writes them and the official readers parse them (Foxglove's scene is its
//! `foxglove_msgs` package). The event streams are JSON (schema encoding `jsonschema`):
//! this crate's `sim.Event`.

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

const DURATION: (&str, &str) = ("builtin_interfaces/Duration", "int32 sec\nuint32 nanosec\n");
const COLOR: (&str, &str) = (
    "foxglove_msgs/Color",
    "float64 r\nfloat64 g\nfloat64 b\nfloat64 a\n",
);
const KEY_VALUE_PAIR: (&str, &str) = ("foxglove_msgs/KeyValuePair", "string key\nstring value\n");
const SCENE_ENTITY_DELETION: (&str, &str) = (
    "foxglove_msgs/SceneEntityDeletion",
    "builtin_interfaces/Time timestamp\nuint8 MATCHING_ID=0\nuint8 ALL=1\nuint8 type\nstring id\n",
);
const SCENE_ENTITY: (&str, &str) = (
    "foxglove_msgs/SceneEntity",
    "builtin_interfaces/Time timestamp\nstring frame_id\nstring id\n\
     builtin_interfaces/Duration lifetime\nbool frame_locked\n\
     foxglove_msgs/KeyValuePair[] metadata\nfoxglove_msgs/ArrowPrimitive[] arrows\n\
     foxglove_msgs/CubePrimitive[] cubes\nfoxglove_msgs/SpherePrimitive[] spheres\n\
     foxglove_msgs/CylinderPrimitive[] cylinders\nfoxglove_msgs/LinePrimitive[] lines\n\
     foxglove_msgs/TriangleListPrimitive[] triangles\nfoxglove_msgs/TextPrimitive[] texts\n\
     foxglove_msgs/ModelPrimitive[] models\n",
);
const ARROW_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/ArrowPrimitive",
    "geometry_msgs/Pose pose\nfloat64 shaft_length\nfloat64 shaft_diameter\n\
     float64 head_length\nfloat64 head_diameter\nfoxglove_msgs/Color color\n",
);
const CUBE_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/CubePrimitive",
    "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 size\nfoxglove_msgs/Color color\n",
);
const SPHERE_PRIMITIVE: (&str, &str) = ("foxglove_msgs/SpherePrimitive", CUBE_PRIMITIVE.1);
const CYLINDER_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/CylinderPrimitive",
    "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 size\nfloat64 bottom_scale\n\
     float64 top_scale\nfoxglove_msgs/Color color\n",
);
const LINE_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/LinePrimitive",
    "uint8 LINE_STRIP=0\nuint8 LINE_LOOP=1\nuint8 LINE_LIST=2\nuint8 type\n\
     geometry_msgs/Pose pose\nfloat64 thickness\nbool scale_invariant\n\
     geometry_msgs/Point[] points\nfoxglove_msgs/Color color\nfoxglove_msgs/Color[] colors\n\
     uint32[] indices\n",
);
const TRIANGLE_LIST_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/TriangleListPrimitive",
    "geometry_msgs/Pose pose\ngeometry_msgs/Point[] points\nfoxglove_msgs/Color color\n\
     foxglove_msgs/Color[] colors\nuint32[] indices\n",
);
const TEXT_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/TextPrimitive",
    "geometry_msgs/Pose pose\nbool billboard\nfloat64 font_size\nbool scale_invariant\n\
     foxglove_msgs/Color color\nstring text\n",
);
const MODEL_PRIMITIVE: (&str, &str) = (
    "foxglove_msgs/ModelPrimitive",
    "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nfoxglove_msgs/Color color\n\
     bool override_color\nstring url\nstring media_type\nuint8[] data\n",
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

/// `foxglove_msgs/msg/SceneUpdate`, Foxglove's 3D scene.
pub fn scene_update() -> String {
    concatenated(
        "foxglove_msgs/SceneEntityDeletion[] deletions\nfoxglove_msgs/SceneEntity[] entities\n",
        &[
            SCENE_ENTITY_DELETION,
            TIME,
            SCENE_ENTITY,
            DURATION,
            KEY_VALUE_PAIR,
            ARROW_PRIMITIVE,
            CUBE_PRIMITIVE,
            SPHERE_PRIMITIVE,
            CYLINDER_PRIMITIVE,
            LINE_PRIMITIVE,
            TRIANGLE_LIST_PRIMITIVE,
            TEXT_PRIMITIVE,
            MODEL_PRIMITIVE,
            POSE,
            POINT,
            QUATERNION,
            VECTOR3,
            COLOR,
        ],
    )
}

fn time() -> Value {
    json!({"type": "object", "properties": {
        "sec": {"type": "integer", "minimum": 0},
        "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}})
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
