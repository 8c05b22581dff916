//! Task 3 end to end: the three implementations use the same model and policy graph and
//! execute the same operators seed by seed, taking the same decisions within one control
//! period, an episode repeats bit for bit with its
//! recording, and a camera dropout during a look repeats the look or, when the camera
//! stays dark, ends the episode with a clear reason, never a panic.

mod common;

use serde_json::Value;
use sim::{Fault, FaultKind, FaultPlan, Recording};
use tasks::interface::Decision;
use tasks::runner::{RunOptions, RunResult};
use tasks::t3_exploration::domain::ContingentPlan;
use tasks::{Approach, Task};

/// The seeds of the fault and repetition tests, one per area holding the target (the full
/// acceptance sweep is `harness eval --task t3`).
const SEEDS: [u64; 2] = [0, 1];

/// The seeds on which the three must execute the same operators (both areas, and looks
/// that say `decoy` and `inconclusive` as well as `target`); the ignored pilot below checks
/// any range.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

fn recorded(faults: FaultPlan) -> RunOptions {
    RunOptions {
        record: true,
        faults,
        ..RunOptions::default()
    }
}

/// The plan event and the operator events an episode recorded, with their times.
fn plan_and_operators(result: &RunResult) -> (Value, Vec<(f64, Value)>) {
    let recording = Recording::from_bytes(result.recording.as_ref().expect("a recording"))
        .expect("the recording reads back");
    let plans = recording.events("plan").expect("plan events");
    assert_eq!(plans.len(), 1, "{}: one plan", result.approach);
    let operators = recording.events("operator").expect("operator events");
    (plans[0].1.clone(), operators)
}

#[test]
fn the_implementations_share_the_plan_and_execute_the_same_operators() {
    for seed in EQUIVALENCE_SEEDS {
        let scenario = tasks::scenario(Task::T3, seed).unwrap();
        let knowledge = scenario.knowledge();
        let plan = ContingentPlan::solve(&knowledge.map, &knowledge.params.camera).unwrap();
        let mut sequences = Vec::new();
        for approach in Approach::ALL {
            let result = common::episode(Task::T3, approach, seed, &recorded(FaultPlan::none()));
            assert!(
                result.success,
                "{approach} seed {seed}: {:?}",
                result.reason
            );
            assert_eq!(result.metrics["model_value"], plan.value);
            let (event, operators) = plan_and_operators(&result);
            assert_eq!(event, plan.plan_event(), "{approach} seed {seed}");
            let sequence: Vec<Value> = operators.into_iter().map(|(_, e)| e).collect();
            let last = sequence.last().expect("operators were executed");
            assert_eq!(
                last["operator"],
                format!(
                    "declare_{}",
                    result.metrics["declared_area"].as_str().unwrap()
                )
            );
            sequences.push(sequence);
        }
        assert_eq!(sequences[0], sequences[1], "seed {seed}");
        assert_eq!(sequences[0], sequences[2], "seed {seed}");
    }
}

#[test]
fn the_three_take_the_same_decisions() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Task::T3, seed);
        // A P-A/S structure executes one plan step per tick: each stage starts on the tick
        // after the previous one succeeded, and a look that starts later can miss its look
        // period's first frame and wait for the next. The lag this builds up is bounded by
        // `tasks::decision_lag` (2.2 s at most on seeds 0..20, docs/results.md).
        assert_eq!(
            common::partings(Task::T3, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
        for r in &runs {
            let started = r.decisions.iter().filter(|d| {
                matches!(
                    d.decision,
                    Decision::Dispatch { .. } | Decision::LookStarted { .. }
                )
            });
            let ended = r.decisions.iter().filter(|d| {
                matches!(
                    d.decision,
                    Decision::Finished { .. } | Decision::LookFinished { .. }
                )
            });
            assert_eq!(
                started.count(),
                ended.count(),
                "seed {seed} {}: every operator started is finished",
                r.approach
            );
        }
    }
}

