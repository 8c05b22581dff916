//! Task 2 end to end: the seeded scenario (obstacle phases, a target out of sight from the
//! start, in different rooms across seeds); the three implementations find and reach the
//! target without a collision and take the same decisions (the same rules fire and release
//! in the same order, within one control period), an episode repeats bit for bit with its
//! recording, and a laser dropout burst stops the robot instead of letting it drive blind,
//! and the search resumes after it; and world t2's
//! promise that a robot that reacts in time can avoid every moving obstacle. A pilot controller built from
//! `planning::skills` (flee along the free corridor away from any laser return nearer
//! than 0.8 m, wherever it is; approach the target when the camera recognizes it;
//! otherwise a seeded wander) plays the scenario; the collisions it meets are the ones the
//! world forces. The full 50-seed pilot whose figures task 2's scenario documents is
//! `cargo test -p tests --test t2_searching -- --ignored --nocapture`.

mod common;

use std::collections::BTreeSet;
use std::f64::consts::PI;

use planning::skills::angles::wrap_angle;
use planning::skills::approach::{ApproachParams, ApproachStatus, Detection, approach};
use planning::skills::command::{SpeedLimits, VelocityCommand};
use planning::skills::free_direction::Corridor;
use planning::skills::obstacle::ObstacleDetector;
use planning::skills::scan::LaserScan;
use planning::skills::wander::{Wander, WanderParams};
use sim::{Fault, FaultKind, FaultPlan, RobotInterface, Sim, Twist};
use tasks::runner::RunOptions;
use tasks::scenario::Scenario;
use tasks::t2_searching::{REACH_DISTANCE, Searching};
use tasks::{Approach, Task};

/// The seeds the implementations are checked on here (the acceptance sweep is
/// `harness eval --task t2`): targets in three different rooms.
const SEEDS: [u64; 3] = [5, 11, 1];

/// The seeds on which the three must take the same decisions.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

#[test]
fn the_three_take_the_same_decisions() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Task::T2, seed);
        assert!(!runs[1].decisions.is_empty(), "seed {seed}");
        // The topic-service nodes read the scan from its `sensor_msgs/LaserScan`, the trees
        // from the simulator: the same numbers, since the simulator's laser reports them in
        // the message's f32 (docs/results.md, issue 29, "t5's decision agreement").
        assert_eq!(
            common::partings(Task::T2, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
    }
}

#[test]
fn the_three_implementations_find_and_reach_the_target() {
    let mut rooms = BTreeSet::new();
    for seed in SEEDS {
        for approach in Approach::ALL {
            let r = common::episode(Task::T2, approach, seed, &RunOptions::default());
            assert!(r.success, "seed {seed} {approach}: {:?}", r.reason);
            assert_eq!(r.collisions, 0, "seed {seed} {approach}");
            let m = &r.metrics;
            let sighted = m["time_to_first_sighting"].as_f64().expect("a sighting");
            let reached = m["time_to_reach"].as_f64().expect("reached");
            assert!(
                sighted < reached && reached <= r.sim_time,
                "seed {seed} {approach}: {m}"
            );
            assert!(
                m["closest_approach"].as_f64().unwrap() > 0.0,
                "seed {seed} {approach}: {m}"
            );
            rooms.insert(m["target_room"].to_string());
        }
    }
    assert_eq!(rooms.len(), SEEDS.len(), "{rooms:?}");
}

#[test]
fn an_episode_repeats_bit_for_bit_with_its_recording() {
    let options = RunOptions {
        record: true,
        ..RunOptions::default()
    };
    for (approach, stream) in [
        (Approach::ClassicalBt, "/events/bt"),
        (Approach::TopicService, "/events/topics"),
    ] {
        let a = common::episode(Task::T2, approach, SEEDS[0], &options);
        let b = common::episode(Task::T2, approach, SEEDS[0], &options);
        assert!(a.success, "{approach}: {:?}", a.reason);
        assert_eq!(a.to_json(), b.to_json());
        let recording = a.recording.expect("a recording");
        assert!(
            String::from_utf8_lossy(&recording).contains(stream),
            "{approach}"
        );
        assert!(recording == b.recording.expect("a recording"), "{approach}");
    }
}

#[test]
fn a_laser_dropout_burst_stops_the_robot_until_the_laser_is_back() {
    // The laser reports nothing from 10 s to 16 s.
    let (start, duration) = (10.0, 6.0);
    let options = RunOptions {
        trace: true,
        faults: FaultPlan {
            faults: vec![Fault {
                kind: FaultKind::LaserDropout,
                start,
                duration,
            }],
        },
        ..RunOptions::default()
    };
    for approach in [Approach::TopicService, Approach::StructuralBt] {
        let r = common::episode(Task::T2, approach, SEEDS[0], &options);
        assert_eq!(r.collisions, 0, "{approach}");
        assert!(r.success, "{approach}: {:?}", r.reason);
        // The trace has one position per physics step (20 Hz). Half a second after the
        // burst began the robot has braked; it stays put until the burst ends.
        let robot = r.trace.expect("a trace").robot;
        let at = |t: f64| robot[(t * 20.0).round() as usize];
        let blind = nalgebra::distance(&at(start + 0.5), &at(start + duration));
        assert!(blind < 0.01, "{approach} drove {blind:.3} m blind");
        let before = nalgebra::distance(&at(start - 5.0), &at(start));
        assert!(
            before > 0.5,
            "{approach} was not driving before the burst: {before:.3} m"
        );
        let after = nalgebra::distance(&at(start + duration), &at(start + duration + 3.0));
        assert!(
            after > 0.3,
            "{approach} did not drive on after the burst: {after:.3} m"
        );
    }
}

