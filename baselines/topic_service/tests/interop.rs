//! Interoperability with an independent DDS implementation: a Cyclone DDS peer (PyPI
//! `cyclonedds`, in the shared test venv) receives `sensor_msgs/msg/LaserScan` from this
//! crate and decodes the same field values, and a `std_msgs/msg/String` it writes arrives
//! here; and it sees an action's services and topics under ROS 2's names and types and
//! decodes its feedback. Loopback only, inside a private network namespace.

mod common;

use std::cell::RefCell;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::rc::Rc;
use std::time::{Duration, Instant};

use topic_service::action::{CancelResponse, GoalResponse, SendGoalOptions, ServerGoalHandle};
use topic_service::msg::builtin_interfaces::Time;
use topic_service::msg::example_interfaces::{Fibonacci, FibonacciFeedback, FibonacciGoal};
use topic_service::msg::sensor_msgs::LaserScan;
use topic_service::msg::std_msgs::{Header, String as RosString};
use topic_service::{DdsOptions, Executor, Qos, Transport};

/// The Cyclone DDS release the peer uses (a CPython 3.11 wheel exists for it).
const CYCLONEDDS: &str = "cyclonedds==11.0.1";
const DOMAIN: u16 = 23;
const ACTION_DOMAIN: u16 = 24;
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

/// Starts `tests/cyclone_peer.py` in `mode` on `domain`, with its output piped.
fn start_peer(python: &Path, domain: u16, mode: &str) -> Child {
    Command::new(python)
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cyclone_peer.py"))
        .args([&domain.to_string(), &LIMIT.as_secs().to_string(), mode])
        .env("CYCLONEDDS_URI", CYCLONE_CONFIG)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the Cyclone DDS peer")
}