#[test]
fn an_episode_repeats_bit_for_bit_with_its_recording() {
    for approach in Approach::ALL {
        let a = common::episode(Task::T3, approach, SEEDS[1], &recorded(FaultPlan::none()));
        let b = common::episode(Task::T3, approach, SEEDS[1], &recorded(FaultPlan::none()));
        assert_eq!(a.to_json(), b.to_json(), "{approach}");
        assert!(a.recording == b.recording, "{approach}");
    }
}

#[test]
fn a_camera_dropout_during_a_look_repeats_it_and_a_dark_camera_fails_the_run() {
    let dropout = |start, duration| {
        recorded(FaultPlan {
            faults: vec![Fault {
                kind: FaultKind::CameraDropout,
                start,
                duration,
            }],
        })
    };
    for approach in Approach::ALL {
        let clean = common::episode(Task::T3, approach, SEEDS[0], &recorded(FaultPlan::none()));
        let (_, operators) = plan_and_operators(&clean);
        assert_eq!(operators[0].1["operator"], "go_explore_a", "{approach}");
        // The first look takes the second before it ends: drop the camera out in its middle.
        let (looked, first_look) = &operators[1];
        assert_eq!(first_look["operator"], "look", "{approach}");
        let faulted = common::episode(Task::T3, approach, SEEDS[0], &dropout(looked - 0.5, 0.3));
        assert!(faulted.success, "{approach}: {:?}", faulted.reason);
        let (_, again) = plan_and_operators(&faulted);
        assert!(
            again[1].0 > *looked + 0.5,
            "{approach}: the look was repeated, ending at {} instead of {looked}",
            again[1].0
        );
        let dark = common::episode(
            Task::T3,
            approach,
            SEEDS[0],
            &dropout(looked - 0.5, f64::INFINITY),
        );
        assert!(!dark.success, "{approach}");
        let reason = dark.reason.expect("a reason");
        assert!(
            reason.contains("no valid frame") && reason.contains("explore_a"),
            "{approach}: {reason}"
        );
    }
}

/// Pilot: over `T3_SEEDS` (default 0..50), that the three approaches execute the same
/// operators; prints each approach's operators with their times where they do not, and
/// the times where the operators agree but their times do not.
/// `T3_SEEDS=50..250 cargo test --release -p tests --test t3_exploration pilot -- --ignored --nocapture`
#[test]
#[ignore]
fn pilot_operator_sequences() {
    let range = std::env::var("T3_SEEDS").unwrap_or_else(|_| "0..50".to_owned());
    let seeds = range
        .split_once("..")
        .and_then(|(a, b)| Some(a.parse::<u64>().ok()?..b.parse::<u64>().ok()?))
        .unwrap_or_else(|| panic!("T3_SEEDS={range}: expected a range like 0..50"));
    let (mut agree, mut timed_alike, total) = (0, 0, seeds.end - seeds.start);
    for seed in seeds {
        let runs: Vec<(Approach, Vec<(f64, Value)>)> = Approach::ALL
            .into_iter()
            .map(|a| {
                let r = common::episode(Task::T3, a, seed, &recorded(FaultPlan::none()));
                (a, plan_and_operators(&r).1)
            })
            .collect();
        let names = |ops: &[(f64, Value)]| ops.iter().map(|(_, e)| e.clone()).collect::<Vec<_>>();
        let times = |ops: &[(f64, Value)]| ops.iter().map(|(t, _)| *t).collect::<Vec<_>>();
        if runs.iter().all(|(_, ops)| names(ops) == names(&runs[0].1)) {
            agree += 1;
            if runs.iter().all(|(_, ops)| times(ops) == times(&runs[0].1)) {
                timed_alike += 1;
            } else {
                println!("seed {seed}: the same operators at other times");
                for (a, ops) in &runs {
                    println!("  {a}: {:?}", times(ops));
                }
            }
            continue;
        }
        println!("seed {seed}:");
        for (a, ops) in &runs {
            let line: Vec<String> = ops
                .iter()
                .map(|(t, e)| format!("{t:.2} {} {}", e["operator"], e["observation"]))
                .collect();
            println!("  {a}: {}", line.join(" | "));
        }
    }
    println!("the same operators on {agree} of {total} seeds, at the same times on {timed_alike}");
    assert_eq!(agree, total);
}
