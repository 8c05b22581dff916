//! The problem generator: from the sensed map (an occupancy grid), the robot position and
//! the targets to a tour problem whose costs are grid path lengths.

use nalgebra::Point2;

use super::error::TourError;
use super::problem::{TourProblem, Waypoint};
use crate::solvers::distances::distance_matrix;
use crate::solvers::grid::OccupancyGrid;
use crate::solvers::path_planner::snap_to_free;

/// Name of the robot's start waypoint in generated problems.
pub const START_WAYPOINT: &str = "start";

/// The tour problem for a robot at `robot` that must visit `targets`: waypoint 0 is the
/// robot (named [`START_WAYPOINT`]), then the targets in the given order; the cost of a
/// move is the shortest 8-connected grid path length between the cells of the two places
/// (points in inflated cells are snapped to a free cell within `snap_rings` rings).
pub fn generate_problem(
    grid: &OccupancyGrid,
    robot: Point2<f64>,
    targets: &[Waypoint],
    snap_rings: usize,
) -> Result<TourProblem, TourError> {
    let start =
        snap_to_free(grid, &robot, snap_rings).ok_or(TourError::StartBlocked(robot.x, robot.y))?;
    let mut cells = vec![start];
    for t in targets {
        let cell = snap_to_free(grid, &t.position, snap_rings)
            .ok_or_else(|| TourError::TargetBlocked(t.name.clone()))?;
        cells.push(cell);
    }
    let costs = distance_matrix(grid, &cells);
    if let Some(t) = (1..cells.len()).find(|&j| costs[(0, j)].is_infinite()) {
        return Err(TourError::TargetUnreachable(targets[t - 1].name.clone()));
    }
    let waypoints = std::iter::once(Waypoint::new(START_WAYPOINT, robot))
        .chain(targets.iter().cloned())
        .collect();
    TourProblem::new(waypoints, costs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;
    use crate::solvers::tour::held_karp::plan_tour;

    fn two_rooms() -> OccupancyGrid {
        let walls = [
            Segment::new(Point2::new(5.0, 0.0), Point2::new(5.0, 4.0)),
            Segment::new(Point2::new(5.0, 5.0), Point2::new(5.0, 8.0)),
            Segment::new(Point2::new(8.0, 6.0), Point2::new(10.0, 6.0)),
            Segment::new(Point2::new(8.0, 6.0), Point2::new(8.0, 8.0)),
        ];
        OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(10.0, 8.0),
            0.1,
            &walls,
            &[],
            0.2,
        )
        .unwrap()
    }

    #[test]
    fn costs_are_path_lengths_through_the_door() {
        let g = two_rooms();
        let targets = [
            Waypoint::new("left", Point2::new(4.0, 1.0)),
            Waypoint::new("right", Point2::new(6.0, 1.0)),
        ];
        let p = generate_problem(&g, Point2::new(1.0, 1.0), &targets, 3).unwrap();
        assert_eq!(p.waypoints()[0].name, START_WAYPOINT);
        assert_eq!(p.waypoints()[2], targets[1]);
        assert!((p.cost(0, 1) - 3.0).abs() < 0.05);
        // Left to right goes through the door at y in 4..5: at least 2 * 3.5 m.
        assert!(p.cost(1, 2) > 7.0, "{}", p.cost(1, 2));
        let plan = plan_tour(&p).unwrap();
        assert_eq!(plan.order, vec![1, 2]);
    }

    #[test]
    fn reports_bad_places_by_name() {
        let g = two_rooms();
        let boxed = [Waypoint::new("closet", Point2::new(9.0, 7.0))];
        assert_eq!(
            generate_problem(&g, Point2::new(1.0, 1.0), &boxed, 3),
            Err(TourError::TargetUnreachable("closet".into()))
        );
        let in_wall = [Waypoint::new("wall", Point2::new(5.0, 2.0))];
        assert_eq!(
            generate_problem(&g, Point2::new(1.0, 1.0), &in_wall, 1),
            Err(TourError::TargetBlocked("wall".into()))
        );
        assert_eq!(
            generate_problem(&g, Point2::new(-3.0, 1.0), &[], 3),
            Err(TourError::StartBlocked(-3.0, 1.0))
        );
        let dup = [Waypoint::new("start", Point2::new(2.0, 2.0))];
        assert_eq!(
            generate_problem(&g, Point2::new(1.0, 1.0), &dup, 3),
            Err(TourError::DuplicateName("start".into()))
        );
    }
}
