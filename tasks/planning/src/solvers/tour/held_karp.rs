//! The built-in exact tour planner: Held-Karp dynamic programming over (set of visited
//! targets, last target), O(2^n n^2) time for n targets.

use super::error::TourError;
use super::problem::{TourPlan, TourProblem};

/// Largest number of targets the planner accepts (its tables grow as 2^n n).
pub const MAX_TARGETS: usize = 20;

/// The visit order of all targets with the least total cost, starting from the start
/// waypoint and ending at the last target. Ties go to the order found first (lower indices).
pub fn plan_tour(problem: &TourProblem) -> Result<TourPlan, TourError> {
    let n = problem.target_count();
    if n > MAX_TARGETS {
        return Err(TourError::TooManyTargets(n));
    }
    if n == 0 {
        return Ok(TourPlan {
            order: Vec::new(),
            cost: 0.0,
        });
    }
    let full = (1usize << n) - 1;
    // best[mask * n + j]: least cost of leaving the start, visiting exactly the targets in
    // `mask` and ending at target j (a member of mask); target j is waypoint j + 1.
    let mut best = vec![f64::INFINITY; (full + 1) * n];
    let mut came_from = vec![u8::MAX; (full + 1) * n];
    for j in 0..n {
        best[(1 << j) * n + j] = problem.cost(0, j + 1);
    }
    for mask in 1..=full {
        for last in 0..n {
            let here = best[mask * n + last];
            if mask & (1 << last) == 0 || here.is_infinite() {
                continue;
            }
            for next in 0..n {
                if mask & (1 << next) != 0 {
                    continue;
                }
                let to = (mask | (1 << next)) * n + next;
                let candidate = here + problem.cost(last + 1, next + 1);
                if candidate < best[to] {
                    best[to] = candidate;
                    came_from[to] = last as u8;
                }
            }
        }
    }
    let (mut last, cost) = (0..n)
        .map(|j| (j, best[full * n + j]))
        .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    if cost.is_infinite() {
        return Err(TourError::NoTour);
    }
    let mut order = Vec::with_capacity(n);
    let mut mask = full;
    loop {
        order.push(last + 1);
        let previous = came_from[mask * n + last];
        mask &= !(1 << last);
        if previous == u8::MAX {
            break;
        }
        last = previous as usize;
    }
    order.reverse();
    Ok(TourPlan { order, cost })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::tour::problem::Waypoint;
    use nalgebra::{DMatrix, Point2};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn problem(points: &[Point2<f64>]) -> TourProblem {
        let n = points.len();
        let costs = DMatrix::from_fn(n, n, |i, j| (points[i] - points[j]).norm());
        let waypoints = points
            .iter()
            .enumerate()
            .map(|(i, p)| Waypoint::new(format!("wp{i}"), *p))
            .collect();
        TourProblem::new(waypoints, costs).unwrap()
    }

    /// Every permutation of `items`, by Heap's algorithm.
    fn permutations(items: &mut Vec<usize>, k: usize, out: &mut Vec<Vec<usize>>) {
        if k <= 1 {
            out.push(items.clone());
            return;
        }
        for i in 0..k {
            permutations(items, k - 1, out);
            let swap = if k.is_multiple_of(2) { i } else { 0 };
            items.swap(swap, k - 1);
        }
    }

    fn brute_force(p: &TourProblem) -> f64 {
        let mut all = Vec::new();
        let mut items: Vec<usize> = (1..=p.target_count()).collect();
        let k = items.len();
        permutations(&mut items, k, &mut all);
        all.iter()
            .map(|o| p.tour_cost(o))
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn line_of_targets_is_visited_in_order() {
        let pts: Vec<Point2<f64>> = [0.0, 3.0, 1.0, 2.0, 4.0]
            .iter()
            .map(|&x| Point2::new(x, 0.0))
            .collect();
        let plan = plan_tour(&problem(&pts)).unwrap();
        assert_eq!(plan.order, vec![2, 3, 1, 4]);
        assert!((plan.cost - 4.0).abs() < 1e-12);
    }

    #[test]
    fn matches_brute_force_on_random_instances() {
        let mut rng = ChaCha8Rng::seed_from_u64(2026);
        for n in 0..=8 {
            for _ in 0..6 {
                let pts: Vec<Point2<f64>> = (0..=n)
                    .map(|_| Point2::new(rng.random_range(0.0..20.0), rng.random_range(0.0..15.0)))
                    .collect();
                let p = problem(&pts);
                let plan = plan_tour(&p).unwrap();
                let mut sorted = plan.order.clone();
                sorted.sort_unstable();
                assert_eq!(sorted, (1..=n).collect::<Vec<_>>());
                assert!((p.tour_cost(&plan.order) - plan.cost).abs() < 1e-9);
                assert!((plan.cost - brute_force(&p)).abs() < 1e-9, "n = {n}");
            }
        }
    }

    #[test]
    fn asymmetric_costs_and_impossible_tours() {
        let wps: Vec<Waypoint> = ["s", "a", "b"]
            .iter()
            .map(|n| Waypoint::new(*n, Point2::origin()))
            .collect();
        let costs = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 1.0, 9.0, 0.0, 9.0, 9.0, 1.0, 0.0]);
        let p = TourProblem::new(wps.clone(), costs).unwrap();
        let plan = plan_tour(&p).unwrap();
        assert_eq!(plan.order, vec![2, 1]);
        assert_eq!(plan.cost, 2.0);
        let inf = f64::INFINITY;
        let cut = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, inf, 1.0, 0.0, inf, inf, inf, 0.0]);
        let p = TourProblem::new(wps, cut).unwrap();
        assert_eq!(plan_tour(&p), Err(TourError::NoTour));
    }

    #[test]
    fn refuses_too_many_targets() {
        let pts = vec![Point2::origin(); MAX_TARGETS + 2];
        assert_eq!(
            plan_tour(&problem(&pts)),
            Err(TourError::TooManyTargets(MAX_TARGETS + 1))
        );
    }
}
