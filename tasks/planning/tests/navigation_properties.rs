//! Property tests of the navigation solvers on random grids and random tour instances.

use nalgebra::{DMatrix, Point2};
use planning::solvers::astar::astar;
use planning::solvers::distances::distance_field;
use planning::solvers::grid::{Cell, OccupancyGrid};
use planning::solvers::path_planner::plan_path;
use planning::solvers::smoothing::polyline_length;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use proptest::prelude::*;

/// A 16 x 12 grid of 0.5 m cells with the given cells blocked.
fn grid(blocked: &[bool]) -> OccupancyGrid {
    let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(8.0, 6.0), 0.5).unwrap();
    for (i, &b) in blocked.iter().enumerate().take(g.len()) {
        g.set_blocked(g.cell_at(i), b);
    }
    g
}

fn cell_strategy() -> impl Strategy<Value = Cell> {
    (0usize..16, 0usize..12).prop_map(|(x, y)| Cell::new(x, y))
}

proptest! {
    #[test]
    fn astar_is_optimal_and_smoothing_stays_free_and_short(
        blocked in prop::collection::vec(prop::bool::weighted(0.25), 192),
        start in cell_strategy(),
        goal in cell_strategy(),
    ) {
        let mut g = grid(&blocked);
        g.set_blocked(start, false);
        g.set_blocked(goal, false);
        let field = distance_field(&g, start);
        match astar(&g, start, goal) {
            Some(path) => {
                prop_assert!((path.cost - field.distance(goal)).abs() < 1e-9);
                let (a, b) = (g.center_of(start), g.center_of(goal));
                let smooth = plan_path(&g, a, b, 0).unwrap();
                prop_assert_eq!(smooth.first(), Some(&a));
                prop_assert_eq!(smooth.last(), Some(&b));
                for seg in smooth.windows(2) {
                    prop_assert!(g.segment_free(&seg[0], &seg[1]));
                }
                prop_assert!(polyline_length(&smooth) <= path.cost + 1e-9);
            }
            None => prop_assert!(field.distance(goal).is_infinite()),
        }
    }

    #[test]
    fn held_karp_beats_every_sampled_order(
        points in prop::collection::vec((0.0f64..20.0, 0.0f64..15.0), 2..=9),
        shuffle in prop::collection::vec(any::<prop::sample::Index>(), 9),
    ) {
        let n = points.len();
        let costs = DMatrix::from_fn(n, n, |i, j| {
            let (a, b) = (points[i], points[j]);
            ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
        });
        let waypoints = points
            .iter()
            .enumerate()
            .map(|(i, p)| Waypoint::new(format!("wp{i}"), Point2::new(p.0, p.1)))
            .collect();
        let problem = TourProblem::new(waypoints, costs).unwrap();
        let plan = plan_tour(&problem).unwrap();
        // A random order, by Fisher-Yates with the sampled indices.
        let mut order: Vec<usize> = (1..n).collect();
        for i in (1..order.len()).rev() {
            order.swap(i, shuffle[i].index(i + 1));
        }
        prop_assert!(plan.cost <= problem.tour_cost(&order) + 1e-9);
        prop_assert!((plan.cost - problem.tour_cost(&plan.order)).abs() < 1e-9);
    }
}
