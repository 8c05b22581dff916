//! The online planner and particle beliefs: determinism with a fixed seed, belief updates
//! against exact Bayes on Tiger, sensible actions on Tiger, Tag and LaserTag, and the
//! default policy's view of the root belief.

use planning::solvers::pomdp::belief::DiscreteBelief;
use planning::solvers::pomdp::bounds::{DefaultPolicy, FixedAction, Particle, StateValues};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::mdp::mdp_values;
use planning::solvers::pomdp::model::GenerativeModel;
use planning::solvers::pomdp::models::grid_chase::{ChaseState, EAST, SOUTH, TAG, WEST};
use planning::solvers::pomdp::models::{LaserTag, Tag, tiger};
use planning::solvers::pomdp::particles::{FilterConfig, ParticleBelief};
use planning::solvers::pomdp::simulate::run_episode;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const LISTEN: usize = 0;
const OPEN_RIGHT: usize = 2;
const HEAR_LEFT: usize = 0;
const HEAR_RIGHT: usize = 1;

#[test]
fn exact_belief_update_is_bayes_rule() {
    let m = tiger();
    let b0 = DiscreteBelief::initial(&m);
    let (p, b1) = b0.update(&m, LISTEN, HEAR_LEFT).unwrap();
    assert!((p - 0.5).abs() < 1e-12);
    assert!((b1.probability(0) - 0.85).abs() < 1e-12);
    let (p, b2) = b1.update(&m, LISTEN, HEAR_LEFT).unwrap();
    assert!((p - (0.85 * 0.85 + 0.15 * 0.15)).abs() < 1e-12);
    let expected = 0.85 * 0.85 / (0.85 * 0.85 + 0.15 * 0.15);
    assert!((b2.probability(0) - expected).abs() < 1e-12);
    let (_, b3) = b2.update(&m, LISTEN, HEAR_RIGHT).unwrap();
    assert!((b3.probability(0) - 0.85).abs() < 1e-12);
    let (_, reset) = b2.update(&m, OPEN_RIGHT, HEAR_RIGHT).unwrap();
    assert!((reset.probability(0) - 0.5).abs() < 1e-12);
}

