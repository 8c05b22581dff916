//! The known map's walls as the planners' geometry.

use planning::solvers::geometry::Segment;
use planning::solvers::raycast::WallMap;
use sim::{KnownMap, Wall};

/// Walls as segments (their centre lines).
pub fn segments(walls: &[Wall]) -> Vec<Segment> {
    walls.iter().map(|w| Segment::new(w.a, w.b)).collect()
}

/// The known map's walls for ray casting (their true thickness).
pub fn wall_map(map: &KnownMap) -> WallMap {
    WallMap::new(&segments(&map.walls), map.wall_thickness)
}
