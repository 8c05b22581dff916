//! Plain 2-D shapes a map is made of (wall segments and polygons) and their distance queries.

use nalgebra::Point2;

/// A straight wall between two points (metres, world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// One end.
    pub a: Point2<f64>,
    /// The other end.
    pub b: Point2<f64>,
}

impl Segment {
    /// The segment from `a` to `b`.
    pub fn new(a: Point2<f64>, b: Point2<f64>) -> Self {
        Self { a, b }
    }

    /// Euclidean distance from `p` to the closest point of the segment.
    pub fn distance_to(&self, p: &Point2<f64>) -> f64 {
        let ab = self.b - self.a;
        let len2 = ab.norm_squared();
        let t = if len2 > 0.0 {
            ((p - self.a).dot(&ab) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (self.a + ab * t)).norm()
    }

    /// Axis-aligned bounding box as (min corner, max corner).
    pub fn bounds(&self) -> (Point2<f64>, Point2<f64>) {
        (self.a.inf(&self.b), self.a.sup(&self.b))
    }
}

/// A simple polygon (solid obstacle), vertices in order, implicitly closed.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    /// The vertices, in either winding order.
    pub vertices: Vec<Point2<f64>>,
}

impl Polygon {
    /// The polygon with these vertices.
    pub fn new(vertices: Vec<Point2<f64>>) -> Self {
        Self { vertices }
    }

    /// The axis-aligned rectangle with corners `min` and `max`.
    pub fn rectangle(min: Point2<f64>, max: Point2<f64>) -> Self {
        Self::new(vec![
            min,
            Point2::new(max.x, min.y),
            max,
            Point2::new(min.x, max.y),
        ])
    }

    /// The boundary edges.
    pub fn edges(&self) -> impl Iterator<Item = Segment> + '_ {
        let n = self.vertices.len();
        (0..n).map(move |i| Segment::new(self.vertices[i], self.vertices[(i + 1) % n]))
    }

    /// Whether `p` lies inside (even-odd rule; points on the boundary may go either way).
    pub fn contains(&self, p: &Point2<f64>) -> bool {
        let mut inside = false;
        for e in self.edges() {
            if (e.a.y > p.y) != (e.b.y > p.y) {
                let x = e.a.x + (p.y - e.a.y) / (e.b.y - e.a.y) * (e.b.x - e.a.x);
                if p.x < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Distance from `p` to the polygon as a solid: zero inside, else distance to the boundary.
    pub fn distance_to(&self, p: &Point2<f64>) -> f64 {
        if self.contains(p) {
            return 0.0;
        }
        self.edges()
            .map(|e| e.distance_to(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// Axis-aligned bounding box as (min corner, max corner); `None` without vertices.
    pub fn bounds(&self) -> Option<(Point2<f64>, Point2<f64>)> {
        let first = *self.vertices.first()?;
        Some(
            self.vertices
                .iter()
                .fold((first, first), |(lo, hi), v| (lo.inf(v), hi.sup(v))),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_distance_interior_and_ends() {
        let s = Segment::new(Point2::new(0.0, 0.0), Point2::new(2.0, 0.0));
        assert!((s.distance_to(&Point2::new(1.0, 3.0)) - 3.0).abs() < 1e-12);
        assert!((s.distance_to(&Point2::new(5.0, 4.0)) - 5.0).abs() < 1e-12);
        assert!((s.distance_to(&Point2::new(-1.0, 0.0)) - 1.0).abs() < 1e-12);
        let dot = Segment::new(Point2::new(1.0, 1.0), Point2::new(1.0, 1.0));
        assert!((dot.distance_to(&Point2::new(4.0, 5.0)) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn polygon_contains_and_distance() {
        let tri = Polygon::new(vec![
            Point2::new(0.0, 0.0),
            Point2::new(4.0, 0.0),
            Point2::new(0.0, 4.0),
        ]);
        assert!(tri.contains(&Point2::new(1.0, 1.0)));
        assert!(!tri.contains(&Point2::new(3.0, 3.0)));
        assert_eq!(tri.distance_to(&Point2::new(1.0, 1.0)), 0.0);
        assert!((tri.distance_to(&Point2::new(-2.0, 1.0)) - 2.0).abs() < 1e-12);
        assert!((tri.distance_to(&Point2::new(3.0, 3.0)) - 2.0_f64.sqrt()).abs() < 1e-12);
        let rect = Polygon::rectangle(Point2::new(1.0, 2.0), Point2::new(3.0, 5.0));
        assert_eq!(
            rect.bounds(),
            Some((Point2::new(1.0, 2.0), Point2::new(3.0, 5.0)))
        );
        assert!(rect.contains(&Point2::new(2.0, 4.0)));
    }
}
