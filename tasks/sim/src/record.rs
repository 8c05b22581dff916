//! The episode recorder: writes an MCAP file with JSON messages in Foxglove's schemas
//! (pose, odometry, transforms, laser, map and moving objects) plus commands, detections
//! and arbitrary event streams. Times are simulation times, so the same episode gives the
//! same bytes.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use serde_json::{Value, json};

use crate::error::SimError;
use crate::interface::RobotInterface;
use crate::schemas;
use crate::sim::Sim;
use crate::types::{LaserScan, Pose2, Twist};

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

/// Nanoseconds of a simulation time.
pub fn nanos(t: f64) -> u64 {
    (t * 1e9).round() as u64
}

fn stamp(t: f64) -> Value {
    let ns = nanos(t);
    json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

fn pose_json(p: &Pose2) -> Value {
    let h = p.heading / 2.0;
    json!({"position": {"x": p.position.x, "y": p.position.y, "z": 0.0},
           "orientation": {"x": 0.0, "y": 0.0, "z": h.sin(), "w": h.cos()}})
}

fn identity_pose() -> Value {
    pose_json(&Pose2::new(0.0, 0.0, 0.0))
}

fn color(r: f64, g: f64, b: f64) -> Value {
    json!({"r": r, "g": g, "b": b, "a": 1.0})
}

/// Writes one episode to MCAP. Call [`Recorder::record_step`] after every
/// [`Sim::step`] (it writes what the step sampled), [`Recorder::record_command`] for each
/// command, [`Recorder::event`] for other streams, then [`Recorder::finish`].
pub struct Recorder<W: Write + Seek> {
    writer: mcap::Writer<W>,
    channels: BTreeMap<String, u16>,
    sequence: u32,
    map_written: bool,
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

    fn write(&mut self, topic: &str, t: f64, msg: &Value) -> Result<(), SimError> {
        let data = serde_json::to_vec(msg)?;
        self.write_bytes(topic, t, &data)
    }

    fn write_bytes(&mut self, topic: &str, t: f64, data: &[u8]) -> Result<(), SimError> {
        let channel_id = match self.channels.get(topic) {
            Some(&id) => id,
            None => self.add_channel(topic, &schemas::event())?,
        };
        let header = mcap::records::MessageHeader {
            channel_id,
            sequence: self.sequence,
            log_time: nanos(t),
            publish_time: nanos(t),
        };
        self.sequence += 1;
        self.writer.write_to_known_channel(&header, data)?;
        Ok(())
    }

    /// Writes what the last step of `sim` produced: the map (first call only), the poses
    /// and transform, and each sensor sample taken.
    pub fn record_step(&mut self, sim: &Sim) -> Result<(), SimError> {
        let t = sim.time();
        if !self.map_written {
            self.write(MAP, t, &map_scene(sim, t))?;
            self.map_written = true;
        }
        let updates = sim.updates();
        let truth = sim.true_pose();
        let (map, ts) = ("map", stamp(t));
        self.write(
            GROUND_TRUTH,
            t,
            &json!({"timestamp": ts, "frame_id": map, "pose": pose_json(&truth)}),
        )?;
        let q = pose_json(&truth);
        self.write(
            TF,
            t,
            &json!({"timestamp": ts, "parent_frame_id": map, "child_frame_id": "base_link",
            "translation": q["position"], "rotation": q["orientation"]}),
        )?;
        if updates.pose {
            let p = sim.pose();
            self.write(
                POSE,
                t,
                &json!({"timestamp": stamp(p.stamp), "frame_id": map, "pose": pose_json(&p.pose)}),
            )?;
        }
        if updates.odometry {
            let o = sim.odometry();
            self.write(ODOM, t, &json!({"timestamp": stamp(o.stamp), "frame_id": "odom", "pose": pose_json(&o.pose)}))?;
        }
        if updates.laser {
            let s = sim.scan();
            self.write_bytes(SCAN, t, &scan_json(s)?)?;
            self.write(SCENE, t, &moving_scene(sim, t))?;
        }
        if updates.camera {
            let d = sim.detections();
            self.write(
                DETECTIONS,
                t,
                &json!({"timestamp": stamp(d.stamp), "valid": d.valid, "items": d.items}),
            )?;
        }
        Ok(())
    }

    /// Writes a velocity command given at time `t`.
    pub fn record_command(&mut self, t: f64, cmd: Twist) -> Result<(), SimError> {
        self.write(
            CMD_VEL,
            t,
            &json!({"timestamp": stamp(t), "v": cmd.v, "omega": cmd.omega}),
        )
    }

    /// Writes an event on the stream `/events/<stream>` (behavior-tree status changes,
    /// topic traffic, anything JSON).
    pub fn event(&mut self, stream: &str, t: f64, data: &Value) -> Result<(), SimError> {
        self.write(
            &format!("{EVENTS_PREFIX}{stream}"),
            t,
            &json!({"timestamp": stamp(t), "data": data}),
        )
    }

    /// Writes the summary and returns the underlying writer.
    pub fn finish(mut self) -> Result<W, SimError> {
        self.writer.finish()?;
        Ok(self.writer.into_inner())
    }
}

/// The JSON of a scan in `foxglove.LaserScan` form: ranges as 32-bit floats (like
/// Foxglove's and ROS's messages), invalid beams as `null`.
pub fn scan_json(s: &LaserScan) -> Result<Vec<u8>, serde_json::Error> {
    #[derive(serde::Serialize)]
    struct Scan<'a> {
        timestamp: Value,
        frame_id: &'a str,
        pose: Value,
        start_angle: f64,
        end_angle: f64,
        ranges: Vec<Option<f32>>,
        intensities: [f32; 0],
    }
    let scan = Scan {
        timestamp: stamp(s.stamp),
        frame_id: "base_link",
        pose: identity_pose(),
        start_angle: s.angle_min,
        end_angle: s.angle(s.ranges.len().saturating_sub(1)),
        ranges: s
            .ranges
            .iter()
            .map(|r| r.is_finite().then_some(*r as f32))
            .collect(),
        intensities: [],
    };
    serde_json::to_vec(&scan)
}

