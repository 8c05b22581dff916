//! The known map's occupancy grid: its walls rasterized and inflated for the robot.

use nalgebra::Point2;
use planning::solvers::grid::{GridError, OccupancyGrid};
use sim::KnownMap;

use super::walls::segments;

/// Cell size of the planning grid, metres.
pub const RESOLUTION: f64 = 0.05;
/// Clearance kept from walls beyond the robot's radius and half the wall thickness, metres.
pub const MARGIN: f64 = 0.1;
/// The wider clearance of [`crowded`], metres: moving obstacles push the robot towards
/// walls.
pub const CROWDED_MARGIN: f64 = 0.15;
/// How many rings of cells a point in an inflated cell is snapped over to a free one.
pub const SNAP_RINGS: usize = 6;

/// The known map's walls rasterized at [`RESOLUTION`] and inflated for a robot of
/// `robot_radius` by the radius, half the wall thickness and [`MARGIN`].
pub fn grid(map: &KnownMap, robot_radius: f64) -> Result<OccupancyGrid, GridError> {
    inflated_grid(map, robot_radius, MARGIN)
}

/// The known map's walls rasterized and inflated for a robot of `robot_radius`, with
/// [`CROWDED_MARGIN`]'s wider clearance, for a floor where obstacles move (tasks 2 and 5).
pub fn crowded(map: &KnownMap, robot_radius: f64) -> Result<OccupancyGrid, GridError> {
    inflated_grid(map, robot_radius, CROWDED_MARGIN)
}

/// [`grid`] with another clearance `margin` than [`MARGIN`].
pub fn inflated_grid(
    map: &KnownMap,
    robot_radius: f64,
    margin: f64,
) -> Result<OccupancyGrid, GridError> {
    OccupancyGrid::from_geometry(
        Point2::origin(),
        Point2::new(map.width, map.height),
        RESOLUTION,
        &segments(&map.walls),
        &[],
        robot_radius + map.wall_thickness / 2.0 + margin,
    )
}
