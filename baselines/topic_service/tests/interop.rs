//! Interoperability with an independent DDS implementation: a Cyclone DDS peer (PyPI
//! `cyclonedds`, in the shared test venv) receives `sensor_msgs/msg/LaserScan` from this
//! crate and decodes the same field values, and a `std_msgs/msg/String` it writes arrives
//! here. Loopback only, inside a private network namespace.

mod common;

use std::cell::RefCell;
use std::path::Path;
use std::process::{Command, Stdio};
use std::rc::Rc;
use std::time::{Duration, Instant};

use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::sensor_msgs::LaserScan;
use topic_service::msg::std_msgs::{Header, String as RosString};
use topic_service::{DdsOptions, Executor, Qos, Transport};

/// The Cyclone DDS release the peer uses (a CPython 3.11 wheel exists for it).
const CYCLONEDDS: &str = "cyclonedds==11.0.1";
const DOMAIN: u16 = 23;
const LIMIT: Duration = Duration::from_secs(60);

/// Cyclone DDS on loopback only, without multicast, finding peers by unicast to
/// 127.0.0.1. RustDDS announces itself on loopback only to participant indices 0-11, so
/// Cyclone's automatic participant index must stay within them.
const CYCLONE_CONFIG: &str = "<CycloneDDS><Domain Id='any'><General><Interfaces>\
    <NetworkInterface address='127.0.0.1' multicast='false'/></Interfaces>\
    <AllowMulticast>false</AllowMulticast></General><Discovery>\
    <ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>11</MaxAutoParticipantIndex>\
    <Peers><Peer address='127.0.0.1'/></Peers></Discovery></Domain></CycloneDDS>";

/// The scan published with stamp `i`: every field set, values that survive f32.
fn scan(i: i32, frame_id: &str) -> LaserScan {
    LaserScan {
        header: Header {
            stamp: Time {
                sec: i,
                nanosec: 250_000_000,
            },
            frame_id: frame_id.into(),
        },
        angle_min: -1.5,
        angle_max: 1.5,
        angle_increment: 0.75,
        time_increment: 0.001,
        scan_time: 0.1,
        range_min: 0.05,
        range_max: 12.0,
        ranges: vec![0.5 * i as f32, 1.25, 2.5, 11.75, 0.125],
        intensities: vec![100.0, 200.5],
    }
}

/// The scan as the peer printed it (one JSON line).
fn decoded(line: &str) -> LaserScan {
    let v: serde_json::Value =
        serde_json::from_str(line).unwrap_or_else(|e| panic!("peer printed {line:?}: {e}"));
    let f = |key: &str| {
        v[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing in {line}")) as f32
    };
    let list = |key: &str| -> Vec<f32> {
        v[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key} missing in {line}"))
            .iter()
            .map(|x| x.as_f64().unwrap() as f32)
            .collect()
    };
    LaserScan {
        header: Header {
            stamp: Time {
                sec: v["sec"].as_i64().unwrap() as i32,
                nanosec: v["nanosec"].as_u64().unwrap() as u32,
            },
            frame_id: v["frame_id"].as_str().unwrap().to_owned(),
        },
        angle_min: f("angle_min"),
        angle_max: f("angle_max"),
        angle_increment: f("angle_increment"),
        time_increment: f("time_increment"),
        scan_time: f("scan_time"),
        range_min: f("range_min"),
        range_max: f("range_max"),
        ranges: list("ranges"),
        intensities: list("intensities"),
    }
}

#[test]
fn a_cyclone_dds_peer_reads_our_scans_and_we_read_its_string() {
    // Installed before entering the namespace, where the package registry is unreachable.
    let python = test_support::pyvenv::python_with(&[CYCLONEDDS]).unwrap_or_else(|e| panic!("{e}"));
    if !common::in_private_network("a_cyclone_dds_peer_reads_our_scans_and_we_read_its_string") {
        return;
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cyclone_peer.py");

    let executor = Executor::new(Transport::Dds(DdsOptions::loopback(DOMAIN)));
    let node = executor.create_node("scanner").unwrap();
    let publisher = node
        .create_publisher::<LaserScan>("scan", Qos::keep_last(10))
        .unwrap();
    let heard = Rc::new(RefCell::new(Vec::new()));
    let sink = Rc::clone(&heard);
    let _subscription = node
        .create_subscription("from_cyclone", Qos::keep_last(10), move |m: &RosString| {
            sink.borrow_mut().push(m.data.clone())
        })
        .unwrap();

    let peer = Command::new(&python)
        .arg(&script)
        .args([DOMAIN.to_string(), LIMIT.as_secs().to_string()])
        .env("CYCLONEDDS_URI", CYCLONE_CONFIG)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the Cyclone DDS peer");
    publisher.wait_for_subscriptions(1, LIMIT).unwrap();

    // Publish a scan every 50 ms until the peer exits; after its string arrives, say so in
    // the frame id, which is what the peer waits for.
    let started = Instant::now();
    let mut peer = Some(peer);
    let mut i = 0;
    let output = loop {
        let frame = if heard.borrow().is_empty() {
            "laser"
        } else {
            "laser_ack"
        };
        publisher.publish(&scan(i, frame)).unwrap();
        i += 1;
        executor.spin_for(Duration::from_millis(50)).unwrap();
        let child = peer.as_mut().unwrap();
        if child.try_wait().unwrap().is_some() || started.elapsed() > LIMIT {
            break common::wait_with_limit(
                peer.take().unwrap(),
                Duration::from_secs(5),
                "the Cyclone DDS peer",
            );
        }
    };
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the Cyclone DDS peer failed ({}):\n{stdout}\n{stderr}",
        output.status
    );

    assert!(
        heard.borrow().iter().any(|m| m == "hello from cyclone"),
        "nothing from Cyclone: {:?}",
        heard.borrow()
    );
    let received: Vec<LaserScan> = stdout.lines().map(decoded).collect();
    assert!(received.len() >= 3, "{stdout}");
    for scan_seen in &received {
        let sent = scan(scan_seen.header.stamp.sec, &scan_seen.header.frame_id);
        assert_eq!(*scan_seen, sent, "Cyclone decoded a different scan");
    }
}
