//! The offline solver and policy graphs: Tiger's value and plan, bounds against a
//! brute-force finite-horizon value, and the bounds of a larger problem at two precisions.

use planning::solvers::pomdp::belief::DiscreteBelief;
use planning::solvers::pomdp::model::DiscreteModel;
use planning::solvers::pomdp::models::tiger;
use planning::solvers::pomdp::parse::parse_pomdp;
use planning::solvers::pomdp::point_based::{SolverConfig, solve};
use planning::solvers::pomdp::policy_graph::{GraphConfig, PolicyGraph};
use planning::solvers::pomdp::table::{Labels, TableModel, TableParts};

const LISTEN: usize = 0;
const OPEN_LEFT: usize = 1;
const OPEN_RIGHT: usize = 2;
const HEAR_LEFT: usize = 0;
const HEAR_RIGHT: usize = 1;

fn tiger_solution() -> (TableModel, planning::solvers::pomdp::point_based::Solution) {
    let model = tiger();
    let solution = solve(&model, &SolverConfig::default()).expect("Tiger converges");
    (model, solution)
}

#[test]
fn tiger_value_is_within_precision_of_the_optimum() {
    let (_, solution) = tiger_solution();
    assert!(solution.upper - solution.lower <= 1e-3);
    assert!(
        (solution.lower - 19.3713).abs() < 1e-3,
        "lower {}",
        solution.lower
    );
    assert!(solution.lower <= 19.3714 && solution.upper >= 19.3713);
}

#[test]
fn tiger_policy_graph_listens_until_one_side_leads_by_two() {
    let (model, solution) = tiger_solution();
    for merge_same_alpha in [false, true] {
        let config = GraphConfig {
            merge_same_alpha,
            ..GraphConfig::default()
        };
        let graph = PolicyGraph::extract(&model, &solution.alphas, &config);
        assert_eq!(graph.nodes().len(), 5, "{}", graph.to_dot());
        let root = graph.start();
        let walk = |hearings: &[usize]| {
            hearings
                .iter()
                .fold(root, |node, &o| graph.next(node, o).expect("an edge"))
        };
        assert_eq!(graph.action(root), Some(LISTEN));
        assert_eq!(graph.action(walk(&[HEAR_LEFT])), Some(LISTEN));
        assert_eq!(graph.action(walk(&[HEAR_RIGHT])), Some(LISTEN));
        assert_eq!(
            graph.action(walk(&[HEAR_LEFT, HEAR_LEFT])),
            Some(OPEN_RIGHT)
        );
        assert_eq!(
            graph.action(walk(&[HEAR_RIGHT, HEAR_RIGHT])),
            Some(OPEN_LEFT)
        );
        // Disagreeing hearings cancel out: back to the start, a cycle.
        assert_eq!(walk(&[HEAR_LEFT, HEAR_RIGHT]), root);
        assert_eq!(walk(&[HEAR_RIGHT, HEAR_LEFT]), root);
        assert_eq!(
            graph.action(walk(&[HEAR_LEFT, HEAR_RIGHT, HEAR_RIGHT, HEAR_RIGHT])),
            Some(OPEN_LEFT)
        );
        // After opening a door the problem restarts whatever is heard.
        for o in [HEAR_LEFT, HEAR_RIGHT] {
            assert_eq!(walk(&[HEAR_LEFT, HEAR_LEFT, o]), root);
            assert_eq!(walk(&[HEAR_RIGHT, HEAR_RIGHT, o]), root);
        }
        let dot = graph.to_dot();
        assert!(dot.starts_with("digraph policy {"));
        assert_eq!(dot.matches(" -> ").count(), 10);
        assert!(dot.contains("label=\"open-right\""));
        assert!(dot.contains("label=\"tiger-left\""));
    }
}

#[test]
fn depth_cap_leaves_nodes_without_an_action() {
    let (model, solution) = tiger_solution();
    let config = GraphConfig {
        max_depth: 1,
        ..GraphConfig::default()
    };
    let graph = PolicyGraph::extract(&model, &solution.alphas, &config);
    assert_eq!(graph.nodes().len(), 3);
    assert_eq!(graph.action(0), Some(LISTEN));
    assert_eq!(graph.action(graph.next(0, HEAR_LEFT).unwrap()), None);
    assert!(graph.to_dot().contains("(cut)"));
}

