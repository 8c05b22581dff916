//! Task 2 end to end: the seeded scenario (obstacle phases, a target out of sight from the
//! start, in different rooms across seeds), and world t2's promise that a robot that
//! reacts in time can avoid every moving obstacle. A pilot controller built from
//! `planning::skills` (flee along the free corridor away from any laser return nearer
//! than 0.8 m, wherever it is; approach the target when the camera recognizes it;
//! otherwise a seeded wander) plays the scenario; the collisions it meets are the ones the
//! world forces. The full 50-seed pilot whose figures task 2's scenario documents is
//! `cargo test -p tests --test t2_searching -- --ignored --nocapture`.

use std::collections::BTreeSet;
use std::f64::consts::PI;

use planning::skills::angles::wrap_angle;
use planning::skills::approach::{ApproachParams, ApproachStatus, Detection, approach};
use planning::skills::command::{SpeedLimits, VelocityCommand};
use planning::skills::free_direction::Corridor;
use planning::skills::obstacle::ObstacleDetector;
use planning::skills::scan::LaserScan;
use planning::skills::wander::{Wander, WanderParams};
use sim::{RobotInterface, Sim, Twist};
use tasks::scenario::Scenario;
use tasks::t2_searching::{REACH_DISTANCE, Searching};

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
