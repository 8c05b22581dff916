//! The episode recorder: writes an MCAP file that Foxglove displays. The simulator's channels
//! (true pose, `/tf`, pose estimate, odometry, laser, commands, detections, and the map and
//! the moving obstacles and target as Foxglove's `foxglove_msgs/msg/SceneUpdate`) are ROS 2
//! messages in CDR, made by the bridge's conversions ([`crate::bridge::convert`]) and
//! described by their `.msg` definitions ([`crate::schemas`]); arbitrary event streams are
//! JSON (`sim.Event`, [`crate::messages`]). Every message is encoded into one reused buffer.
//! Times are simulation times, so the same episode gives the same bytes.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use serde_json::Value;
use topic_service::cdr;
use topic_service::msg::Message;
use topic_service::msg::foxglove_msgs::{
    Color, LinePrimitive, SceneEntity, SceneUpdate, ShapePrimitive,
};
use topic_service::msg::geometry_msgs::{Point, Pose, PoseStamped, TwistStamped, Vector3};
use topic_service::msg::robot_msgs::DetectionArray;
use topic_service::msg::sensor_msgs::LaserScan as LaserScanMsg;
use topic_service::msg::tf2_msgs::TFMessage;

use crate::bridge::convert;
use crate::error::SimError;
use crate::interface::RobotInterface;
pub use crate::messages::nanos;
use crate::messages::{EventMsg, Time};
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
/// Topic of the static map (`foxglove_msgs/msg/SceneUpdate`, written once).
pub const MAP: &str = "/map";
/// Topic of the moving obstacles and target (`foxglove_msgs/msg/SceneUpdate`).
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

/// The simulator's channels, each one's value its index in [`Recorder`]'s channel ids.
#[derive(Debug, Clone, Copy)]
enum Channel {
    Pose,
    GroundTruth,
    Odom,
    Tf,
    Scan,
    CmdVel,
    Detections,
    Map,
    Scene,
}

/// Writes one episode to MCAP. Call [`Recorder::record_step`] after every
/// [`Sim::step`] (it writes what the step sampled), [`Recorder::record_command`] for each
/// command, [`Recorder::event`] for other streams, then [`Recorder::finish`].
pub struct Recorder<W: Write + Seek> {
    writer: mcap::Writer<W>,
    /// The ids of the simulator's channels, indexed by [`Channel`].
    ids: [u16; 9],
    /// The ids of the event streams' channels, by topic.
    events: BTreeMap<String, u16>,
    sequence: u32,
    map_written: bool,
    /// The encoded message being written, reused across messages.
    buffer: Vec<u8>,
    /// The moving scene, its spheres reused across scenes.
    scene: SceneUpdate,
}

