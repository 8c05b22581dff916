//! MCAP recording: identical bytes for identical episodes, read-back by this crate's reader
//! and by the official Python `mcap` library.

use std::io::Cursor;
use std::process::Command;

use serde_json::json;
use sim::bench::command_pattern;
use sim::bridge::convert;
use sim::record::{self, Recorder};
use sim::{LaserScan, Pose2, Recording, RobotInterface, Sim, SimConfig, SimError, Twist, World};
use topic_service::cdr;

fn record_episode(seed: u64, seconds: u64) -> Vec<u8> {
    record_episode_with(SimConfig::with_seed(seed), seconds)
}

fn record_episode_with(config: SimConfig, seconds: u64) -> Vec<u8> {
    let mut sim = Sim::new(World::builtin("t2").unwrap(), config).unwrap();
    let mut rec = Recorder::new(Cursor::new(Vec::new())).unwrap();
    for k in 0..seconds * 10 {
        let cmd = command_pattern(k);
        sim.command(cmd);
        rec.record_command(sim.time(), cmd).unwrap();
        if k % 10 == 0 {
            rec.event(
                "bt_status",
                sim.time(),
                &json!({"node": "Root", "status": "RUNNING"}),
            )
            .unwrap();
        }
        for _ in 0..2 {
            sim.step();
            rec.record_step(&sim).unwrap();
        }
    }
    rec.finish().unwrap().into_inner()
}

#[test]
fn the_same_episode_gives_the_same_bytes() {
    let a = record_episode(3, 20);
    assert_eq!(a, record_episode(3, 20));
    assert_ne!(a, record_episode(4, 20));
}

#[test]
fn the_own_reader_reads_back_what_was_recorded() {
    let bytes = record_episode(5, 10);
    let rec = Recording::from_bytes(&bytes).unwrap();
    let commands = rec.commands().unwrap();
    assert_eq!(commands.len(), 100);
    assert_eq!(commands[25], (2.5, command_pattern(25)));
    let scans = rec.scans().unwrap();
    assert_eq!(scans.len(), 100);
    assert_eq!(scans[0].ranges.len(), 360);
    // Angles are `f32`, as in ROS.
    assert!((scans[0].angle_increment - std::f64::consts::TAU / 360.0).abs() < 1e-7);
    assert_eq!(rec.poses(record::GROUND_TRUTH).unwrap().len(), 200);
    assert_eq!(rec.poses(record::POSE).unwrap().len(), 200);
    assert_eq!(rec.detections().unwrap().len(), 100);
    let events = rec.events("bt_status").unwrap();
    assert_eq!(events.len(), 10);
    assert_eq!(
        events[1],
        (1.0, json!({"node": "Root", "status": "RUNNING"}))
    );
    assert_eq!(rec.topic(record::MAP).count(), 1);
    let scan_msg = rec.topic(record::SCAN).next().unwrap();
    assert_eq!(
        (scan_msg.schema.as_str(), scan_msg.encoding.as_str()),
        ("sensor_msgs/msg/LaserScan", "cdr")
    );
    // The recorded scan matches what the simulator produced at the same time.
    let mut sim = Sim::new(World::builtin("t2").unwrap(), SimConfig::with_seed(5)).unwrap();
    sim.command(command_pattern(0));
    sim.step();
    sim.step();
    assert_same_scan(&as_recorded(sim.scan()), &scans[0]);
    let truth = rec.poses(record::GROUND_TRUTH).unwrap()[1];
    assert_eq!(truth.0, 0.1);
    assert!(truth.1.distance_to(&sim.true_pose()) < 1e-12);
    assert!((truth.1.heading - sim.true_pose().heading).abs() < 1e-12);
    let odom = rec.poses(record::ODOM).unwrap()[1];
    assert_eq!(odom.0, sim.odometry().stamp);
    assert!(odom.1.distance_to(&sim.odometry().pose) < 1e-12);
    assert_eq!(rec.detections().unwrap()[0], *sim.detections());
}