fn entity(t: f64, id: &str, body: Value) -> Value {
    let mut e = json!({"timestamp": stamp(t), "frame_id": "map", "id": id,
        "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": false, "metadata": []});
    e.as_object_mut()
        .expect("an object")
        .extend(body.as_object().expect("an object").clone());
    e
}

fn sphere(x: f64, y: f64, radius: f64, c: Value) -> Value {
    let d = 2.0 * radius;
    json!({"pose": pose_json(&Pose2::new(x, y, 0.0)), "size": {"x": d, "y": d, "z": d}, "color": c})
}

fn map_scene(sim: &Sim, t: f64) -> Value {
    let w = sim.world();
    let cubes: Vec<Value> = w
        .walls
        .iter()
        .map(|wall| {
            let d = wall.b - wall.a;
            let mid = nalgebra::center(&wall.a, &wall.b);
            json!({"pose": pose_json(&Pose2::new(mid.x, mid.y, d.y.atan2(d.x))),
                   "size": {"x": d.norm() + w.wall_thickness, "y": w.wall_thickness, "z": 1.0},
                   "color": color(0.3, 0.3, 0.3)})
        })
        .collect();
    let lines: Vec<Value> = w
        .areas
        .iter()
        .map(|a| {
            let pts: Vec<Value> = [
                (a.min.x, a.min.y),
                (a.max.x, a.min.y),
                (a.max.x, a.max.y),
                (a.min.x, a.max.y),
            ]
            .iter()
            .map(|(x, y)| json!({"x": x, "y": y, "z": 0.0}))
            .collect();
            json!({"type": 1, "pose": identity_pose(), "thickness": 0.03, "scale_invariant": false,
                   "points": pts, "color": color(0.2, 0.5, 0.9), "colors": [], "indices": []})
        })
        .collect();
    let objects: Vec<Value> = w
        .objects
        .iter()
        .map(|o| sphere(o.position.x, o.position.y, 0.15, color(0.9, 0.6, 0.1)))
        .collect();
    json!({"deletions": [], "entities": [
        entity(t, "walls", json!({"cubes": cubes, "spheres": [], "lines": []})),
        entity(t, "areas", json!({"cubes": [], "spheres": [], "lines": lines})),
        entity(t, "objects", json!({"cubes": [], "spheres": objects, "lines": []})),
    ]})
}

fn moving_scene(sim: &Sim, t: f64) -> Value {
    let w = sim.world();
    let mut spheres: Vec<Value> = sim
        .obstacle_positions()
        .iter()
        .zip(&w.obstacles)
        .map(|(p, o)| sphere(p.x, p.y, o.radius, color(0.8, 0.1, 0.1)))
        .collect();
    if let (Some(p), Some(spec)) = (sim.target_position(), &w.target) {
        spheres.push(sphere(p.x, p.y, spec.radius, color(0.1, 0.7, 0.2)));
    }
    json!({"deletions": [], "entities": [
        entity(t, "moving", json!({"cubes": [], "spheres": spheres, "lines": []})),
    ]})
}
