//! A* search on an occupancy grid: 8-connected moves, octile heuristic, optimal paths.

use std::collections::BinaryHeap;

use super::frontier::Frontier;
use super::grid::{Cell, OccupancyGrid};

/// A path of grid cells from start to goal with its length in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPath {
    /// The cells visited, start and goal included.
    pub cells: Vec<Cell>,
    /// Sum of the move costs (metres).
    pub cost: f64,
}

/// The shortest 8-connected path from `start` to `goal` (no corner cutting), or `None` when
/// either cell is blocked or the goal is unreachable. The octile heuristic is consistent,
/// so the first expansion of the goal is optimal.
pub fn astar(grid: &OccupancyGrid, start: Cell, goal: Cell) -> Option<GridPath> {
    if !grid.is_free(start) || !grid.is_free(goal) {
        return None;
    }
    let n = grid.len();
    let mut cost = vec![f64::INFINITY; n];
    let mut parent = vec![usize::MAX; n];
    let mut closed = vec![false; n];
    let mut open = BinaryHeap::new();
    let (s, g) = (grid.index(start), grid.index(goal));
    cost[s] = 0.0;
    open.push(Frontier {
        key: grid.octile(start, goal),
        depth: 0.0,
        index: s,
    });
    while let Some(Frontier { index, .. }) = open.pop() {
        if closed[index] {
            continue;
        }
        closed[index] = true;
        if index == g {
            return Some(GridPath {
                cells: trace(grid, &parent, g),
                cost: cost[g],
            });
        }
        let here = grid.cell_at(index);
        for (next, step) in grid.neighbours(here) {
            let j = grid.index(next);
            let candidate = cost[index] + step;
            if !closed[j] && candidate < cost[j] {
                cost[j] = candidate;
                parent[j] = index;
                open.push(Frontier {
                    key: candidate + grid.octile(next, goal),
                    depth: candidate,
                    index: j,
                });
            }
        }
    }
    None
}

/// Follows parent links back from `goal` and returns the cells from the start.
fn trace(grid: &OccupancyGrid, parent: &[usize], goal: usize) -> Vec<Cell> {
    let mut cells = vec![grid.cell_at(goal)];
    let mut i = goal;
    while parent[i] != usize::MAX {
        i = parent[i];
        cells.push(grid.cell_at(i));
    }
    cells.reverse();
    cells
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::distances::distance_field;
    use nalgebra::Point2;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn grid(w: usize, h: usize) -> OccupancyGrid {
        OccupancyGrid::free(Point2::origin(), Point2::new(w as f64, h as f64), 1.0).unwrap()
    }

    #[test]
    fn straight_and_diagonal_costs() {
        let g = grid(10, 10);
        let p = astar(&g, Cell::new(0, 0), Cell::new(5, 2)).unwrap();
        assert!((p.cost - (3.0 + 2.0 * std::f64::consts::SQRT_2)).abs() < 1e-9);
        assert_eq!(p.cells.first(), Some(&Cell::new(0, 0)));
        assert_eq!(p.cells.last(), Some(&Cell::new(5, 2)));
        for w in p.cells.windows(2) {
            assert!(w[0].x.abs_diff(w[1].x) <= 1 && w[0].y.abs_diff(w[1].y) <= 1);
        }
        assert_eq!(
            astar(&g, Cell::new(3, 3), Cell::new(3, 3)).unwrap().cost,
            0.0
        );
    }

    #[test]
    fn goes_around_a_wall_or_fails() {
        let mut g = grid(7, 7);
        for y in 0..6 {
            g.set_blocked(Cell::new(3, y), true);
        }
        let p = astar(&g, Cell::new(0, 0), Cell::new(6, 0)).unwrap();
        assert!(p.cells.contains(&Cell::new(3, 6)));
        assert!(p.cells.iter().all(|&c| g.is_free(c)));
        g.set_blocked(Cell::new(3, 6), true);
        assert_eq!(astar(&g, Cell::new(0, 0), Cell::new(6, 0)), None);
        assert_eq!(astar(&g, Cell::new(3, 0), Cell::new(6, 0)), None);
    }

    #[test]
    fn optimal_against_dijkstra_on_random_grids() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..40 {
            let mut g = grid(24, 17);
            for i in 0..g.len() {
                if rng.random_bool(0.3) {
                    g.set_blocked(g.cell_at(i), true);
                }
            }
            let start = g.cell_at(rng.random_range(0..g.len()));
            let goal = g.cell_at(rng.random_range(0..g.len()));
            g.set_blocked(start, false);
            g.set_blocked(goal, false);
            let field = distance_field(&g, start);
            match astar(&g, start, goal) {
                Some(p) => {
                    assert!((p.cost - field.distance(goal)).abs() < 1e-9);
                    let walked: f64 = p.cells.windows(2).map(|w| g.octile(w[0], w[1])).sum();
                    assert!((walked - p.cost).abs() < 1e-9);
                }
                None => assert!(field.distance(goal).is_infinite()),
            }
        }
    }
}