#[test]
fn particle_belief_follows_exact_bayes_on_tiger() {
    let m = tiger();
    let filter = FilterConfig {
        num_particles: 20_000,
        ..FilterConfig::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut particles = ParticleBelief::initial(&m, filter.num_particles, &mut rng);
    let mut exact = DiscreteBelief::initial(&m);
    for (a, o) in [
        (LISTEN, HEAR_LEFT),
        (LISTEN, HEAR_LEFT),
        (LISTEN, HEAR_RIGHT),
        (LISTEN, HEAR_LEFT),
    ] {
        particles = particles.update(&m, &a, &o, &filter, &mut rng).unwrap();
        exact = exact.update(&m, a, o).unwrap().1;
        let left = particles.particles().iter().filter(|&&s| s == 0).count() as f64
            / particles.particles().len() as f64;
        assert!(
            (left - exact.probability(0)).abs() < 0.015,
            "{left} vs {}",
            exact.probability(0)
        );
    }
    assert!(exact.probability(0) > 0.96);
}

#[test]
fn despot_is_deterministic_for_a_fixed_seed_and_trial_count() {
    let model = Tag::new();
    let h = model.heuristics();
    let config = DespotConfig {
        scenarios: 40,
        budget: SearchBudget::Trials(15),
        max_depth: 30,
        ..DespotConfig::default()
    };
    let filter = FilterConfig {
        num_particles: 300,
        ..FilterConfig::default()
    };
    let run = |seed| {
        run_episode(
            &model,
            config.clone(),
            h.clone(),
            h.clone(),
            &filter,
            25,
            seed,
        )
        .unwrap()
    };
    let first = run(11);
    assert_eq!(first, run(11));
    let others: Vec<_> = (12..16).map(run).collect();
    assert!(
        others.iter().any(|e| *e != first),
        "different seeds give different episodes"
    );
    let mut planner = Despot::new(&model, config.clone(), h.clone(), h.clone());
    let mut again = Despot::new(&model, config, h.clone(), h);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let belief = ParticleBelief::initial(&model, 200, &mut rng);
    for _ in 0..3 {
        assert_eq!(planner.plan(&model, &belief), again.plan(&model, &belief));
    }
}

#[test]
fn despot_on_tiger_listens_when_unsure_and_opens_when_sure() {
    let m = tiger();
    let config = DespotConfig {
        scenarios: 200,
        budget: SearchBudget::Trials(300),
        ..DespotConfig::default()
    };
    let upper = StateValues(mdp_values(&m, 1e-9));
    let mut planner = Despot::new(&m, config, FixedAction(LISTEN), upper);
    let unsure = ParticleBelief::from_particles(vec![0, 1]);
    assert_eq!(planner.plan(&m, &unsure).action, LISTEN);
    let sure = ParticleBelief::from_particles(vec![0; 50]);
    let plan = planner.plan(&m, &sure);
    assert_eq!(plan.action, OPEN_RIGHT);
    assert!(plan.lower <= plan.upper + 1e-9);
}

#[test]
fn the_default_policy_bound_is_its_exact_value_to_the_depth_cut() {
    // Listening forever costs 1 per step and never ends. With a target gap too large to
    // descend below the root, one trial only expands the root, so listening's lower bound
    // is that rollout's discounted sum over the tree's depth, and opening a door is worse.
    let m = tiger();
    let gamma: f64 = 0.95;
    for depth in [1, 7, 90] {
        let config = DespotConfig {
            scenarios: 30,
            max_depth: depth,
            budget: SearchBudget::Trials(1),
            xi: 1e9,
            ..DespotConfig::default()
        };
        let upper = StateValues(mdp_values(&m, 1e-9));
        let mut planner = Despot::new(&m, config, FixedAction(LISTEN), upper);
        let belief = ParticleBelief::from_particles(vec![0, 1, 1]);
        let plan = planner.plan(&m, &belief);
        let expected = -(1.0 - gamma.powi(depth as i32)) / (1.0 - gamma);
        assert!(
            (plan.lower - expected).abs() < 1e-9,
            "{} vs {expected}",
            plan.lower
        );
        assert_eq!(plan.trials, 1);
    }
}

#[test]
fn reusing_the_parents_rollout_for_the_default_actions_children_changes_nothing() {
    // With rollouts as long as the tree, cutting them at `max_depth` steps cuts nothing,
    // so the plans with and without reuse (which needs uncut rollouts) must be identical.
    // LaserTag's heuristics value new nodes by rollouts (Tag's by expected values).
    let model = LaserTag::new();
    let h = model.heuristics();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let belief = ParticleBelief::initial(&model, 400, &mut rng);
    let plan = |rollout_depth| {
        let config = DespotConfig {
            scenarios: 60,
            max_depth: 30,
            budget: SearchBudget::Trials(25),
            rollout_depth,
            ..DespotConfig::default()
        };
        Despot::new(&model, config, h.clone(), h.clone()).plan(&model, &belief)
    };
    let reused = plan(31);
    assert_eq!(reused, plan(30));
    assert_eq!(reused, plan(usize::MAX));
    assert!(reused.nodes > 25, "{} nodes", reused.nodes);
}

#[test]
fn an_overwhelming_regularization_keeps_only_the_roots_lookahead() {
    // With lambda beyond every value, each node below the root keeps its default policy,
    // so a large tree chooses what a tree of just the root's children chooses; without
    // lambda the large tree sometimes chooses otherwise.
    let model = Tag::new();
    let h = model.heuristics();
    let plan = |belief: &ParticleBelief<ChaseState>, trials, xi, lambda| {
        let config = DespotConfig {
            scenarios: 80,
            max_depth: 40,
            budget: SearchBudget::Trials(trials),
            xi,
            lambda,
            ..DespotConfig::default()
        };
        Despot::new(&model, config, h.clone(), h.clone())
            .plan(&model, belief)
            .action
    };
    let mut differing = 0;
    for seed in 0..12 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let belief = ParticleBelief::initial(&model, 300, &mut rng);
        let lookahead = plan(&belief, 1, 1e9, 0.0);
        assert_eq!(plan(&belief, 60, 0.95, 1e12), lookahead, "seed {seed}");
        if plan(&belief, 60, 0.95, 0.0) != lookahead {
            differing += 1;
        }
    }
    assert!(
        differing > 0,
        "the search never changed the lookahead's choice"
    );
}

#[test]
fn a_cpu_time_budget_runs_trials_until_it_is_spent() {
    let model = Tag::new();
    let h = model.heuristics();
    let config = DespotConfig {
        scenarios: 50,
        budget: SearchBudget::ThreadTime(std::time::Duration::from_millis(20)),
        ..DespotConfig::default()
    };
    let mut planner = Despot::new(&model, config, h.clone(), h);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let belief = ParticleBelief::initial(&model, 500, &mut rng);
    let start = std::time::Instant::now();
    let plan = planner.plan(&model, &belief);
    // CPU time never runs ahead of wall-clock time on one thread.
    assert!(start.elapsed() >= std::time::Duration::from_millis(20));
    assert!(plan.trials > 1, "{} trials", plan.trials);
    assert!(plan.lower <= plan.upper + 1e-9);
}