/// Control period, seconds.
const DT: f64 = 0.1;

/// The pilot's obstacle detector: any return within this range, wherever it is.
const DETECTOR: ObstacleDetector = ObstacleDetector {
    half_width: PI,
    trigger_distance: 0.8,
};

/// The free corridor the pilot flees along.
const CORRIDOR: Corridor = Corridor {
    length: 1.0,
    half_width: 0.3,
};

/// The pilot's approach to a recognized target.
const APPROACH: ApproachParams = ApproachParams {
    reach_distance: 0.4,
    linear_gain: 0.8,
    angular_gain: 1.5,
    align_angle: 0.6,
    limits: SpeedLimits {
        max_linear: 0.35,
        max_angular: 1.5,
    },
};

/// What one pilot episode met.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Outcome {
    collisions: u32,
    reached: Option<f64>,
}

/// Plays the scenario of `seed` with the pilot for at most `seconds`, until the robot's
/// true centre is within the reach distance of the target.
fn pilot(seed: u64, seconds: f64) -> Outcome {
    let scenario = Searching::new(seed).unwrap();
    let mut sim = Sim::new(scenario.world().clone(), scenario.config()).unwrap();
    let mut wander = Wander::new(
        seed,
        WanderParams {
            cruise_speed: 0.3,
            max_turn_rate: 0.8,
            min_hold: 1.0,
            max_hold: 4.0,
        },
    )
    .unwrap();
    while sim.time() < seconds {
        sim.step_control();
        if nalgebra::distance(&sim.true_pose().position, &scenario.target()) <= REACH_DISTANCE {
            return Outcome {
                collisions: sim.collisions(),
                reached: Some(sim.time()),
            };
        }
        let s = sim.scan();
        let scan = LaserScan {
            angle_min: s.angle_min,
            angle_increment: s.angle_increment,
            range_min: s.range_min,
            range_max: s.range_max,
            ranges: s.ranges.clone(),
        };
        let seen = sim
            .detections()
            .items
            .iter()
            .find(|d| d.label == "target")
            .map(|d| Detection {
                bearing: d.bearing,
                distance: d.distance,
            });
        let cmd = match (DETECTOR.detect(&scan), seen) {
            (Some(near), _) => {
                let away = wrap_angle(near.bearing + PI);
                let heading = CORRIDOR.select(&scan, away).unwrap_or(away);
                let linear = if heading.abs() < 0.8 { 0.45 } else { 0.0 };
                VelocityCommand::new(linear, (3.0 * heading).clamp(-1.5, 1.5))
            }
            (None, Some(target)) => match approach(&target, &APPROACH) {
                ApproachStatus::Driving(cmd) => cmd,
                ApproachStatus::Reached => VelocityCommand::STOP,
            },
            (None, None) => wander.step(DT),
        };
        sim.command(Twist::new(cmd.linear, cmd.angular));
    }
    Outcome {
        collisions: sim.collisions(),
        reached: None,
    }
}

#[test]
fn the_seed_places_the_target_out_of_sight_in_varying_rooms() {
    let mut rooms = BTreeSet::new();
    let mut phases = BTreeSet::new();
    for seed in 0..20 {
        let scenario = Searching::new(seed).unwrap();
        let world = scenario.world();
        let sim = Sim::new(world.clone(), scenario.config()).unwrap();
        let target = scenario.target();
        assert!(
            !sim.line_of_sight(world.robot_start.position, target),
            "seed {seed}: the target at {target} is visible from the start"
        );
        let room = scenario.target_room().unwrap();
        assert!(room.starts_with("room_"), "seed {seed}: {room}");
        rooms.insert(room.to_owned());
        assert!(world.obstacles.len() >= 3);
        phases.insert(format!(
            "{:?}",
            world.obstacles.iter().map(|o| o.phase).collect::<Vec<_>>()
        ));
        assert!(scenario.knowledge().map.objects.is_empty(), "seed {seed}");
    }
    assert!(rooms.len() >= 4, "rooms {rooms:?}");
    assert_eq!(phases.len(), 20, "the seed must vary the obstacles' phases");
}

#[test]
fn a_reactive_pilot_meets_no_collision_on_a_few_seeds() {
    for seed in [0, 1, 2] {
        assert_eq!(pilot(seed, 150.0).collisions, 0, "seed {seed}");
    }
}

/// The pilot of task 2's scenario docs: 50 seeds of up to 600 s each.
#[test]
#[ignore = "the 50-seed pilot, minutes; run with -- --ignored --nocapture"]
fn a_reactive_pilot_over_50_seeds() {
    let outcomes: Vec<(u64, Outcome)> = (0..50).map(|seed| (seed, pilot(seed, 600.0))).collect();
    let collided: Vec<(u64, u32)> = outcomes
        .iter()
        .filter(|(_, o)| o.collisions > 0)
        .map(|(s, o)| (*s, o.collisions))
        .collect();
    let mut times: Vec<f64> = outcomes.iter().filter_map(|(_, o)| o.reached).collect();
    times.sort_by(f64::total_cmp);
    let unreached: Vec<u64> = outcomes
        .iter()
        .filter(|(_, o)| o.reached.is_none())
        .map(|(s, _)| *s)
        .collect();
    println!("seeds with collisions (seed, events): {collided:?}");
    println!("not reached in 600 s: {unreached:?}");
    if let (Some(first), Some(last)) = (times.first(), times.last()) {
        println!(
            "reached on {} seeds, from {first:.0} s to {last:.0} s, median {:.0} s",
            times.len(),
            times[times.len() / 2]
        );
    }
    assert!(collided.is_empty());
}
