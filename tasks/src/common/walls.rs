//! The known map's walls as the planners' geometry.

use planning::solvers::geometry::Segment;
use sim::Wall;

/// Walls as segments (their centre lines).
pub fn segments(walls: &[Wall]) -> Vec<Segment> {
    walls.iter().map(|w| Segment::new(w.a, w.b)).collect()
}