/// A scan as the recording keeps it: ranges and geometry as `f32` (as in ROS's
/// `sensor_msgs/msg/LaserScan`), the stamp to the nanosecond.
fn as_recorded(scan: &LaserScan) -> LaserScan {
    let f32_exact = |x: f64| f64::from(x as f32);
    LaserScan {
        stamp: (scan.stamp * 1e9).round() / 1e9,
        angle_min: f32_exact(scan.angle_min),
        angle_increment: f32_exact(scan.angle_increment),
        range_min: f32_exact(scan.range_min),
        range_max: f32_exact(scan.range_max),
        ranges: scan.ranges.iter().map(|&r| f32_exact(r)).collect(),
    }
}

/// Equal scans, NaN beams matching NaN beams.
fn assert_same_scan(a: &LaserScan, b: &LaserScan) {
    let bits = |s: &LaserScan| -> Vec<u64> { s.ranges.iter().map(|r| r.to_bits()).collect() };
    assert_eq!(bits(a), bits(b));
    assert_eq!(
        (
            a.stamp,
            a.angle_min,
            a.angle_increment,
            a.range_min,
            a.range_max
        ),
        (
            b.stamp,
            b.angle_min,
            b.angle_increment,
            b.range_min,
            b.range_max
        )
    );
}

/// Dropouts are NaN and no-returns +inf on the wire too (REP 117), so they read back apart.
#[test]
fn scans_read_back_exactly_telling_dropouts_from_no_returns() {
    let mut config = SimConfig::with_seed(8);
    config.params.laser.range_max = 2.0;
    config.params.laser.dropout_probability = 0.2;
    let mut sim = Sim::new(World::builtin("t1").unwrap(), config).unwrap();
    let mut rec = Recorder::new(Cursor::new(Vec::new())).unwrap();
    let mut live = Vec::new();
    for _ in 0..20 {
        sim.command(command_pattern(0));
        sim.step();
        rec.record_step(&sim).unwrap();
        if sim.updates().laser {
            live.push(sim.scan().clone());
        }
    }
    let read = Recording::from_bytes(&rec.finish().unwrap().into_inner()).unwrap();
    let scans = read.scans().unwrap();
    assert_eq!(scans.len(), live.len());
    let (mut dropped, mut no_return) = (0, 0);
    for (live, read) in live.iter().zip(&scans) {
        dropped += live.ranges.iter().filter(|r| r.is_nan()).count();
        no_return += live.ranges.iter().filter(|r| **r == f64::INFINITY).count();
        assert_same_scan(&as_recorded(live), read);
    }
    assert!(
        dropped > 0 && no_return > 0,
        "{dropped} dropouts, {no_return} no-returns"
    );
}

/// An MCAP file with the messages `data` on `topic` in `encoding`, at log times
/// 1.5 s + i ns.
fn file_with(topic: &str, encoding: &str, data: &[&[u8]]) -> Vec<u8> {
    let mut w = mcap::Writer::new(Cursor::new(Vec::new())).unwrap();
    let channel = w
        .add_channel(0, topic, encoding, &std::collections::BTreeMap::new())
        .unwrap();
    for (sequence, bytes) in (0..).zip(data) {
        let header = mcap::records::MessageHeader {
            channel_id: channel,
            sequence,
            log_time: 1_500_000_000 + u64::from(sequence),
            publish_time: 0,
        };
        w.write_to_known_channel(&header, bytes).unwrap();
    }
    w.finish().unwrap();
    w.into_inner().into_inner()
}

/// `e` is a decoding error of message `index` at `log_time`.
fn assert_decode_error(e: &SimError, index: usize, log_time: u64) {
    assert!(
        matches!(e, SimError::Decode { index: i, log_time: t, .. } if *i == index && *t == log_time),
        "{e}"
    );
}

