//! Task 3 planned online (the variant t3-online) end to end: the three implementations
//! plan every operator with DESPOT on the observations before it, take the same decisions
//! seed by seed (the rule of the other tasks' equivalence tests), declare the right area,
//! and an episode repeats bit for bit.

mod common;

use sim::ModelParams;
use tasks::interface::Decision;
use tasks::runner::{RunOptions, RunResult};
use tasks::t3_exploration::domain::{ExplorationModel, Operator};
use tasks::t3_exploration::online::OnlinePlan;
use tasks::{Approach, Variant};

/// The seeds on which the three must take the same decisions (both areas, looks that say
/// `target`, `decoy` and `inconclusive`); `harness eval --task t3 --variant online` sweeps
/// any range.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

fn plans(r: &RunResult) -> usize {
    let planned = |d: &&tasks::runner::TimedDecision| matches!(&d.decision, Decision::Plan { planner, .. } if planner == "despot");
    r.decisions.iter().filter(planned).count()
}

fn operators(r: &RunResult) -> usize {
    let started = |d: &&tasks::runner::TimedDecision| {
        matches!(
            d.decision,
            Decision::Dispatch { .. } | Decision::LookStarted { .. }
        )
    };
    r.decisions.iter().filter(started).count()
}

#[test]
fn the_three_take_the_same_decisions_and_plan_every_operator() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Variant::Online, seed);
        assert_eq!(
            common::partings(Variant::Online, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
        for r in &runs {
            assert!(r.success, "{} seed {seed}: {:?}", r.approach, r.reason);
            assert_eq!(r.variant, Some(Variant::Online));
            assert_eq!(
                plans(r),
                operators(r),
                "{} seed {seed}: one plan per operator",
                r.approach
            );
            assert!(
                operators(r) >= 3,
                "{} seed {seed}: go, look, declare",
                r.approach
            );
        }
    }
}

#[test]
fn the_plan_goes_looks_and_declares_on_what_it_saw() {
    let map = sim::World::builtin("t3").unwrap().known_map(|_| false);
    let model = ExplorationModel::build(&map, &ModelParams::default().camera).unwrap();
    let mut plan = OnlinePlan::of(model);
    let start = plan.start();
    let Operator::GoTo(area) = plan.operator(start).clone() else {
        panic!("the first operator is a move: {:?}", plan.operator(start));
    };
    assert_eq!(plan.location(start), None);
    let mut node = plan.next(start, "none").expect("a look follows the move");
    assert_eq!(plan.operator(node), &Operator::Look);
    assert_eq!(plan.location(node), Some(area.as_str()));
    // Looks that keep seeing the target end in declaring the area looked into.
    let mut looks = 0;
    while plan.operator(node) == &Operator::Look {
        looks += 1;
        assert!(
            looks <= 5,
            "still looking after {looks} looks saying target"
        );
        node = plan.next(node, "target").expect("a plan after each look");
    }
    assert_eq!(plan.operator(node), &Operator::Declare(area));
    assert_eq!(plan.next(node, "none"), None, "a declaration ends the plan");
    assert_eq!(
        plan.next(0, "none"),
        None,
        "only the last node has a successor"
    );
}

#[test]
fn an_episode_repeats_bit_for_bit_with_its_recording() {
    let options = RunOptions {
        record: true,
        ..RunOptions::default()
    };
    for approach in Approach::ALL {
        let a = common::episode(Variant::Online, approach, 1, &options);
        let b = common::episode(Variant::Online, approach, 1, &options);
        assert_eq!(a.to_json(), b.to_json(), "{approach}");
        assert_eq!(a.to_json()["variant"], "online");
        assert!(a.recording == b.recording, "{approach}");
    }
}