impl<W: Write + Seek> std::fmt::Debug for Recorder<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder")
            .field("events", &self.events)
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
        // No CRCs of the chunks and the data section (MCAP makes them optional; readers skip
        // a zero CRC): with uncompressed chunks the writer hashes every byte twice, a sixth of
        // the recorder's time (see `crate::bench`), to guard files written and read on one
        // machine. The small summary keeps its CRC.
        let writer = mcap::WriteOptions::new()
            .profile("")
            .library("sim")
            .compression(None)
            .calculate_chunk_crcs(false)
            .calculate_data_section_crc(false)
            .create(w)?;
        let mut r = Recorder {
            writer,
            ids: [0; 9],
            events: BTreeMap::new(),
            sequence: 0,
            map_written: false,
            buffer: Vec::new(),
            scene: SceneUpdate {
                deletions: Vec::new(),
                entities: vec![entity_in_map(0.0, "moving")],
            },
        };
        let pose = schemas::pose_stamped();
        let scene = schemas::scene_update();
        let ros2: [(Channel, &str, &str, &str); 9] = [
            (Channel::Pose, POSE, PoseStamped::TYPE_NAME, &pose),
            (
                Channel::GroundTruth,
                GROUND_TRUTH,
                PoseStamped::TYPE_NAME,
                &pose,
            ),
            (Channel::Odom, ODOM, PoseStamped::TYPE_NAME, &pose),
            (
                Channel::Tf,
                TF,
                TFMessage::TYPE_NAME,
                &schemas::tf_message(),
            ),
            (
                Channel::Scan,
                SCAN,
                LaserScanMsg::TYPE_NAME,
                &schemas::laser_scan(),
            ),
            (
                Channel::CmdVel,
                CMD_VEL,
                TwistStamped::TYPE_NAME,
                &schemas::twist_stamped(),
            ),
            (
                Channel::Detections,
                DETECTIONS,
                DetectionArray::TYPE_NAME,
                &schemas::detection_array(),
            ),
            (Channel::Map, MAP, SceneUpdate::TYPE_NAME, &scene),
            (Channel::Scene, SCENE, SceneUpdate::TYPE_NAME, &scene),
        ];
        for (channel, topic, name, definition) in ros2 {
            r.ids[channel as usize] =
                r.add_channel(topic, name, "ros2msg", definition.as_bytes(), CDR)?;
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
        Ok(self
            .writer
            .add_channel(schema_id, topic, message_encoding, &BTreeMap::new())?)
    }

    /// Writes the encoded message in the buffer on channel `channel_id` at time `t`.
    fn write_buffer(&mut self, channel_id: u16, t: f64) -> Result<(), SimError> {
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

    /// Writes `msg` in CDR on `channel` at time `t`.
    fn write_cdr<M: Message>(&mut self, channel: Channel, t: f64, msg: &M) -> Result<(), SimError> {
        cdr::encode_into(&mut self.buffer, msg)?;
        self.write_buffer(self.ids[channel as usize], t)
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
            Channel::GroundTruth,
            t,
            &convert::pose_stamped(t, convert::MAP_FRAME, &truth),
        )?;
        self.write_cdr(
            Channel::Tf,
            t,
            &convert::transform(t, convert::MAP_FRAME, convert::BASE_FRAME, &truth),
        )?;
        if updates.pose {
            self.write_cdr(Channel::Pose, t, &convert::pose_estimate(&sim.pose()))?;
        }
        if updates.odometry {
            let o = sim.odometry();
            self.write_cdr(
                Channel::Odom,
                t,
                &convert::pose_stamped(o.stamp, convert::ODOM_FRAME, &o.pose),
            )?;
        }
        if updates.laser {
            let scan_time = 1.0 / sim.params().rates.laser;
            self.write_cdr(
                Channel::Scan,
                t,
                &convert::laser_scan(sim.scan(), scan_time),
            )?;
            self.write_moving_scene(sim, t)?;
        }
        if updates.camera {
            self.write_cdr(
                Channel::Detections,
                t,
                &convert::detections(sim.detections()),
            )?;
        }
        Ok(())
    }

    /// Writes a velocity command given at time `t`.
    pub fn record_command(&mut self, t: f64, cmd: Twist) -> Result<(), SimError> {
        self.write_cdr(Channel::CmdVel, t, &convert::twist_stamped(t, cmd))
    }

    /// Writes an event on the stream `/events/<stream>` (behavior-tree status changes,
    /// topic traffic, anything JSON).
    pub fn event(&mut self, stream: &str, t: f64, data: &Value) -> Result<(), SimError> {
        let topic = format!("{EVENTS_PREFIX}{stream}");
        let channel_id = match self.events.get(&topic) {
            Some(&id) => id,
            None => {
                let schema = serde_json::to_vec(&schemas::event())?;
                let id = self.add_channel(&topic, "sim.Event", "jsonschema", &schema, JSON)?;
                self.events.insert(topic, id);
                id
            }
        };
        self.buffer.clear();
        serde_json::to_writer(
            &mut self.buffer,
            &EventMsg {
                timestamp: Time::from_seconds(t),
                data: Cow::Borrowed(data),
            },
        )?;
        self.write_buffer(channel_id, t)
    }

    /// Writes the summary and returns the underlying writer.
    pub fn finish(mut self) -> Result<W, SimError> {
        self.writer.finish()?;
        Ok(self.writer.into_inner())
    }

    /// The static map: walls as cubes, areas as line loops, objects as spheres.
    fn write_map(&mut self, sim: &Sim, t: f64) -> Result<(), SimError> {
        let w = sim.world();
        let cubes = w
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
        let lines = w
            .areas
            .iter()
            .map(|a| LinePrimitive {
                kind: LinePrimitive::LINE_LOOP,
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
                .map(|&(x, y)| Point { x, y, z: 0.0 })
                .collect(),
                color: AREA_COLOR,
                colors: Vec::new(),
                indices: Vec::new(),
            })
            .collect();
        let objects = w
            .objects
            .iter()
            .map(|o| sphere(o.position.x, o.position.y, 0.15, OBJECT_COLOR))
            .collect();
        let map = SceneUpdate {
            deletions: Vec::new(),
            entities: vec![
                SceneEntity {
                    cubes,
                    ..entity_in_map(t, "walls")
                },
                SceneEntity {
                    lines,
                    ..entity_in_map(t, "areas")
                },
                SceneEntity {
                    spheres: objects,
                    ..entity_in_map(t, "objects")
                },
            ],
        };
        self.write_cdr(Channel::Map, t, &map)
    }

    /// The moving obstacles (red) and the target (green) as spheres, in the reused scene.
    fn write_moving_scene(&mut self, sim: &Sim, t: f64) -> Result<(), SimError> {
        let w = sim.world();
        let mut scene = std::mem::take(&mut self.scene);
        let entity = &mut scene.entities[0];
        entity.timestamp = convert::stamp(t);
        entity.spheres.clear();
        entity.spheres.extend(
            sim.obstacle_positions()
                .iter()
                .zip(&w.obstacles)
                .map(|(p, o)| sphere(p.x, p.y, o.radius, OBSTACLE_COLOR)),
        );
        if let (Some(p), Some(spec)) = (sim.target_position(), &w.target) {
            entity
                .spheres
                .push(sphere(p.x, p.y, spec.radius, TARGET_COLOR));
        }
        let result = self.write_cdr(Channel::Scene, t, &scene);
        self.scene = scene;
        result
    }
}

/// An entity in frame `map` at time `t`, shown until replaced.
fn entity_in_map(t: f64, id: &str) -> SceneEntity {
    SceneEntity {
        timestamp: convert::stamp(t),
        frame_id: convert::MAP_FRAME.to_owned(),
        id: id.to_owned(),
        ..SceneEntity::default()
    }
}

/// A sphere of `radius` at `(x, y)`.
fn sphere(x: f64, y: f64, radius: f64, color: Color) -> ShapePrimitive {
    let d = 2.0 * radius;
    ShapePrimitive {
        pose: convert::pose(&Pose2::new(x, y, 0.0)),
        size: Vector3 { x: d, y: d, z: d },
        color,
    }
}