#[test]
fn a_corrupt_message_is_an_error_naming_topic_index_and_time() {
    // A foreign scan (Foxglove's JSON) is not decoded into a made-up scan.
    let foreign = br#"{"timestamp": {"sec": 1, "nsec": 0}, "frame_id": "laser",
        "start_angle": 0, "end_angle": 1, "ranges": [1.0, null], "intensities": []}"#;
    let rec = Recording::from_bytes(&file_with(record::SCAN, "json", &[foreign])).unwrap();
    let e = rec.scans().unwrap_err();
    assert_decode_error(&e, 0, 1_500_000_000);
    let text = e.to_string();
    assert!(
        text.contains("/scan") && text.contains("1500000000") && text.contains("\"cdr\""),
        "{text}"
    );
    // A pose where a scan should be: its bytes run out before the scan's ranges do.
    let pose = cdr::encode(&convert::pose_stamped(
        1.0,
        "map",
        &Pose2::new(1.0, 2.0, 0.5),
    ))
    .unwrap();
    let rec = Recording::from_bytes(&file_with(record::SCAN, "cdr", &[&pose])).unwrap();
    assert_decode_error(&rec.scans().unwrap_err(), 0, 1_500_000_000);
    // A truncated command after a good one.
    let good = cdr::encode(&convert::twist_stamped(1.0, Twist::new(0.5, 0.0))).unwrap();
    let truncated = &good[..good.len() - 3];
    let rec =
        Recording::from_bytes(&file_with(record::CMD_VEL, "cdr", &[&good, truncated])).unwrap();
    let e = rec.commands().unwrap_err();
    assert_decode_error(&e, 1, 1_500_000_001);
    assert!(e.to_string().contains("/cmd_vel"), "{e}");
    // An event that is not JSON at all.
    let event = br#"{"timestamp": {"sec": 1, "nsec": 0}, "data": 1}"#;
    let rec = Recording::from_bytes(&file_with(
        "/events/bt",
        "json",
        &[event, br#"{"timestamp": {"sec": 1, "#],
    ))
    .unwrap();
    assert_decode_error(&rec.events("bt").unwrap_err(), 1, 1_500_000_001);
}

/// Reads the file with the official `mcap` library, decodes the CDR channels with the
/// official `mcap-ros2-support` (from their `ros2msg` schemas) and the JSON ones with
/// `json`, and prints counts, schemas, encodings and the first message of each topic as
/// JSON (non-finite numbers as the strings "inf" and "nan").
const PY_READER: &str = r#"
import json, math, sys
from collections import Counter
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