#[test]
fn a_cyclone_dds_peer_reads_our_scans_and_we_read_its_string() {
    // Installed before entering the namespace, where the package registry is unreachable.
    let python = test_support::pyvenv::python_with(&[CYCLONEDDS]).unwrap_or_else(|e| panic!("{e}"));
    if !common::in_private_network("a_cyclone_dds_peer_reads_our_scans_and_we_read_its_string") {
        return;
    }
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

    let peer = start_peer(&python, DOMAIN, "scan");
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

/// The first `n` Fibonacci numbers.
fn fibonacci(n: usize) -> Vec<i32> {
    let mut sequence = vec![0, 1];
    while sequence.len() < n {
        sequence.push(sequence[sequence.len() - 1] + sequence[sequence.len() - 2]);
    }
    sequence.truncate(n);
    sequence
}

#[test]
fn a_cyclone_dds_peer_sees_our_action_and_decodes_its_feedback() {
    let python = test_support::pyvenv::python_with(&[CYCLONEDDS]).unwrap_or_else(|e| panic!("{e}"));
    if !common::in_private_network("a_cyclone_dds_peer_sees_our_action_and_decodes_its_feedback") {
        return;
    }
    let executor = Executor::new(Transport::Dds(DdsOptions::loopback(ACTION_DOMAIN)));
    let server_node = executor.create_node("fibonacci_server").unwrap();
    let kept: Rc<RefCell<Option<ServerGoalHandle<Fibonacci>>>> = Rc::default();
    let keep = Rc::clone(&kept);
    let _server = server_node
        .create_action_server::<Fibonacci>(
            "fibonacci",
            |_, _| GoalResponse::AcceptAndExecute,
            |_| CancelResponse::Accept,
            move |handle| *keep.borrow_mut() = Some(handle),
        )
        .unwrap();
    let client = executor
        .create_node("fibonacci_client")
        .unwrap()
        .create_action_client::<Fibonacci>("fibonacci")
        .unwrap();
    client.wait_for_action_server(LIMIT).unwrap();
    let goal = client
        .async_send_goal(&FibonacciGoal { order: 40 }, SendGoalOptions::new())
        .unwrap();
    let handle = executor
        .spin_until_future_complete(&goal, LIMIT)
        .unwrap()
        .unwrap();
    let server_goal = kept.borrow().clone().unwrap();

    let mut peer = start_peer(&python, ACTION_DOMAIN, "action");
    // Publish feedback every 50 ms until the peer has seen enough and exits.
    let started = Instant::now();
    let mut i = 0;
    while peer.try_wait().unwrap().is_none() && started.elapsed() < LIMIT {
        let feedback = FibonacciFeedback {
            sequence: fibonacci(2 + i % 20),
        };
        server_goal.publish_feedback(&feedback).unwrap();
        i += 1;
        executor.spin_for(Duration::from_millis(50)).unwrap();
    }
    let output = common::wait_with_limit(peer, Duration::from_secs(5), "the Cyclone DDS peer");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the Cyclone DDS peer failed ({}):\n{stdout}\n{stderr}",
        output.status
    );

    let lines: Vec<serde_json::Value> = stdout
        .lines()
        .map(|line| serde_json::from_str(line).unwrap_or_else(|e| panic!("{line:?}: {e}")))
        .collect();
    let goal_id: Vec<u64> = handle
        .goal_id()
        .uuid
        .iter()
        .map(|&b| u64::from(b))
        .collect();
    let feedback: Vec<&serde_json::Value> =
        lines.iter().filter(|l| l["kind"] == "feedback").collect();
    assert!(feedback.len() >= 3, "{stdout}");
    for message in feedback {
        let ids: Vec<u64> = message["goal_id"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b.as_u64().unwrap())
            .collect();
        assert_eq!(ids, goal_id, "Cyclone decoded another goal id");
        let sequence: Vec<i32> = message["sequence"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_i64().unwrap() as i32)
            .collect();
        assert_eq!(
            sequence,
            fibonacci(sequence.len()),
            "Cyclone decoded {sequence:?}"
        );
    }
    // The latched status has the goal, executing.
    let status = lines
        .iter()
        .find(|l| l["kind"] == "status")
        .unwrap_or_else(|| panic!("no status: {stdout}"));
    assert_eq!(status["status"][0][1], 2, "{status}");

    let endpoints = lines.iter().find(|l| l["kind"] == "endpoints").unwrap();
    let seen: Vec<(String, String)> = endpoints["endpoints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|pair| {
            (
                pair[0].as_str().unwrap().to_owned(),
                pair[1].as_str().unwrap().to_owned(),
            )
        })
        .collect();
    let ros2 = |topic: &str, type_name: &str| (topic.to_owned(), type_name.to_owned());
    assert_eq!(
        seen,
        [
            ros2(
                "rq/fibonacci/_action/cancel_goalRequest",
                "action_msgs::srv::dds_::CancelGoal_Request_"
            ),
            ros2(
                "rq/fibonacci/_action/get_resultRequest",
                "example_interfaces::action::dds_::Fibonacci_GetResult_Request_"
            ),
            ros2(
                "rq/fibonacci/_action/send_goalRequest",
                "example_interfaces::action::dds_::Fibonacci_SendGoal_Request_"
            ),
            ros2(
                "rr/fibonacci/_action/cancel_goalReply",
                "action_msgs::srv::dds_::CancelGoal_Response_"
            ),
            ros2(
                "rr/fibonacci/_action/get_resultReply",
                "example_interfaces::action::dds_::Fibonacci_GetResult_Response_"
            ),
            ros2(
                "rr/fibonacci/_action/send_goalReply",
                "example_interfaces::action::dds_::Fibonacci_SendGoal_Response_"
            ),
            ros2(
                "rt/fibonacci/_action/feedback",
                "example_interfaces::action::dds_::Fibonacci_FeedbackMessage_"
            ),
            ros2(
                "rt/fibonacci/_action/status",
                "action_msgs::msg::dds_::GoalStatusArray_"
            ),
        ]
    );
}
