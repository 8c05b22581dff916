//! Planning between two world points: snap both ends to free cells, run A*, shortcut the
//! cell path into a few straight segments.

use nalgebra::Point2;
use thiserror::Error;

use super::astar::astar;
use super::grid::{Cell, OccupancyGrid};
use super::smoothing::shortcut;

/// Why no path was planned.
#[derive(Debug, Error, PartialEq)]
pub enum PathError {
    /// The start point lies outside the grid or has no free cell within the snap radius.
    #[error("start ({0:.3}, {1:.3}) is outside the map or has no free cell nearby")]
    StartBlocked(f64, f64),
    /// The goal point lies outside the grid or has no free cell within the snap radius.
    #[error("goal ({0:.3}, {1:.3}) is outside the map or has no free cell nearby")]
    GoalBlocked(f64, f64),
    /// Start and goal are in different free regions.
    #[error("no path from ({0:.3}, {1:.3}) to ({2:.3}, {3:.3})")]
    Unreachable(f64, f64, f64, f64),
}

/// The free cell used for a world point: its own cell, or the nearest free one within
/// `snap_rings` rings (a robot resting close to a wall may stand in an inflated cell).
pub fn snap_to_free(grid: &OccupancyGrid, p: &Point2<f64>, snap_rings: usize) -> Option<Cell> {
    grid.nearest_free(grid.cell_of(p)?, snap_rings)
}

/// A collision-free polyline from `start` to `goal`: the A* cell path, its cells replaced by
/// their centres, the exact start and goal points put at the ends when they stand in free
/// cells, then shortcut by line of sight. Every segment crosses only free cells, except the
/// first (last) one when the start (goal) had to be snapped.
pub fn plan_path(
    grid: &OccupancyGrid,
    start: Point2<f64>,
    goal: Point2<f64>,
    snap_rings: usize,
) -> Result<Vec<Point2<f64>>, PathError> {
    let s =
        snap_to_free(grid, &start, snap_rings).ok_or(PathError::StartBlocked(start.x, start.y))?;
    let g = snap_to_free(grid, &goal, snap_rings).ok_or(PathError::GoalBlocked(goal.x, goal.y))?;
    let cells = astar(grid, s, g)
        .ok_or(PathError::Unreachable(start.x, start.y, goal.x, goal.y))?
        .cells;
    let mut points: Vec<Point2<f64>> = cells.iter().map(|&c| grid.center_of(c)).collect();
    if grid.cell_of(&start) == Some(s) {
        points[0] = start;
    } else {
        points.insert(0, start);
    }
    let last = points.len() - 1;
    if grid.cell_of(&goal) == Some(g) && last > 0 {
        points[last] = goal;
    } else {
        points.push(goal);
    }
    let mut smooth = shortcut(grid, &points);
    smooth.dedup();
    Ok(smooth)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;

    #[test]
    fn plans_through_a_doorway() {
        let walls = [
            Segment::new(Point2::new(5.0, 0.0), Point2::new(5.0, 4.0)),
            Segment::new(Point2::new(5.0, 5.0), Point2::new(5.0, 10.0)),
        ];
        let g = OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(10.0, 10.0),
            0.1,
            &walls,
            &[],
            0.2,
        )
        .unwrap();
        let start = Point2::new(1.0, 1.0);
        let goal = Point2::new(9.0, 1.0);
        let path = plan_path(&g, start, goal, 3).unwrap();
        assert_eq!(path.first(), Some(&start));
        assert_eq!(path.last(), Some(&goal));
        assert!(path.len() >= 3 && path.len() <= 6, "{path:?}");
        for w in path.windows(2) {
            assert!(g.segment_free(&w[0], &w[1]));
        }
        assert!(
            path.iter()
                .any(|p| (p.x - 5.0).abs() < 0.6 && p.y > 4.0 && p.y < 5.0)
        );
    }

    #[test]
    fn snaps_and_reports_failures() {
        let wall = [Segment::new(Point2::new(5.0, 0.0), Point2::new(5.0, 10.0))];
        let g = OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(10.0, 10.0),
            0.1,
            &wall,
            &[],
            0.2,
        )
        .unwrap();
        let near_wall = Point2::new(4.85, 5.0);
        let p = plan_path(&g, near_wall, Point2::new(1.0, 5.0), 5).unwrap();
        assert_eq!(p[0], near_wall);
        assert!(g.is_free(g.cell_of(&p[1]).unwrap()));
        assert_eq!(
            plan_path(&g, Point2::new(1.0, 1.0), Point2::new(9.0, 1.0), 3),
            Err(PathError::Unreachable(1.0, 1.0, 9.0, 1.0))
        );
        assert_eq!(
            plan_path(&g, Point2::new(-1.0, 1.0), Point2::new(2.0, 1.0), 3),
            Err(PathError::StartBlocked(-1.0, 1.0))
        );
        assert_eq!(
            plan_path(&g, Point2::new(1.0, 1.0), Point2::new(5.0, 1.0), 1),
            Err(PathError::GoalBlocked(5.0, 1.0))
        );
    }
}