/// A small random-looking model with three states, two actions and two observations.
fn tiny_model() -> TableModel {
    let ns = 3;
    let t = [
        [[0.7, 0.2, 0.1], [0.1, 0.8, 0.1], [0.3, 0.3, 0.4]],
        [[0.2, 0.2, 0.6], [0.5, 0.0, 0.5], [0.0, 0.1, 0.9]],
    ];
    let o = [
        [[0.9, 0.1], [0.4, 0.6], [0.2, 0.8]],
        [[0.5, 0.5], [0.7, 0.3], [0.1, 0.9]],
    ];
    let r = [[1.0, 0.0, 0.3], [0.2, 0.9, 0.0]];
    let sparse = |row: &[f64]| row.iter().copied().enumerate().collect::<Vec<_>>();
    let mut transitions = Vec::new();
    let mut observations_table = Vec::new();
    let mut rewards = Vec::new();
    for a in 0..2 {
        for s in 0..ns {
            transitions.push(sparse(&t[a][s]));
            observations_table.push(sparse(&o[a][s]));
            rewards.push(r[a][s]);
        }
    }
    TableModel::new(TableParts {
        states: Labels::Count(3),
        actions: Labels::Count(2),
        observations: Labels::Count(2),
        discount: 0.4,
        transitions,
        observations_table,
        rewards,
        initial: vec![0.5, 0.3, 0.2],
    })
    .unwrap()
}

/// The optimal value of the `horizon`-step problem, by enumerating every action and
/// observation sequence.
fn finite_horizon_value(model: &TableModel, belief: &DiscreteBelief, horizon: usize) -> f64 {
    if horizon == 0 {
        return 0.0;
    }
    (0..model.num_actions())
        .map(|a| {
            let future: f64 = belief
                .successors(model, a)
                .iter()
                .map(|(_, p, next)| p * finite_horizon_value(model, next, horizon - 1))
                .sum();
            belief.expected_reward(model, a) + model.discount() * future
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn bounds_bracket_the_brute_force_finite_horizon_value() {
    let model = tiny_model();
    let horizon = 9;
    let b0 = DiscreteBelief::initial(&model);
    let vh = finite_horizon_value(&model, &b0, horizon);
    // |V* - V_H| <= gamma^H * max|R| / (1 - gamma).
    let tail = model.discount().powi(horizon as i32) * 1.0 / (1.0 - model.discount());
    for precision in [0.5, 0.05, 1e-4] {
        let config = SolverConfig {
            precision,
            ..SolverConfig::default()
        };
        let s = solve(&model, &config).unwrap();
        assert!(
            s.lower <= vh + tail,
            "lower {} vs V_H {vh} + {tail}",
            s.lower
        );
        assert!(
            s.upper >= vh - tail,
            "upper {} vs V_H {vh} - {tail}",
            s.upper
        );
        assert!(s.upper - s.lower <= precision, "{s:?}");
    }
    let tight = solve(
        &model,
        &SolverConfig {
            precision: 1e-5,
            ..SolverConfig::default()
        },
    )
    .unwrap();
    assert!(
        (tight.lower - vh).abs() <= tail + 1e-5,
        "lower {} V_H {vh}",
        tight.lower
    );
}

#[test]
fn a_run_that_reaches_its_trial_limit_is_an_error_with_its_bounds() {
    let model = tiger();
    let config = SolverConfig {
        max_trials: 2,
        ..SolverConfig::default()
    };
    let err = solve(&model, &config).unwrap_err();
    assert_eq!(err.trials, 2);
    assert!(err.upper - err.lower > config.precision, "{err:?}");
    let text = err.to_string();
    assert!(text.contains("did not converge in 2 trials"), "{text}");
    let enough = solve(&model, &SolverConfig::default()).unwrap();
    assert!(enough.trials > 2, "{}", enough.trials);
}

#[test]
fn the_same_model_and_settings_give_the_same_solution() {
    let model = tiger();
    let a = solve(&model, &SolverConfig::default()).unwrap();
    let b = solve(&model, &SolverConfig::default()).unwrap();
    assert_eq!((a.trials, a.lower, a.upper), (b.trials, b.lower, b.upper));
    assert_eq!(a.alphas.vectors(), b.alphas.vectors());
}

#[test]
fn the_tiger_corridor_closes_its_gap_with_bounds_that_agree_across_precisions() {
    let text = include_str!("../data/tiger-corridor.pomdp");
    let model = parse_pomdp(text).expect("the bundled tiger-corridor.pomdp is valid");
    assert_eq!(
        (
            model.num_states(),
            model.num_actions(),
            model.num_observations()
        ),
        (14, 4, 10)
    );
    let solve_to = |precision| {
        solve(
            &model,
            &SolverConfig {
                precision,
                max_trials: 5000,
                ..SolverConfig::default()
            },
        )
        .unwrap()
    };
    let coarse = solve_to(0.5);
    let fine = solve_to(2e-3);
    assert!(fine.upper - fine.lower <= 2e-3, "{fine:?}");
    // Valid bounds of the same value overlap whatever the precision.
    assert!(
        fine.lower <= coarse.upper && coarse.lower <= fine.upper,
        "{coarse:?} {fine:?}"
    );
}
