//! The episode recorder: writes an MCAP file that Foxglove displays. The high-rate channels
//! (true pose, `/tf`, pose estimate, odometry, laser, commands, detections) are ROS 2
//! messages in CDR, made by the bridge's conversions ([`crate::bridge::convert`]) and
//! described by their `.msg` definitions ([`crate::schemas`]); the map, the moving obstacles
//! and target (`foxglove.SceneUpdate`) and arbitrary event streams (`sim.Event`) are JSON,
//! from the typed structs of [`crate::messages`]. Every message is encoded into one reused
//! buffer. Times are simulation times, so the same episode gives the same bytes.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use serde::Serialize;
use serde_json::Value;
use topic_service::cdr;
use topic_service::msg::Message;
use topic_service::msg::geometry_msgs::{PoseStamped, TwistStamped};
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;
use topic_service::msg::tf2_msgs::TFMessage;

use crate::bridge::convert;
use crate::error::SimError;
use crate::interface::RobotInterface;
pub use crate::messages::nanos;
use crate::messages::{
    Color, EventMsg, LinePrimitive, Pose, SceneEntity, SceneUpdate, ShapePrimitive, Time, Vector3,
};
use crate::schemas;
use crate::sim::Sim;
use crate::types::{Pose2, Twist};

/// Topic of the pose estimate (`geometry_msgs/msg/PoseStamped`, frame `map`).
pub const POSE: &str = "/pose";
/// Topic of the true pose (`geometry_msgs/msg/PoseStamped`, frame `map`).
pub const GROUND_TRUTH: &str = "/ground_truth";
/// Topic of the odometry pose (`geometry_msgs/msg/PoseStamped`, frame `odom`).
pub const ODOM: &str = "/odom";
/// Topic of the `map -> base_link` transform (`tf2_msgs/msg/TFMessage`, true pose).
pub const TF: &str = "/tf";
/// Topic of the laser (`sensor_msgs/msg/LaserScan`, frame `base_link`).
pub const SCAN: &str = "/scan";
/// Topic of the velocity commands (`geometry_msgs/msg/TwistStamped`, frame `base_link`).
pub const CMD_VEL: &str = "/cmd_vel";
/// Topic of the camera detections (`robot_msgs/msg/DetectionArray`, frame `base_link`).
pub const DETECTIONS: &str = "/camera/detections";
/// Topic of the static map (`foxglove.SceneUpdate` in JSON, written once).
pub const MAP: &str = "/map";
/// Topic of the moving obstacles and target (`foxglove.SceneUpdate` in JSON).
pub const SCENE: &str = "/scene";
/// Prefix of the event streams (`sim.Event` in JSON).
pub const EVENTS_PREFIX: &str = "/events/";

/// The message encoding of the ROS 2 channels.
pub const CDR: &str = "cdr";
/// The message encoding of the JSON channels.
pub const JSON: &str = "json";

const WALL_COLOR: Color = Color::rgb(0.3, 0.3, 0.3);
const AREA_COLOR: Color = Color::rgb(0.2, 0.5, 0.9);
const OBJECT_COLOR: Color = Color::rgb(0.9, 0.6, 0.1);
const OBSTACLE_COLOR: Color = Color::rgb(0.8, 0.1, 0.1);
const TARGET_COLOR: Color = Color::rgb(0.1, 0.7, 0.2);

/// Writes one episode to MCAP. Call [`Recorder::record_step`] after every
/// [`Sim::step`] (it writes what the step sampled), [`Recorder::record_command`] for each
/// command, [`Recorder::event`] for other streams, then [`Recorder::finish`].
pub struct Recorder<W: Write + Seek> {
    writer: mcap::Writer<W>,
    /// Channel ids by topic.
    channels: BTreeMap<String, u16>,
    sequence: u32,
    map_written: bool,
    /// The encoded message being written, reused across messages.
    buffer: Vec<u8>,
    /// The moving scene's spheres, reused across scenes.
    spheres: Vec<ShapePrimitive>,
}

impl<W: Write + Seek> std::fmt::Debug for Recorder<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder")
            .field("channels", &self.channels)
            .field("messages", &self.sequence)
            .finish_non_exhaustive()
    }
}

impl Recorder<BufWriter<File>> {
    /// A recorder writing to a new file.
    pub fn create(path: &Path) -> Result<Self, SimError> {
        let file = File::create(path).map_err(|source| SimError::Io {
            action: "create",
            path: path.to_owned(),
            source,
        })?;
        Recorder::new(BufWriter::new(file))
    }
}

