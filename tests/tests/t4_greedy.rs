//! Task 4 with the greedy chase (the variant t4-greedy) end to end: the three
//! implementations catch the target and take the same decisions seed by seed (the rule of
//! the other tasks' equivalence tests), and the planner steps towards the belief's most
//! likely cell.

mod common;

use std::rc::Rc;

use planning::solvers::pomdp::particles::ParticleBelief;
use sim::{SimConfig, World};
use tasks::Variant;
use tasks::interface::Decision;
use tasks::t4_chasing::domain::{CellMap, ChaseModel, ChaseState};
use tasks::t4_chasing::greedy::GreedyPlanner;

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
fn the_planner_steps_towards_the_cell_most_particles_hold() {
    let world = World::builtin("t4").expect("world t4");
    let params = SimConfig::with_seed(0).params;
    let map = world.known_map(|_| false);
    let cells = Rc::new(CellMap::new(
        &map,
        params.robot.radius,
        params.laser.range_max,
    ));
    let model = ChaseModel::new(cells.clone(), &params);
    let mut planner = GreedyPlanner::new(&model);
    let last = cells.len() as u32 - 1;
    for (robot, likely, other) in [
        (0, last, last / 2),
        (last, 0, last / 3),
        (last / 2, 7, last),
    ] {
        // Two particles on `likely`, one on `other`: the rule goes for `likely`.
        let particles = [likely, other, likely].map(|target| ChaseState {
            robot,
            target,
            caught: false,
        });
        let belief = ParticleBelief::from_particles(particles.to_vec());
        let k = planner.plan(&model, &belief);
        let next = cells.neighbour(robot, k).expect("an open move");
        assert!(
            cells.distance(next, likely) < cells.distance(robot, likely),
            "from {robot} towards {likely}: move {k} to {next}"
        );
    }
}
