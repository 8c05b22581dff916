//! MCAP recording: identical bytes for identical episodes, read-back by this crate's reader
//! and by the official Python `mcap` library.

use std::io::Cursor;
use std::process::Command;

use serde_json::json;
use sim::bench::command_pattern;
use sim::record::{self, Recorder};
use sim::{Recording, RobotInterface, Sim, SimConfig, World};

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
    assert_eq!(rec.commands().len(), 100);
    assert_eq!(rec.commands()[25].1, command_pattern(25));
    let scans = rec.scans();
    assert_eq!(scans.len(), 100);
    assert_eq!(scans[0].ranges.len(), 360);
    assert!((scans[0].angle_increment - std::f64::consts::TAU / 360.0).abs() < 1e-12);
    assert_eq!(rec.poses(record::GROUND_TRUTH).len(), 200);
    assert_eq!(rec.poses(record::POSE).len(), 200);
    assert_eq!(rec.detections().unwrap().len(), 100);
    assert_eq!(rec.events("bt_status").len(), 10);
    assert_eq!(rec.events("bt_status")[1].0, 1.0);
    assert_eq!(rec.topic(record::MAP).count(), 1);
    let scan_msg = rec.topic(record::SCAN).next().unwrap();
    assert_eq!(scan_msg.schema, "foxglove.LaserScan");
    // The recorded scan matches what the simulator produced at the same time.
    let mut sim = Sim::new(World::builtin("t2").unwrap(), SimConfig::with_seed(5)).unwrap();
    sim.command(command_pattern(0));
    sim.step();
    sim.step();
    let live = sim.scan();
    for (a, b) in live.ranges.iter().zip(&scans[0].ranges) {
        assert!(
            *a as f32 == *b as f32 || (!a.is_finite() && b.is_nan()),
            "{a} vs {b}"
        );
    }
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
