//! Path smoothing by line-of-sight shortcutting: drop every waypoint the robot can skip on
//! a straight segment through free cells.

use nalgebra::Point2;

use super::grid::OccupancyGrid;

/// The waypoints of `path` that remain after shortcutting: from each kept waypoint, the
/// path goes straight to the farthest later waypoint still visible along the path. The
/// first and last points are always kept; each new segment crosses only free cells.
pub fn shortcut(grid: &OccupancyGrid, path: &[Point2<f64>]) -> Vec<Point2<f64>> {
    let Some((&first, _)) = path.split_first() else {
        return Vec::new();
    };
    let mut kept = vec![first];
    let mut anchor = 0;
    for k in 1..path.len() - 1 {
        if !grid.segment_free(&path[anchor], &path[k + 1]) {
            kept.push(path[k]);
            anchor = k;
        }
    }
    if path.len() > 1 {
        kept.push(path[path.len() - 1]);
    }
    kept
}

/// Total length of a polyline.
pub fn polyline_length(path: &[Point2<f64>]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::astar::astar;
    use crate::solvers::grid::Cell;

    #[test]
    fn straightens_a_staircase_and_keeps_corners() {
        let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(10.0, 10.0), 1.0).unwrap();
        let stairs: Vec<Point2<f64>> = (0..6)
            .flat_map(|i| [(i, i), (i + 1, i)])
            .map(|(x, y)| g.center_of(Cell::new(x, y)))
            .collect();
        let straight = shortcut(&g, &stairs);
        assert_eq!(straight, vec![stairs[0], *stairs.last().unwrap()]);
        for y in 1..10 {
            g.set_blocked(Cell::new(5, y), true);
        }
        let cells = astar(&g, Cell::new(2, 8), Cell::new(8, 8)).unwrap().cells;
        let around: Vec<Point2<f64>> = cells.iter().map(|&c| g.center_of(c)).collect();
        let kept = shortcut(&g, &around);
        assert!(kept.len() >= 3 && kept.len() < around.len());
        assert!(kept.iter().any(|p| p.y < 2.0), "passes below the wall");
        for w in kept.windows(2) {
            assert!(g.segment_free(&w[0], &w[1]));
        }
        assert!(polyline_length(&kept) <= polyline_length(&around));
    }

    #[test]
    fn short_inputs() {
        let g = OccupancyGrid::free(Point2::origin(), Point2::new(2.0, 2.0), 1.0).unwrap();
        assert!(shortcut(&g, &[]).is_empty());
        let one = [Point2::new(0.5, 0.5)];
        assert_eq!(shortcut(&g, &one), one.to_vec());
        assert_eq!(
            polyline_length(&[Point2::new(0.0, 0.0), Point2::new(3.0, 4.0)]),
            5.0
        );
    }
}