def plain(value):
    if hasattr(value, "__slots__"):
        return {name: plain(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return value

ros2 = DecoderFactory()
counts, schemas, encodings, first = Counter(), {}, {}, {}
with open(sys.argv[1], "rb") as f:
    for schema, channel, message in make_reader(f).iter_messages():
        counts[channel.topic] += 1
        schemas[channel.topic] = schema.name
        encodings[channel.topic] = channel.message_encoding
        if channel.topic in first:
            continue
        if channel.message_encoding == "cdr":
            decode = ros2.decoder_for(channel.message_encoding, schema)
            first[channel.topic] = plain(decode(message.data))
        else:
            first[channel.topic] = json.loads(message.data)
print(json.dumps({"counts": counts, "schemas": schemas, "encodings": encodings, "first": first}))
"#;

/// A range as the Python reader prints it.
fn python_number(x: f64) -> serde_json::Value {
    match x {
        x if x.is_nan() => json!("nan"),
        f64::INFINITY => json!("inf"),
        x => json!(x),
    }
}

#[test]
fn the_official_python_library_reads_the_file() {
    let python = test_support::pyvenv::python_with(&["mcap==1.6.0", "mcap-ros2-support==0.6.0"])
        .unwrap_or_else(|e| panic!("{e}"));
    let dir = std::env::temp_dir().join(format!("sim-mcap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("episode.mcap");
    // A short laser range and dropouts, so that the first scan has +inf and NaN beams.
    let mut config = SimConfig::with_seed(6);
    config.params.laser.range_max = 2.0;
    config.params.laser.dropout_probability = 0.2;
    std::fs::write(&file, record_episode_with(config.clone(), 5)).unwrap();
    let script = dir.join("read.py");
    std::fs::write(&script, PY_READER).unwrap();
    let out = Command::new(&python)
        .arg(&script)
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "python failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let own = Recording::load(&file).unwrap();
    for topic in [
        record::SCAN,
        record::CMD_VEL,
        record::POSE,
        record::GROUND_TRUTH,
        record::ODOM,
        record::TF,
        record::DETECTIONS,
        record::MAP,
        record::SCENE,
        "/events/bt_status",
    ] {
        assert_eq!(
            v["counts"][topic].as_u64().unwrap() as usize,
            own.topic(topic).count(),
            "{topic}"
        );
    }
    assert_eq!(v["counts"][record::SCAN], 50);
    for (topic, schema, encoding) in [
        (record::SCAN, "sensor_msgs/msg/LaserScan", "cdr"),
        (record::TF, "tf2_msgs/msg/TFMessage", "cdr"),
        (record::POSE, "geometry_msgs/msg/PoseStamped", "cdr"),
        (record::CMD_VEL, "geometry_msgs/msg/TwistStamped", "cdr"),
        (record::DETECTIONS, "robot_msgs/msg/DetectionArray", "cdr"),
        (record::MAP, "foxglove_msgs/msg/SceneUpdate", "cdr"),
        (record::SCENE, "foxglove_msgs/msg/SceneUpdate", "cdr"),
        ("/events/bt_status", "sim.Event", "json"),
    ] {
        assert_eq!(v["schemas"][topic], schema, "{topic}");
        assert_eq!(v["encodings"][topic], encoding, "{topic}");
    }
    let first = &v["first"];
    // The map's walls, and the moving obstacles where the simulator had them at the first
    // scan (t = 0.1 s).
    let world = World::builtin("t2").unwrap();
    let walls = &first[record::MAP]["entities"][0];
    assert_eq!(walls["id"], "walls");
    assert_eq!(walls["cubes"].as_array().unwrap().len(), world.walls.len());
    let mut sim = Sim::new(world, config).unwrap();
    sim.command(command_pattern(0));
    sim.step();
    sim.step();
    let spheres = first[record::SCENE]["entities"][0]["spheres"]
        .as_array()
        .unwrap()
        .clone();
    let obstacles = sim.obstacle_positions();
    assert!(!obstacles.is_empty());
    assert_eq!(
        spheres.len(),
        obstacles.len() + usize::from(sim.target_position().is_some())
    );
    for (sphere, p) in spheres.iter().zip(obstacles) {
        assert_eq!(sphere["pose"]["position"]["x"], json!(p.x));
        assert_eq!(sphere["pose"]["position"]["y"], json!(p.y));
    }
    // The first scan, beam by beam, as this crate's reader reads it.
    let scan = &own.scans().unwrap()[0];
    let ranges: Vec<serde_json::Value> = scan.ranges.iter().map(|&r| python_number(r)).collect();
    assert_eq!(first[record::SCAN]["ranges"], json!(ranges));
    assert!(ranges.contains(&json!("inf")) && ranges.contains(&json!("nan")));
    assert_eq!(first[record::SCAN]["header"]["frame_id"], "base_link");
    assert_eq!(
        first[record::SCAN]["angle_increment"],
        json!(scan.angle_increment)
    );
    // The first true pose and transform.
    let (stamp, truth) = own.poses(record::GROUND_TRUTH).unwrap()[0];
    let pose = &first[record::GROUND_TRUTH];
    assert_eq!(
        pose["header"]["stamp"],
        json!({"sec": 0, "nanosec": 50_000_000})
    );
    assert_eq!(stamp, 0.05);
    assert_eq!(pose["header"]["frame_id"], "map");
    assert_eq!(pose["pose"]["position"]["x"], json!(truth.position.x));
    assert_eq!(pose["pose"]["position"]["y"], json!(truth.position.y));
    let tf = &first[record::TF]["transforms"][0];
    assert_eq!(tf["child_frame_id"], "base_link");
    assert_eq!(tf["transform"]["translation"]["x"], json!(truth.position.x));
    assert_eq!(tf["transform"]["rotation"], pose["pose"]["orientation"]);
    assert_eq!(first[record::ODOM]["header"]["frame_id"], "odom");
    // The first command.
    let twist = &first[record::CMD_VEL]["twist"];
    assert_eq!(twist["linear"]["x"], json!(command_pattern(0).v));
    assert_eq!(twist["angular"]["z"], json!(command_pattern(0).omega));
    assert_eq!(
        first["/events/bt_status"]["data"],
        json!({"node": "Root", "status": "RUNNING"})
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