#[test]
fn despot_tags_a_co_located_opponent_and_chases_a_seen_one() {
    let model = Tag::new();
    let h = model.heuristics();
    let config = DespotConfig {
        scenarios: 50,
        budget: SearchBudget::Trials(50),
        ..DespotConfig::default()
    };
    let mut planner = Despot::new(&model, config, h.clone(), h);
    let here = ChaseState {
        robot: 20,
        opponent: 20,
        tagged: false,
    };
    assert_eq!(
        planner
            .plan(&model, &ParticleBelief::from_particles(vec![here]))
            .action,
        TAG
    );
    let grid = model.grid();
    let robot = grid.cell_at(4, 0).unwrap();
    let opponent = grid.cell_at(4, 3).unwrap();
    let state = ChaseState {
        robot,
        opponent,
        tagged: false,
    };
    let plan = planner.plan(&model, &ParticleBelief::from_particles(vec![state]));
    // Moving toward the opponent beats standing still (west and south are blocked here),
    // and tagging elsewhere is the worst.
    let (east, west, south, tag) = (
        plan.action_bounds[EAST].0,
        plan.action_bounds[WEST].0,
        plan.action_bounds[SOUTH].0,
        plan.action_bounds[TAG].0,
    );
    assert!(east > west + 0.5 && east > south + 0.5, "{plan:?}");
    assert!(tag < west, "{plan:?}");
    assert!(![WEST, SOUTH, TAG].contains(&plan.action), "{plan:?}");
    assert_eq!(grid.move_robot(robot, WEST), robot);
}

#[test]
fn laser_tag_episode_runs_and_its_map_is_the_documented_one() {
    let model = LaserTag::new();
    assert_eq!(model.obstacles().len(), 8);
    assert_eq!(model.grid().num_cells(), 69);
    assert!(model.grid().is_connected());
    let h = model.heuristics();
    let config = DespotConfig {
        scenarios: 30,
        budget: SearchBudget::Trials(10),
        max_depth: 20,
        ..DespotConfig::default()
    };
    let filter = FilterConfig {
        num_particles: 500,
        ..FilterConfig::default()
    };
    let e = run_episode(&model, config, h.clone(), h, &filter, 10, 5).unwrap();
    assert!(e.steps >= 1 && e.steps <= 10);
    assert!(e.discounted_reward <= 10.0 && e.discounted_reward >= -10.0 * 10.0);
}

/// A default policy that listens and records the root scenarios each search shows it.
#[derive(Debug, Clone, Default)]
struct RecordingPolicy {
    roots: Vec<Vec<Particle<usize>>>,
}

impl<M: GenerativeModel<State = usize>> DefaultPolicy<M> for RecordingPolicy {
    fn action(&self, _model: &M, _particles: &[Particle<usize>]) -> usize {
        LISTEN
    }

    fn start_search(&mut self, _model: &M, root: &[Particle<usize>]) {
        self.roots.push(root.to_vec());
    }
}

#[test]
fn each_search_shows_the_default_policy_its_root_scenarios_first() {
    let model = tiger();
    let upper = StateValues(mdp_values(&model, 1e-9));
    let config = DespotConfig {
        scenarios: 40,
        budget: SearchBudget::Trials(5),
        ..DespotConfig::default()
    };
    let mut planner = Despot::new(&model, config, RecordingPolicy::default(), upper);
    let belief = ParticleBelief::from_particles(vec![0, 0, 0, 1]);
    let plans = [planner.plan(&model, &belief), planner.plan(&model, &belief)];
    let roots = &planner.default_policy().roots;
    assert_eq!(roots.len(), 2);
    for root in roots {
        assert_eq!(root.len(), 40);
        // Scenario i holds the i-th sampled state, a state of the belief.
        assert!(
            root.iter()
                .enumerate()
                .all(|(i, p)| p.scenario as usize == i)
        );
        assert!(root.iter().any(|p| p.state == 0) && root.iter().any(|p| p.state == 1));
    }
    // Each plan draws its own scenarios.
    assert_ne!(roots[0], roots[1]);
    assert!(plans.iter().all(|p| p.trials == 5));
}

#[test]
fn laser_tag_does_not_wait_between_the_modes_of_its_belief() {
    // A belief met in a LaserTag episode in which the robot, at (1, 7) with a wall to its
    // east, pressed east for the rest of the episode: the opponent is in one of four far
    // corners, none of which the robot's beams reach from there. A default policy that read
    // each one-scenario node's opponent valued every belief as if the opponent were seen
    // (QMDP), so that waiting, which keeps every corner equally close, looked best.
    let model = LaserTag::new();
    let grid = model.grid();
    let robot = grid.cell_at(1, 7).unwrap();
    assert_eq!(grid.move_robot(robot, EAST), robot);
    let mut particles = Vec::new();
    for ((row, col), count) in [((6, 10), 38), ((0, 0), 30), ((0, 10), 25), ((6, 0), 7)] {
        let opponent = grid.cell_at(row, col).unwrap();
        particles.extend(std::iter::repeat_n(
            ChaseState {
                robot,
                opponent,
                tagged: false,
            },
            count,
        ));
    }
    let belief = ParticleBelief::from_particles(particles);
    let h = model.heuristics();
    let waits: Vec<u64> = (0..8)
        .filter(|&seed| {
            let config = DespotConfig {
                scenarios: 500,
                budget: SearchBudget::Trials(100),
                lambda: 0.3,
                seed,
                ..DespotConfig::default()
            };
            let plan = Despot::new(&model, config, h.clone(), h.clone()).plan(&model, &belief);
            plan.action == TAG || grid.move_robot(robot, plan.action) == robot
        })
        .collect();
    assert!(waits.len() <= 1, "waits on seeds {waits:?}");
}
