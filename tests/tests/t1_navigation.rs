//! Task 1 end to end: the implementations take the same decisions seed by seed (the same
//! tour, the same goals in the same order, at the same times within one control period),
//! an episode repeats bit for bit with its recording, and injected faults are survived or
//! end the episode with a clear reason, never a panic.

mod common;

use sim::{Fault, FaultKind, FaultPlan};
use tasks::interface::Decision;
use tasks::runner::RunOptions;
use tasks::{Approach, Task};

/// The seeds checked here (the full acceptance sweep is `harness eval --task t1`).
const SEEDS: [u64; 2] = [3, 11];

/// The seeds on which the three must take the same decisions.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

#[test]
fn the_implementations_succeed_and_agree_on_the_visit_order() {
    for seed in SEEDS {
        let results = common::the_three(Task::T1, seed);
        for r in &results {
            assert!(r.success, "seed {seed} {}: {:?}", r.approach, r.reason);
            assert_eq!(r.collisions, 0, "seed {seed} {}", r.approach);
            let driven = r.metrics["path_length"].as_f64().unwrap();
            let optimal = r.metrics["optimal_tour_length"].as_f64().unwrap();
            assert!(
                driven > 0.8 * optimal && driven < 1.3 * optimal,
                "seed {seed} {}: drove {driven:.1} m for a {optimal:.1} m tour",
                r.approach
            );
        }
        let order = &results[0].metrics["visit_order"];
        assert_eq!(order.as_array().map(Vec::len), Some(5), "seed {seed}");
        for r in &results[1..] {
            assert_eq!(
                &r.metrics["visit_order"], order,
                "seed {seed} {}",
                r.approach
            );
        }
    }
}

#[test]
fn the_three_take_the_same_decisions() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Task::T1, seed);
        for r in &runs {
            assert!(r.success, "seed {seed} {}: {:?}", r.approach, r.reason);
            let goals = r
                .decisions
                .iter()
                .filter(|d| matches!(d.decision, Decision::Dispatch { .. }))
                .count();
            assert_eq!(goals, 5, "seed {seed} {}: one goal per target", r.approach);
        }
        // The classical tree starts the next goal in the tick its predecessor arrives, as
        // the dispatcher does in the spin its result comes in: the same times. A P-A/S
        // structure executes one plan step per tick: it starts the next goal on the tick
        // after the previous one succeeded, so the structural-bt robot starts each leg one
        // control period later than the others and drives it a little differently; the lag
        // this builds up is bounded by `tasks::decision_lag` (1.1 s at most on seeds 0..20,
        // docs/results.md).
        assert_eq!(
            common::partings(Task::T1, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
    }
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
        let a = common::episode(Task::T1, approach, SEEDS[0], &options);
        let b = common::episode(Task::T1, approach, SEEDS[0], &options);
        assert_eq!(a.to_json(), b.to_json());
        let recording = a.recording.expect("a recording");
        assert!(recording.len() > 100_000, "{} bytes", recording.len());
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

#[test]
fn a_stalled_actuator_is_survived_and_a_blocked_door_ends_with_a_reason() {
    let fault = |kind, start, duration| RunOptions {
        faults: FaultPlan {
            faults: vec![Fault {
                kind,
                start,
                duration,
            }],
        },
        ..RunOptions::default()
    };
    let stalled = common::episode(
        Task::T1,
        Approach::ClassicalBt,
        SEEDS[0],
        &fault(FaultKind::ActuatorStall, 5.0, 4.0),
    );
    assert!(stalled.success, "{:?}", stalled.reason);
    // Every door blocked for good: the tour that needs one cannot be driven.
    let mut faults = Vec::new();
    for door in ["door_nw", "door_n", "door_ne", "door_sw", "door_se"] {
        faults.push(Fault {
            kind: FaultKind::BlockedPassage(door.to_owned()),
            start: 0.0,
            duration: f64::INFINITY,
        });
    }
    let options = RunOptions {
        faults: FaultPlan { faults },
        ..RunOptions::default()
    };
    let blocked = common::episode(Task::T1, Approach::StructuralBt, SEEDS[0], &options);
    assert!(!blocked.success);
    let reason = blocked.reason.expect("a reason");
    assert!(reason.contains("time limit"), "{reason}");
    assert!(
        blocked.collisions > 0 && reason.contains("collision"),
        "{reason}"
    );
}
