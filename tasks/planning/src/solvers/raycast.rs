//! Ray casting: where a ray from a point first meets a segment, a circle or a map of thick
//! walls. A laser scan predicted from a known map is one [`WallMap::cast_fan`].

use nalgebra::{Point2, Vector2};

use super::geometry::Segment;

fn cross(u: &Vector2<f64>, v: &Vector2<f64>) -> f64 {
    u.x * v.y - u.y * v.x
}

/// Distance along the ray from `origin` in the unit direction `dir` to its first point on
/// `segment`, if it meets it. A ray running along a collinear segment meets it at its nearer
/// end (at zero when it starts on it).
pub fn ray_segment(origin: &Point2<f64>, dir: &Vector2<f64>, segment: &Segment) -> Option<f64> {
    let e = segment.b - segment.a;
    let w = segment.a - origin;
    let denom = cross(dir, &e);
    let scale = e.norm().max(1.0);
    if denom.abs() <= 1e-12 * scale {
        if cross(&w, dir).abs() > 1e-12 * scale {
            return None;
        }
        let ta = w.dot(dir);
        let tb = (segment.b - origin).dot(dir);
        let (lo, hi) = (ta.min(tb), ta.max(tb));
        return (hi >= 0.0).then(|| lo.max(0.0));
    }
    let t = cross(&w, &e) / denom;
    let s = cross(&w, dir) / denom;
    (t >= 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
}

/// Distance along the ray from `origin` in the unit direction `dir` to the boundary of the
/// disc of `radius` around `center`, if it meets it; zero when `origin` is inside the disc.
pub fn ray_circle(
    origin: &Point2<f64>,
    dir: &Vector2<f64>,
    center: &Point2<f64>,
    radius: f64,
) -> Option<f64> {
    let w = center - origin;
    let c = w.norm_squared() - radius * radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = w.dot(dir);
    let disc = b * b - c;
    if b <= 0.0 || disc < 0.0 {
        return None;
    }
    Some(b - disc.sqrt())
}

/// A map of walls for ray casting. A wall of thickness `t` is the rectangle around its
/// centre line that extends `t / 2` to either side and beyond either end (the shape the
/// simulator gives its walls); thickness zero keeps the bare segments.
#[derive(Debug, Clone, PartialEq)]
pub struct WallMap {
    edges: Vec<Segment>,
}

impl WallMap {
    /// The map of these wall centre lines, each `thickness` metres thick.
    pub fn new(walls: &[Segment], thickness: f64) -> Self {
        let h = thickness.max(0.0) / 2.0;
        let mut edges = Vec::with_capacity(walls.len() * if h > 0.0 { 4 } else { 1 });
        for w in walls {
            if h == 0.0 {
                edges.push(*w);
                continue;
            }
            let d = w.b - w.a;
            let u = if d.norm() > 0.0 {
                d.normalize()
            } else {
                Vector2::x()
            };
            let (u, n) = (u * h, Vector2::new(-u.y, u.x) * h);
            let corners = [w.a - u - n, w.b + u - n, w.b + u + n, w.a - u + n];
            for i in 0..4 {
                edges.push(Segment::new(corners[i], corners[(i + 1) % 4]));
            }
        }
        Self { edges }
    }

    /// The wall surfaces: the bare segments or the edges of the walls' rectangles.
    pub fn edges(&self) -> &[Segment] {
        &self.edges
    }

    /// Distance from `origin` along direction `angle` (rad, world frame) to the first wall
    /// surface, if one is within `max`.
    pub fn cast(&self, origin: &Point2<f64>, angle: f64, max: f64) -> Option<f64> {
        let dir = Vector2::new(angle.cos(), angle.sin());
        self.edges
            .iter()
            .filter_map(|e| ray_segment(origin, &dir, e))
            .fold(None, |best: Option<f64>, t| {
                Some(best.map_or(t, |b| b.min(t)))
            })
            .filter(|&t| t <= max)
    }

    /// Casts `beams` rays from `origin`, the first at `first` rad and each next one
    /// `increment` rad further counter-clockwise, into `out` (cleared first): one distance
    /// per ray, `f64::INFINITY` where no wall is within `max`. Reusing `out` across calls
    /// makes this allocation-free.
    pub fn cast_fan(
        &self,
        origin: &Point2<f64>,
        first: f64,
        increment: f64,
        beams: usize,
        max: f64,
        out: &mut Vec<f64>,
    ) {
        out.clear();
        out.extend(
            (0..beams)
                .map(|i| self.cast(origin, first + increment * i as f64, max))
                .map(|hit| hit.unwrap_or(f64::INFINITY)),
        );
    }

    /// Distance from `p` to the nearest wall surface (infinite for an empty map).
    pub fn distance_to(&self, p: &Point2<f64>) -> f64 {
        self.edges
            .iter()
            .map(|e| e.distance_to(p))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    #[test]
    fn ray_meets_segment_ahead_only() {
        let wall = Segment::new(p(2.0, -1.0), p(2.0, 1.0));
        let o = p(0.0, 0.0);
        assert!((ray_segment(&o, &Vector2::x(), &wall).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(ray_segment(&o, &-Vector2::x(), &wall), None);
        assert_eq!(ray_segment(&o, &Vector2::y(), &wall), None);
        let to_end = Vector2::new(2.0, 1.0).normalize();
        let t = ray_segment(&o, &to_end, &wall).unwrap();
        assert!((t - 5.0_f64.sqrt()).abs() < 1e-12, "{t}");
        let steep = Vector2::new(2.0, 1.1).normalize();
        assert_eq!(ray_segment(&o, &steep, &wall), None, "passes above the end");
    }

    #[test]
    fn ray_along_collinear_segment_meets_nearer_end() {
        let s = Segment::new(p(3.0, 0.0), p(5.0, 0.0));
        let o = p(0.0, 0.0);
        assert!((ray_segment(&o, &Vector2::x(), &s).unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(ray_segment(&o, &-Vector2::x(), &s), None);
        assert_eq!(ray_segment(&p(4.0, 0.0), &Vector2::x(), &s), Some(0.0));
        let parallel = Segment::new(p(3.0, 1.0), p(5.0, 1.0));
        assert_eq!(ray_segment(&o, &Vector2::x(), &parallel), None);
    }

    #[test]
    fn ray_meets_circle_front() {
        let o = p(0.0, 0.0);
        let c = p(3.0, 0.0);
        assert!((ray_circle(&o, &Vector2::x(), &c, 0.5).unwrap() - 2.5).abs() < 1e-12);
        assert_eq!(ray_circle(&o, &-Vector2::x(), &c, 0.5), None);
        assert_eq!(ray_circle(&o, &Vector2::y(), &c, 0.5), None);
        assert_eq!(ray_circle(&p(3.1, 0.0), &Vector2::y(), &c, 0.5), Some(0.0));
        let off_centre = ray_circle(&p(0.0, 0.3), &Vector2::x(), &c, 0.5).unwrap();
        assert!((off_centre - 2.6).abs() < 1e-12, "{off_centre}");
        assert_eq!(ray_circle(&p(0.0, 0.6), &Vector2::x(), &c, 0.5), None);
    }

    #[test]
    fn thick_walls_are_rectangles_past_their_ends() {
        let map = WallMap::new(&[Segment::new(p(0.0, 2.0), p(4.0, 2.0))], 0.2);
        assert_eq!(map.edges().len(), 4);
        let o = p(1.0, 0.0);
        assert!((map.cast(&o, FRAC_PI_2, 8.0).unwrap() - 1.9).abs() < 1e-12);
        assert_eq!(map.cast(&o, FRAC_PI_2, 1.5), None, "beyond the range");
        // The wall reaches 0.1 m past its end at x = 4.
        assert!(map.cast(&p(4.05, 0.0), FRAC_PI_2, 8.0).is_some());
        assert_eq!(map.cast(&p(4.15, 0.0), FRAC_PI_2, 8.0), None);
        assert!((map.distance_to(&p(2.0, 3.0)) - 0.9).abs() < 1e-12);
        let bare = WallMap::new(&[Segment::new(p(0.0, 2.0), p(4.0, 2.0))], 0.0);
        assert!((bare.cast(&o, FRAC_PI_2, 8.0).unwrap() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn fan_from_inside_a_square_room() {
        let walls = [
            Segment::new(p(0.0, 0.0), p(4.0, 0.0)),
            Segment::new(p(4.0, 0.0), p(4.0, 4.0)),
            Segment::new(p(4.0, 4.0), p(0.0, 4.0)),
            Segment::new(p(0.0, 4.0), p(0.0, 0.0)),
        ];
        let map = WallMap::new(&walls, 0.0);
        let mut out = vec![7.0; 3];
        map.cast_fan(&p(1.0, 2.0), -PI, FRAC_PI_2, 4, 8.0, &mut out);
        let want = [1.0, 2.0, 3.0, 2.0];
        assert_eq!(out.len(), 4);
        for (got, want) in out.iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{out:?}");
        }
        map.cast_fan(&p(1.0, 2.0), 0.0, 0.0, 1, 2.5, &mut out);
        assert_eq!(out, vec![f64::INFINITY]);
    }
}
