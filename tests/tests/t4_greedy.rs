//! Task 4 with the greedy chase (the variant t4-greedy) end to end: the three
//! implementations catch the target, take the same decisions seed by seed (the rule of the
//! other tasks' equivalence tests), and chase as the comparison driver's greedy chase does.

mod common;

use tasks::Variant;
use tasks::interface::Decision;
use tasks::t4_chasing::driver::{Chooser, drive};

/// The seeds on which the three must take the same decisions; `harness eval --task t4
/// --variant greedy` sweeps any range.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

#[test]
fn the_three_catch_the_target_and_take_the_same_decisions() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Variant::Greedy, seed);
        assert_eq!(
            common::partings(Variant::Greedy, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
        for r in &runs {
            assert!(r.success, "{} seed {seed}: {:?}", r.approach, r.reason);
            assert_eq!(r.variant, Some(Variant::Greedy));
            assert!(
                r.decisions
                    .iter()
                    .all(|d| matches!(d.decision, Decision::Move { .. })),
                "{} seed {seed}: only moves",
                r.approach
            );
        }
    }
}

#[test]
fn the_implementations_chase_as_the_drivers_greedy_chase() {
    for seed in [3, 7] {
        let reference = drive(seed, Chooser::Greedy).expect("the driver runs");
        let [_, classical, _] = common::the_three(Variant::Greedy, seed);
        let caught = classical.metrics["time_to_catch"].as_f64();
        assert_eq!(caught, reference.time_to_catch, "seed {seed}");
        let moves = classical.decisions.len();
        assert_eq!(moves, reference.plans, "seed {seed}: one move per plan");
    }
}
