//! The episode recorder: writes an MCAP file with JSON messages in Foxglove's schemas
//! (pose, odometry, transforms, laser, map and moving objects) plus commands, detections
//! and arbitrary event streams. Times are simulation times, so the same episode gives the
//! same bytes. Messages are the typed structs of [`crate::messages`], serialized straight
//! into one reused buffer.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use serde::Serialize;
use serde_json::Value;

use crate::error::SimError;
use crate::interface::RobotInterface;
pub use crate::messages::nanos;
use crate::messages::{
    Color, DetectionsMsg, EventMsg, FrameTransform, LaserScanMsg, LinePrimitive, Pose, PoseInFrame,
    SceneEntity, SceneUpdate, ShapePrimitive, Time, TwistMsg, Vector3,
};
use crate::schemas;
use crate::sim::Sim;
use crate::types::Twist;

/// Topic of the pose estimate (`foxglove.PoseInFrame`, frame `map`).
pub const POSE: &str = "/pose";
/// Topic of the true pose (`foxglove.PoseInFrame`, frame `map`).
pub const GROUND_TRUTH: &str = "/ground_truth";
/// Topic of the odometry pose (`foxglove.PoseInFrame`, frame `odom`).
pub const ODOM: &str = "/odom";
/// Topic of the `map -> base_link` transform (`foxglove.FrameTransform`, true pose).
pub const TF: &str = "/tf";
/// Topic of the laser (`foxglove.LaserScan`, frame `base_link`).
pub const SCAN: &str = "/scan";
/// Topic of the velocity commands (`sim.Twist`).
pub const CMD_VEL: &str = "/cmd_vel";
/// Topic of the camera detections (`sim.Detections`).
pub const DETECTIONS: &str = "/camera/detections";
/// Topic of the static map (`foxglove.SceneUpdate`, written once).
pub const MAP: &str = "/map";
/// Topic of the moving obstacles and target (`foxglove.SceneUpdate`).
pub const SCENE: &str = "/scene";
/// Prefix of the event streams (`sim.Event`).
pub const EVENTS_PREFIX: &str = "/events/";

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
    channels: BTreeMap<String, u16>,
    sequence: u32,
    map_written: bool,
    /// The JSON of the message being written, reused across messages.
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
        let fixed: [(&str, Value); 9] = [
            (POSE, schemas::pose_in_frame()),
            (GROUND_TRUTH, schemas::pose_in_frame()),
            (ODOM, schemas::pose_in_frame()),
            (TF, schemas::frame_transform()),
            (SCAN, schemas::laser_scan()),
            (CMD_VEL, schemas::twist()),
            (DETECTIONS, schemas::detections()),
            (MAP, schemas::scene_update()),
            (SCENE, schemas::scene_update()),
        ];
        for (topic, schema) in fixed {
            r.add_channel(topic, &schema)?;
        }
        Ok(r)
    }

    fn add_channel(&mut self, topic: &str, schema: &Value) -> Result<u16, SimError> {
        let name = schema["title"].as_str().unwrap_or("sim.Event");
        let data = serde_json::to_vec(schema)?;
        let schema_id = self.writer.add_schema(name, "jsonschema", &data)?;
        let id = self
            .writer
            .add_channel(schema_id, topic, "json", &BTreeMap::new())?;
        self.channels.insert(topic.to_owned(), id);
        Ok(id)
    }

    /// Serializes `msg` into the reused buffer and writes it on `topic` at time `t`.
    fn write(&mut self, topic: &str, t: f64, msg: &impl Serialize) -> Result<(), SimError> {
        let channel_id = match self.channels.get(topic) {
            Some(&id) => id,
            None => self.add_channel(topic, &schemas::event())?,
        };
        self.buffer.clear();
        serde_json::to_writer(&mut self.buffer, msg)?;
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

    /// Writes what the last step of `sim` produced: the map (first call only), the poses
    /// and transform, and each sensor sample taken.
    pub fn record_step(&mut self, sim: &Sim) -> Result<(), SimError> {
        let t = sim.time();
        if !self.map_written {
            self.write_map(sim, t)?;
            self.map_written = true;
        }
        let updates = sim.updates();
        let truth = Pose::from_pose2(&sim.true_pose());
        let timestamp = Time::from_seconds(t);
        let map = Cow::Borrowed("map");
        self.write(
            GROUND_TRUTH,
            t,
            &PoseInFrame {
                timestamp,
                frame_id: map.clone(),
                pose: truth,
            },
        )?;
        self.write(
            TF,
            t,
            &FrameTransform {
                timestamp,
                parent_frame_id: map.clone(),
                child_frame_id: Cow::Borrowed("base_link"),
                translation: truth.position,
                rotation: truth.orientation,
            },
        )?;
        if updates.pose {
            let p = sim.pose();
            self.write(
                POSE,
                t,
                &PoseInFrame {
                    timestamp: Time::from_seconds(p.stamp),
                    frame_id: map,
                    pose: Pose::from_pose2(&p.pose),
                },
            )?;
        }
        if updates.odometry {
            let o = sim.odometry();
            self.write(
                ODOM,
                t,
                &PoseInFrame {
                    timestamp: Time::from_seconds(o.stamp),
                    frame_id: Cow::Borrowed("odom"),
                    pose: Pose::from_pose2(&o.pose),
                },
            )?;
        }
        if updates.laser {
            self.write(SCAN, t, &LaserScanMsg::from_scan(sim.scan()))?;
            self.write_moving_scene(sim, t)?;
        }
        if updates.camera {
            let d = sim.detections();
            self.write(
                DETECTIONS,
                t,
                &DetectionsMsg {
                    timestamp: Time::from_seconds(d.stamp),
                    valid: d.valid,
                    items: Cow::Borrowed(&d.items),
                },
            )?;
        }
        Ok(())
    }

    /// Writes a velocity command given at time `t`.
    pub fn record_command(&mut self, t: f64, cmd: Twist) -> Result<(), SimError> {
        self.write(
            CMD_VEL,
            t,
            &TwistMsg {
                timestamp: Time::from_seconds(t),
                v: cmd.v,
                omega: cmd.omega,
            },
        )
    }

    /// Writes an event on the stream `/events/<stream>` (behavior-tree status changes,
    /// topic traffic, anything JSON).
    pub fn event(&mut self, stream: &str, t: f64, data: &Value) -> Result<(), SimError> {
        self.write(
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
                    pose: Pose::planar(mid.x, mid.y, d.y.atan2(d.x)),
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
                pose: Pose::planar(0.0, 0.0, 0.0),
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
        self.write(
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
        let result = self.write(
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
