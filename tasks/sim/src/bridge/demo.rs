//! The ROS demo: the bridge and the wander node on one simulated robot for a given span of
//! simulated time, over either transport (over DDS paced at real time, so that outside ROS 2
//! peers on the same domain can watch it), counting the messages on every topic.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;
use std::time::{Duration, Instant};

use topic_service::{Executor, Transport};

use super::RosBridge;
use super::wander::{WanderNode, WanderStats};
use crate::error::SimError;
use crate::sim::{Sim, SimConfig};
use crate::world::World;

/// How long DDS discovery may take before the demo gives up.
const DISCOVERY_TIMEOUT: Duration = Duration::from_secs(20);

/// What to run.
#[derive(Debug, Clone, PartialEq)]
pub struct DemoConfig {
    /// The transport.
    pub transport: Transport,
    /// Simulated seconds to run.
    pub seconds: f64,
    /// The built-in world (`t1`..`t4`).
    pub world: String,
    /// The episode seed.
    pub seed: u64,
}

/// What happened.
#[derive(Debug, Clone, PartialEq)]
pub struct DemoReport {
    /// Simulated time at the end, seconds.
    pub sim_seconds: f64,
    /// Wall-clock time the run took, seconds.
    pub wall_seconds: f64,
    /// Messages published per topic (from the executor's traffic tap).
    pub published: BTreeMap<String, u64>,
    /// `/cmd_vel` messages the bridge received.
    pub commands_applied: u64,
    /// What the wander node saw and did.
    pub wander: WanderStats,
    /// Length of the robot's true path, metres.
    pub distance: f64,
}

/// Why the demo could not run.
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    /// The framework failed (DDS setup, discovery timeout, ...).
    #[error(transparent)]
    Ros(#[from] topic_service::Error),
    /// The simulator could not be set up.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The duration is not a positive number of seconds.
    #[error("the demo duration must be a positive number of seconds, not {0}")]
    Duration(f64),
}

/// Runs the demo.
pub fn run(config: &DemoConfig) -> Result<DemoReport, DemoError> {
    if !(config.seconds.is_finite() && config.seconds > 0.0) {
        return Err(DemoError::Duration(config.seconds));
    }
    let mut sim = Sim::new(
        World::builtin(&config.world)?,
        SimConfig::with_seed(config.seed),
    )?;
    let executor = Executor::new(config.transport.clone());
    let published = Rc::new(RefCell::new(BTreeMap::<String, u64>::new()));
    let counts = Rc::clone(&published);
    executor
        .set_tap(move |record| *counts.borrow_mut().entry(record.topic.clone()).or_default() += 1);

    let bridge = RosBridge::new(&executor)?;
    let wander = WanderNode::new(&executor)?;
    let over_dds = !executor.is_in_process();
    if over_dds {
        bridge.wait_for_subscribers(1, DISCOVERY_TIMEOUT)?;
        wander.wait_for_bridge(DISCOVERY_TIMEOUT)?;
    }

    let dt = sim.params().dt();
    let steps = (config.seconds / dt).ceil() as u64;
    let started = Instant::now();
    bridge.publish_all(&sim)?;
    let mut distance = 0.0;
    let mut last = sim.true_pose();
    for step in 1..=steps {
        bridge.step(&mut sim)?;
        if over_dds {
            let deadline = started + Duration::from_secs_f64(dt * step as f64);
            while let Some(left) = deadline.checked_duration_since(Instant::now()) {
                executor.spin_once(left)?;
            }
        } else {
            executor.spin_some(usize::MAX)?;
        }
        let now = sim.true_pose();
        distance += now.distance_to(&last);
        last = now;
    }
    executor.clear_tap();
    let published = published.borrow().clone();
    Ok(DemoReport {
        sim_seconds: sim.time(),
        wall_seconds: started.elapsed().as_secs_f64(),
        published,
        commands_applied: bridge.commands_received(),
        wander: wander.stats(),
        distance,
    })
}

#[cfg(test)]
mod tests {
    use test_support::netns;
    use topic_service::DdsOptions;

    use super::*;

    #[test]
    fn the_in_process_demo_moves_the_robot_at_the_documented_rates() {
        let config = DemoConfig {
            transport: Transport::InProcess,
            seconds: 10.0,
            world: "t1".into(),
            seed: 7,
        };
        let report = run(&config).unwrap();
        assert!((report.sim_seconds - 10.0).abs() < 1e-9);
        // Rates over 10 s (plus the initial sample): clock 20 Hz, scan 10 Hz, odom 20 Hz.
        assert_eq!(report.published["/clock"], 201);
        assert_eq!(report.published["/scan"], 101);
        assert_eq!(report.published["/odom"], 201);
        assert_eq!(report.published["/camera/detections"], 101);
        // The wander node decides at 10 Hz of simulated time and the bridge applies it all.
        assert_eq!(report.wander.scans, 101);
        assert!(
            (99..=100).contains(&report.published["/cmd_vel"]),
            "{report:?}"
        );
        assert_eq!(report.commands_applied, report.published["/cmd_vel"]);
        assert!(report.distance > 1.0, "the robot should move: {report:?}");
        assert_eq!(
            run(&config).unwrap().distance,
            report.distance,
            "in-process runs repeat exactly"
        );
        assert!(matches!(
            run(&DemoConfig {
                seconds: -1.0,
                ..config
            }),
            Err(DemoError::Duration(_))
        ));
    }

    #[test]
    fn the_demo_runs_over_dds_in_a_private_network() {
        const NAME: &str = "bridge::demo::tests::the_demo_runs_over_dds_in_a_private_network";
        if !netns::is_inside() {
            let run = netns::run_test_inside(NAME, Duration::from_secs(90)).unwrap();
            assert!(
                run.passed(),
                "inside `unshare -n`:\n{}\n{}",
                run.stdout,
                run.stderr
            );
            return;
        }
        let config = DemoConfig {
            transport: Transport::Dds(DdsOptions::loopback(31)),
            seconds: 3.0,
            world: "t1".into(),
            seed: 7,
        };
        let report = run(&config).unwrap();
        assert!(
            report.wall_seconds >= 3.0,
            "DDS runs are paced at real time: {report:?}"
        );
        assert_eq!(report.published["/scan"], 31);
        assert_eq!(report.published["/clock"], 61);
        // Over loopback DDS the wander node hears the scans and its commands drive the robot.
        assert!(report.wander.scans >= 25, "{report:?}");
        assert!(report.commands_applied >= 20, "{report:?}");
        assert!(report.distance > 0.2, "{report:?}");
    }
}