impl<W: Write + Seek> Recorder<W> {
    /// A recorder writing to `w`.
    pub fn new(w: W) -> Result<Self, SimError> {
        let writer = mcap::WriteOptions::new()
            .profile("")
            .library("sim")
            .compression(None)
            .create(w)?;
        let mut r = Recorder {
            writer,
            channels: BTreeMap::new(),
            sequence: 0,
            map_written: false,
            buffer: Vec::new(),
            spheres: Vec::new(),
        };
        let pose = schemas::pose_stamped();
        let ros2: [(&str, &str, &str); 7] = [
            (POSE, PoseStamped::TYPE_NAME, &pose),
            (GROUND_TRUTH, PoseStamped::TYPE_NAME, &pose),
            (ODOM, PoseStamped::TYPE_NAME, &pose),
            (TF, TFMessage::TYPE_NAME, &schemas::tf_message()),
            (SCAN, LaserScanMsg::TYPE_NAME, &schemas::laser_scan()),
            (CMD_VEL, TwistStamped::TYPE_NAME, &schemas::twist_stamped()),
            (
                DETECTIONS,
                DetectionArray::TYPE_NAME,
                &schemas::detection_array(),
            ),
        ];
        for (topic, name, definition) in ros2 {
            r.add_channel(topic, name, "ros2msg", definition.as_bytes(), CDR)?;
        }
        for topic in [MAP, SCENE] {
            r.add_json_channel(topic, &schemas::scene_update())?;
        }
        Ok(r)
    }

    fn add_channel(
        &mut self,
        topic: &str,
        schema: &str,
        schema_encoding: &str,
        schema_data: &[u8],
        message_encoding: &str,
    ) -> Result<u16, SimError> {
        let schema_id = self
            .writer
            .add_schema(schema, schema_encoding, schema_data)?;
        let id = self
            .writer
            .add_channel(schema_id, topic, message_encoding, &BTreeMap::new())?;
        self.channels.insert(topic.to_owned(), id);
        Ok(id)
    }

    fn add_json_channel(&mut self, topic: &str, schema: &Value) -> Result<u16, SimError> {
        let name = schema["title"].as_str().unwrap_or("sim.Event");
        let data = serde_json::to_vec(schema)?;
        self.add_channel(topic, name, "jsonschema", &data, JSON)
    }

    /// Writes the encoded message in the buffer on the channel of `topic` at time `t`.
    fn write_buffer(&mut self, topic: &str, t: f64) -> Result<(), SimError> {
        let channel_id = match self.channels.get(topic) {
            Some(&id) => id,
            None => self.add_json_channel(topic, &schemas::event())?,
        };
        let header = mcap::records::MessageHeader {
            channel_id,
            sequence: self.sequence,
            log_time: nanos(t),
            publish_time: nanos(t),
        };
        self.sequence += 1;
        self.writer.write_to_known_channel(&header, &self.buffer)?;
        Ok(())
    }

    /// Writes `msg` in CDR on `topic` at time `t`.
    fn write_cdr<M: Message>(&mut self, topic: &str, t: f64, msg: &M) -> Result<(), SimError> {
        cdr::encode_into(&mut self.buffer, msg)?;
        self.write_buffer(topic, t)
    }

    /// Writes `msg` in JSON on `topic` at time `t`.
    fn write_json(&mut self, topic: &str, t: f64, msg: &impl Serialize) -> Result<(), SimError> {
        self.buffer.clear();
        serde_json::to_writer(&mut self.buffer, msg)?;
        self.write_buffer(topic, t)
    }

    /// Writes what the last step of `sim` produced: the map (first call only), the poses
    /// and transform, and each sensor sample taken.
    pub fn record_step(&mut self, sim: &Sim) -> Result<(), SimError> {
        let t = sim.time();
        if !self.map_written {
            self.write_map(sim, t)?;
            self.map_written = true;
        }
        let updates = sim.updates();
        let truth = sim.true_pose();
        self.write_cdr(
            GROUND_TRUTH,
            t,
            &convert::pose_stamped(t, convert::MAP_FRAME, &truth),
        )?;
        self.write_cdr(
            TF,
            t,
            &convert::transform(t, convert::MAP_FRAME, convert::BASE_FRAME, &truth),
        )?;
        if updates.pose {
            self.write_cdr(POSE, t, &convert::pose_estimate(&sim.pose()))?;
        }
        if updates.odometry {
            let o = sim.odometry();
            self.write_cdr(
                ODOM,
                t,
                &convert::pose_stamped(o.stamp, convert::ODOM_FRAME, &o.pose),
            )?;
        }
        if updates.laser {
            let scan_time = 1.0 / sim.params().rates.laser;
            self.write_cdr(SCAN, t, &convert::laser_scan(sim.scan(), scan_time))?;
            self.write_moving_scene(sim, t)?;
        }
        if updates.camera {
            self.write_cdr(DETECTIONS, t, &convert::detections(sim.detections()))?;
        }
        Ok(())
    }

