//! MCAP recording: identical bytes for identical episodes, read-back by this crate's reader
//! and by the official Python `mcap` library.

use std::io::Cursor;
use std::process::Command;

use serde_json::json;
use sim::bench::command_pattern;
use sim::record::{self, Recorder};
use sim::{LaserScan, Recording, RobotInterface, Sim, SimConfig, SimError, World};

fn record_episode(seed: u64, seconds: u64) -> Vec<u8> {
    let mut sim = Sim::new(World::builtin("t2").unwrap(), SimConfig::with_seed(seed)).unwrap();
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
    assert!((scans[0].angle_increment - std::f64::consts::TAU / 360.0).abs() < 1e-12);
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
    assert_eq!(scan_msg.schema, "foxglove.LaserScan");
    // The recorded scan matches what the simulator produced at the same time.
    let mut sim = Sim::new(World::builtin("t2").unwrap(), SimConfig::with_seed(5)).unwrap();
    sim.command(command_pattern(0));
    sim.step();
    sim.step();
    let mut live = sim.scan().clone();
    for r in &mut live.ranges {
        if r.is_finite() {
            *r = f64::from(*r as f32);
        }
    }
    assert_same_scan(&live, &scans[0]);
    let truth = rec.poses(record::GROUND_TRUTH).unwrap()[1];
    assert_eq!(truth.0, 0.1);
    assert!(truth.1.distance_to(&sim.true_pose()) < 1e-12);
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
    for (live, read) in live.iter_mut().zip(&scans) {
        dropped += live.ranges.iter().filter(|r| r.is_nan()).count();
        no_return += live.ranges.iter().filter(|r| **r == f64::INFINITY).count();
        // Ranges are recorded as 32-bit floats, stamps to the nanosecond.
        for r in &mut live.ranges {
            if r.is_finite() {
                *r = f64::from(*r as f32);
            }
        }
        live.stamp = (live.stamp * 1e9).round() / 1e9;
        assert_same_scan(live, read);
    }
    assert!(
        dropped > 0 && no_return > 0,
        "{dropped} dropouts, {no_return} no-returns"
    );
    // Foxglove sees both kinds as null; `dropped` tells them apart.
    let msg = &read.topic(record::SCAN).next().unwrap().data;
    let nulls = msg["ranges"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r.is_null())
        .count();
    let first = &live[0].ranges;
    assert_eq!(nulls, first.iter().filter(|r| !r.is_finite()).count());
    let nan_beams: Vec<usize> = (0..first.len()).filter(|&i| first[i].is_nan()).collect();
    assert_eq!(msg["dropped"], json!(nan_beams));
}

/// An MCAP file with the messages `data` on `topic`, at log times 1.5 s + i ns.
fn file_with(topic: &str, data: &[&[u8]]) -> Vec<u8> {
    let mut w = mcap::Writer::new(Cursor::new(Vec::new())).unwrap();
    let channel = w
        .add_channel(0, topic, "json", &std::collections::BTreeMap::new())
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

const GOOD_TWIST: &[u8] = br#"{"timestamp": {"sec": 1, "nsec": 0}, "v": 0.5, "omega": 0.0}"#;

#[test]
fn a_corrupt_message_is_an_error_naming_topic_index_and_time() {
    // A foreign scan (Foxglove's fields only) is not decoded into a made-up scan.
    let foreign = br#"{"timestamp": {"sec": 1, "nsec": 0}, "frame_id": "laser",
        "pose": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
        "start_angle": 0, "end_angle": 1, "ranges": [1.0, null], "intensities": []}"#;
    let rec = Recording::from_bytes(&file_with(record::SCAN, &[foreign])).unwrap();
    let e = rec.scans().unwrap_err();
    assert_decode_error(&e, 0, 1_500_000_000);
    let text = e.to_string();
    assert!(
        text.contains("/scan") && text.contains("1500000000") && text.contains("angle_increment"),
        "{text}"
    );
    // A field of the wrong type.
    let wrong_type = br#"{"timestamp": {"sec": 1, "nsec": 0}, "v": "fast", "omega": 0}"#;
    let rec =
        Recording::from_bytes(&file_with(record::CMD_VEL, &[GOOD_TWIST, wrong_type])).unwrap();
    let e = rec.commands().unwrap_err();
    assert_decode_error(&e, 1, 1_500_000_001);
    // A message that is not JSON at all fails when the file is read.
    let truncated = br#"{"timestamp": {"sec": 1, "#;
    let e =
        Recording::from_bytes(&file_with(record::CMD_VEL, &[GOOD_TWIST, truncated])).unwrap_err();
    assert_decode_error(&e, 1, 1_500_000_001);
    assert!(e.to_string().contains("/cmd_vel"), "{e}");
}

const PY_READER: &str = r#"
import json, sys
from collections import Counter
from mcap.reader import make_reader
with open(sys.argv[1], "rb") as f:
    reader = make_reader(f)
    counts = Counter()
    schemas = {}
    first_scan = None
    for schema, channel, message in reader.iter_messages():
        counts[channel.topic] += 1
        schemas[channel.topic] = schema.name
        if channel.topic == "/scan" and first_scan is None:
            first_scan = json.loads(message.data)
print(json.dumps({"counts": counts, "schemas": schemas, "beams": len(first_scan["ranges"])}))
"#;

#[test]
fn the_official_python_library_reads_the_file() {
    let python = pyvenv::python_with(&["mcap==1.6.0"]).unwrap_or_else(|e| panic!("{e}"));
    let dir = std::env::temp_dir().join(format!("sim-mcap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("episode.mcap");
    std::fs::write(&file, record_episode(6, 5)).unwrap();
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
        record::TF,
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
    assert_eq!(v["schemas"][record::SCAN], "foxglove.LaserScan");
    assert_eq!(v["schemas"][record::TF], "foxglove.FrameTransform");
    assert_eq!(v["schemas"][record::MAP], "foxglove.SceneUpdate");
    assert_eq!(v["beams"], 360);
    std::fs::remove_dir_all(&dir).unwrap();
}
