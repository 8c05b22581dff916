//! Task 5 end to end: the seeded scenario (four to six waypoints, each in another area of
//! task 2's floor, and the obstacles' phases); the three implementations visit every
//! waypoint in the order of the tour they plan once, without a collision, evading the
//! moving obstacles they meet on the way (the evasions counted in the decision trace), and
//! after each evasion resume the tour at the waypoint they were driving to; they take the
//! same decisions; and an episode repeats bit for bit with its recording.

mod common;

use std::collections::BTreeSet;

use tasks::interface::Decision;
use tasks::runner::{RunOptions, RunResult};
use tasks::scenario::Scenario;
use tasks::t5_patrol::{Patrol, WAYPOINT_COUNT, domain};
use tasks::{Approach, Task};

/// The seeds the implementations are checked on here (the acceptance sweep is
/// `harness eval --task t5`): every one has evasions.
const SEEDS: [u64; 3] = [0, 7, 13];

/// The seeds on which the three must take the same decisions.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

/// How many evasions an episode's decision trace holds.
fn evasions(r: &RunResult) -> usize {
    let fired = |d: &&tasks::runner::TimedDecision| {
        matches!(&d.decision, Decision::Rule { fired: true, .. })
    };
    r.decisions.iter().filter(fired).count()
}

/// The waypoints of an episode's `goto` decisions, in order.
fn gotos(r: &RunResult) -> Vec<String> {
    let target = |d: &tasks::runner::TimedDecision| match &d.decision {
        Decision::Dispatch { args, .. } => args["target"].as_str().map(str::to_owned),
        _ => None,
    };
    r.decisions.iter().filter_map(target).collect()
}

#[test]
fn the_seed_places_the_waypoints_in_different_areas() {
    let mut counts = BTreeSet::new();
    let mut areas = BTreeSet::new();
    for seed in 0..20 {
        let scenario = Patrol::new(seed).unwrap();
        let world = scenario.world();
        let waypoints: Vec<_> = world
            .objects
            .iter()
            .filter(|o| o.kind == domain::WAYPOINT_KIND)
            .collect();
        assert!(WAYPOINT_COUNT.contains(&waypoints.len()), "seed {seed}");
        counts.insert(waypoints.len());
        let held: BTreeSet<&str> = waypoints
            .iter()
            .map(|w| {
                world
                    .area_at(&w.position)
                    .expect("in an area")
                    .name
                    .as_str()
            })
            .collect();
        assert_eq!(held.len(), waypoints.len(), "seed {seed}: {held:?}");
        areas.extend(held.iter().map(|a| a.to_string()));
        let known = scenario.knowledge().map.objects;
        assert_eq!(known.len(), waypoints.len(), "seed {seed}");
    }
    assert_eq!(counts.len(), 3, "{counts:?}");
    assert_eq!(areas.len(), 6, "{areas:?}");
}

#[test]
fn the_three_visit_every_waypoint_in_tour_order_and_resume_after_each_evasion() {
    for seed in SEEDS {
        let runs = common::the_three(Task::T5, seed);
        for r in &runs {
            let tag = format!("seed {seed} {}", r.approach);
            assert!(r.success, "{tag}: {:?}", r.reason);
            assert_eq!(r.collisions, 0, "{tag}");
            let order: Vec<String> =
                serde_json::from_value(r.metrics["visit_order"].clone()).expect("an order");
            assert!(WAYPOINT_COUNT.contains(&order.len()), "{tag}: {order:?}");
            assert_eq!(
                r.metrics["visit_order"], runs[1].metrics["visit_order"],
                "{tag}"
            );
            // The interruptions happen, and the tour resumes where it was: every goal is the
            // stop the tour had reached, so the goals without repeats are the visit order,
            // and each evasion is followed by the interrupted stop's goal again (or, between
            // two stops, the next one's).
            let n = evasions(r);
            assert!(n > 0, "{tag}: no evasion");
            let mut goals = gotos(r);
            assert!(goals.len() > order.len(), "{tag}: no goal sent again");
            goals.dedup();
            assert_eq!(goals, order, "{tag}");
            assert!(
                r.metrics["closest_approach"].as_f64().unwrap() > 0.0,
                "{tag}"
            );
        }
    }
}

#[test]
fn the_three_take_the_same_decisions() {
    let mut interrupted = 0;
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Task::T5, seed);
        interrupted += usize::from(evasions(&runs[1]) > 0);
        // The topic-service robot's commands reach it through `twist_mux`, which forwards
        // an input with the priority in the spin that delivered it: the evasion's and the
        // navigation's commands drive it in the same periods as the trees' (the evasion's
        // timeout is shorter than a period, so the navigation takes over in the first
        // period the evasion sends nothing, as the trees do when the rule stops firing).
        assert_eq!(
            common::partings(Task::T5, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
    }
    // Most tours meet an obstacle (18 of seeds 0..20): the decisions compared are not
    // only those of the tour.
    assert!(interrupted >= 15, "{interrupted} tours interrupted");
}

#[test]
fn an_episode_repeats_bit_for_bit_with_its_recording() {
    let options = RunOptions {
        record: true,
        ..RunOptions::default()
    };
    for (approach, stream) in [
        (Approach::StructuralBt, "/events/bt"),
        (Approach::TopicService, "/events/topics"),
    ] {
        let a = common::episode(Task::T5, approach, SEEDS[0], &options);
        let b = common::episode(Task::T5, approach, SEEDS[0], &options);
        assert!(a.success, "{approach}: {:?}", a.reason);
        assert_eq!(a.to_json(), b.to_json());
        let recording = a.recording.expect("a recording");
        let text = String::from_utf8_lossy(&recording);
        assert!(
            text.contains(stream)
                && text.contains("/events/problem")
                && text.contains("/events/decisions"),
            "{approach}"
        );
        assert!(recording == b.recording.expect("a recording"), "{approach}");
    }
}