    /// Writes a velocity command given at time `t`.
    pub fn record_command(&mut self, t: f64, cmd: Twist) -> Result<(), SimError> {
        self.write_cdr(CMD_VEL, t, &convert::twist_stamped(t, cmd))
    }

    /// Writes an event on the stream `/events/<stream>` (behavior-tree status changes,
    /// topic traffic, anything JSON).
    pub fn event(&mut self, stream: &str, t: f64, data: &Value) -> Result<(), SimError> {
        self.write_json(
            &format!("{EVENTS_PREFIX}{stream}"),
            t,
            &EventMsg {
                timestamp: Time::from_seconds(t),
                data: Cow::Borrowed(data),
            },
        )
    }

    /// Writes the summary and returns the underlying writer.
    pub fn finish(mut self) -> Result<W, SimError> {
        self.writer.finish()?;
        Ok(self.writer.into_inner())
    }

    /// The static map: walls as cubes, areas as line loops, objects as spheres.
    fn write_map(&mut self, sim: &Sim, t: f64) -> Result<(), SimError> {
        let w = sim.world();
        let cubes: Vec<ShapePrimitive> = w
            .walls
            .iter()
            .map(|wall| {
                let d = wall.b - wall.a;
                let mid = nalgebra::center(&wall.a, &wall.b);
                ShapePrimitive {
                    pose: convert::pose(&Pose2::new(mid.x, mid.y, d.y.atan2(d.x))),
                    size: Vector3 {
                        x: d.norm() + w.wall_thickness,
                        y: w.wall_thickness,
                        z: 1.0,
                    },
                    color: WALL_COLOR,
                }
            })
            .collect();
        let lines: Vec<LinePrimitive> = w
            .areas
            .iter()
            .map(|a| LinePrimitive {
                kind: 1,
                pose: Pose::default(),
                thickness: 0.03,
                scale_invariant: false,
                points: [
                    (a.min.x, a.min.y),
                    (a.max.x, a.min.y),
                    (a.max.x, a.max.y),
                    (a.min.x, a.max.y),
                ]
                .iter()
                .map(|&(x, y)| Vector3 { x, y, z: 0.0 })
                .collect(),
                color: AREA_COLOR,
                colors: [],
                indices: [],
            })
            .collect();
        let objects: Vec<ShapePrimitive> = w
            .objects
            .iter()
            .map(|o| ShapePrimitive::sphere(o.position.x, o.position.y, 0.15, OBJECT_COLOR))
            .collect();
        let entities = [
            SceneEntity {
                cubes: &cubes,
                ..SceneEntity::in_map(t, "walls")
            },
            SceneEntity {
                lines: &lines,
                ..SceneEntity::in_map(t, "areas")
            },
            SceneEntity {
                spheres: &objects,
                ..SceneEntity::in_map(t, "objects")
            },
        ];
        self.write_json(
            MAP,
            t,
            &SceneUpdate {
                deletions: [],
                entities: &entities,
            },
        )
    }

    /// The moving obstacles (red) and the target (green) as spheres.
    fn write_moving_scene(&mut self, sim: &Sim, t: f64) -> Result<(), SimError> {
        let w = sim.world();
        let mut spheres = std::mem::take(&mut self.spheres);
        spheres.clear();
        spheres.extend(
            sim.obstacle_positions()
                .iter()
                .zip(&w.obstacles)
                .map(|(p, o)| ShapePrimitive::sphere(p.x, p.y, o.radius, OBSTACLE_COLOR)),
        );
        if let (Some(p), Some(spec)) = (sim.target_position(), &w.target) {
            spheres.push(ShapePrimitive::sphere(p.x, p.y, spec.radius, TARGET_COLOR));
        }
        let entities = [SceneEntity {
            spheres: &spheres,
            ..SceneEntity::in_map(t, "moving")
        }];
        let result = self.write_json(
            SCENE,
            t,
            &SceneUpdate {
                deletions: [],
                entities: &entities,
            },
        );
        self.spheres = spheres;
        result
    }
}
