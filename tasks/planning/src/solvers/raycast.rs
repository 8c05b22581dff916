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

/// Rounding slack of the culling tests, metres: a wall surface is passed over only when
/// it is farther than this from where a ray could meet it. Float errors in the hit tests
/// are some 1e-14 m on a map of tens of metres, so culling never drops a surface the full
/// test would hit, and a cast gives the bits the test of every surface gives.
const SLACK: f64 = 1e-6;

/// Angular slack of the fan's culling, rad (far above the rounding of `atan2`).
const ANGLE_SLACK: f64 = 1e-6;

/// A surface this close to a fan's origin may meet any of its rays.
const NEAR: f64 = 1e-3;

/// A map of walls for ray casting. A wall of thickness `t` is the rectangle around its
/// centre line that extends `t / 2` to either side and beyond either end (the shape the
/// simulator gives its walls); thickness zero keeps the bare segments.
///
/// Every query tests the surfaces in their order and keeps the nearest hit, as a test of
/// every surface would; it only skips, with slack, the surfaces whose bounding box is out
/// of the ray's reach (or, for a fan, out of a ray's angular span), so the answers are
/// those of the full test bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct WallMap {
    edges: Vec<Segment>,
    /// Each edge's bounding box, (min, max).
    boxes: Vec<(Point2<f64>, Point2<f64>)>,
    /// The surfaces that may be nearest to a point, per cell of a grid over the map.
    nearest: NearestIndex,
}

/// Cells at most in the [`NearestIndex`] (the cells grow on larger maps).
const MAX_CELLS: f64 = 65536.0;

/// A grid over the surfaces' extent listing, per cell, every surface that can be the
/// nearest one to a point of the cell: those whose bounding box is within `U` of the
/// cell, where `U` bounds the nearest distance from anywhere in the cell (the nearest
/// distance from its centre plus half its diagonal, distances being 1-Lipschitz).
#[derive(Debug, Clone, PartialEq)]
struct NearestIndex {
    origin: Point2<f64>,
    cell: f64,
    cols: usize,
    rows: usize,
    /// Where each cell's surfaces start in `ids` (one more entry than cells).
    starts: Vec<usize>,
    ids: Vec<u32>,
}

/// Distance between two axis-aligned boxes, (min, max) each.
fn box_gap(a: &(Point2<f64>, Point2<f64>), b: &(Point2<f64>, Point2<f64>)) -> f64 {
    let dx = (a.0.x - b.1.x).max(b.0.x - a.1.x).max(0.0);
    let dy = (a.0.y - b.1.y).max(b.0.y - a.1.y).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

impl NearestIndex {
    fn new(edges: &[Segment], boxes: &[(Point2<f64>, Point2<f64>)]) -> Self {
        let mut index = NearestIndex {
            origin: Point2::origin(),
            cell: 1.0,
            cols: 0,
            rows: 0,
            starts: vec![0],
            ids: Vec::new(),
        };
        let Some(lo) = boxes.iter().map(|b| b.0).reduce(|a, b| a.inf(&b)) else {
            return index;
        };
        let hi = boxes.iter().map(|b| b.1).fold(lo, |a, b| a.sup(&b));
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        if !(w.is_finite() && h.is_finite()) {
            return index;
        }
        let cell = 0.5_f64.max(((w + 1.0) * (h + 1.0) / MAX_CELLS).sqrt());
        index.origin = lo - Vector2::new(cell, cell);
        index.cell = cell;
        index.cols = ((w / cell).ceil() as usize) + 2;
        index.rows = ((h / cell).ceil() as usize) + 2;
        let reach = cell * std::f64::consts::FRAC_1_SQRT_2;
        for r in 0..index.rows {
            for c in 0..index.cols {
                let min = index.origin + Vector2::new(c as f64, r as f64) * cell;
                let rect = (min, min + Vector2::new(cell, cell));
                let centre = min + Vector2::new(cell, cell) / 2.0;
                let bound = edges
                    .iter()
                    .map(|e| e.distance_to(&centre))
                    .fold(f64::INFINITY, f64::min)
                    + reach
                    + SLACK;
                index.ids.extend(
                    (0..edges.len())
                        .filter(|&i| box_gap(&boxes[i], &rect) <= bound)
                        .map(|i| i as u32),
                );
                index.starts.push(index.ids.len());
            }
        }
        index
    }

    /// The surfaces that may be nearest to `p`, `None` outside the grid.
    fn candidates(&self, p: &Point2<f64>) -> Option<&[u32]> {
        let (x, y) = (
            (p.x - self.origin.x) / self.cell,
            (p.y - self.origin.y) / self.cell,
        );
        if !(x >= 0.0 && y >= 0.0) {
            return None;
        }
        let (c, r) = (x as usize, y as usize);
        if c >= self.cols || r >= self.rows {
            return None;
        }
        let k = r * self.cols + c;
        Some(&self.ids[self.starts[k]..self.starts[k + 1]])
    }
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
        let boxes: Vec<_> = edges.iter().map(Segment::bounds).collect();
        let nearest = NearestIndex::new(&edges, &boxes);
        Self {
            edges,
            boxes,
            nearest,
        }
    }

    /// The wall surfaces: the bare segments or the edges of the walls' rectangles.
    pub fn edges(&self) -> &[Segment] {
        &self.edges
    }

    /// Distance from `origin` along direction `angle` (rad, world frame) to the first wall
    /// surface, if one is within `max`.
    pub fn cast(&self, origin: &Point2<f64>, angle: f64, max: f64) -> Option<f64> {
        let dir = Vector2::new(angle.cos(), angle.sin());
        let mut best: Option<f64> = None;
        if max.is_finite() {
            let end = origin + dir * max;
            let (lo, hi) = (origin.inf(&end), origin.sup(&end));
            for (e, (min, max)) in self.edges.iter().zip(&self.boxes) {
                let apart = min.x > hi.x + SLACK
                    || min.y > hi.y + SLACK
                    || max.x < lo.x - SLACK
                    || max.y < lo.y - SLACK;
                if !apart && let Some(t) = ray_segment(origin, &dir, e) {
                    best = Some(best.map_or(t, |b| b.min(t)));
                }
            }
        } else {
            for e in &self.edges {
                if let Some(t) = ray_segment(origin, &dir, e) {
                    best = Some(best.map_or(t, |b| b.min(t)));
                }
            }
        }
        best.filter(|&t| t <= max)
    }

    /// Casts `beams` rays from `origin`, the first at `first` rad and each next one
    /// `increment` rad further counter-clockwise, into `out` (cleared first): one distance
    /// per ray, `f64::INFINITY` where no wall is within `max`. `directions` is scratch
    /// space for the rays' directions; reusing both across calls makes this
    /// allocation-free.
    ///
    /// Surface by surface, only the rays within the surface's angular span from `origin`
    /// (widened by a ray on either side) are tested, which gives each ray the distance
    /// [`WallMap::cast`] gives it.
    #[allow(clippy::too_many_arguments)]
    pub fn cast_fan(
        &self,
        origin: &Point2<f64>,
        first: f64,
        increment: f64,
        beams: usize,
        max: f64,
        out: &mut Vec<f64>,
        directions: &mut Vec<Vector2<f64>>,
    ) {
        out.clear();
        directions.clear();
        directions.extend((0..beams).map(|i| {
            let angle = first + increment * i as f64;
            Vector2::new(angle.cos(), angle.sin())
        }));
        out.resize(beams, f64::INFINITY);
        let ordinary = increment > 0.0
            && first.is_finite()
            && increment.is_finite()
            && origin.x.is_finite()
            && origin.y.is_finite();
        let tau = std::f64::consts::TAU;
        for e in &self.edges {
            let distance = e.distance_to(origin);
            if distance > max + SLACK {
                continue;
            }
            if !ordinary || distance < NEAR {
                hit_rays(origin, e, directions, out, 0..beams);
                continue;
            }
            let (a, b) = (e.a - origin, e.b - origin);
            let (ta, tb) = (a.y.atan2(a.x), b.y.atan2(b.x));
            let sweep = (tb - ta + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI;
            let lo = ta.min(ta + sweep) - ANGLE_SLACK;
            let width = sweep.abs() + 2.0 * ANGLE_SLACK;
            // Ray i points at first + increment * i, which is within the span when it is
            // lo + 2 pi k + [0, width] for some integer k.
            let start = (lo - first).rem_euclid(tau) / increment;
            let (period, span) = (tau / increment, width / increment);
            let mut k = -1.0;
            loop {
                let from = start + k * period;
                if from - 1.0 >= beams as f64 {
                    break;
                }
                let to = from + span;
                if to + 1.0 >= 0.0 {
                    let i0 = (from.ceil() - 1.0).max(0.0) as usize;
                    let i1 = ((to.floor() + 2.0).max(0.0) as usize).min(beams);
                    hit_rays(origin, e, directions, out, i0..i1);
                }
                k += 1.0;
            }
        }
        for d in out.iter_mut() {
            if *d > max {
                *d = f64::INFINITY;
            }
        }
    }

    /// Distance from `p` to the nearest wall surface (infinite for an empty map).
    pub fn distance_to(&self, p: &Point2<f64>) -> f64 {
        // Any surface whose computed distance could be the least is among the candidates
        // (the slack is far above the rounding), and the least of non-negative distances
        // has the same bits in any order.
        if let Some(ids) = self.nearest.candidates(p) {
            return ids
                .iter()
                .map(|&i| self.edges[i as usize].distance_to(p))
                .fold(f64::INFINITY, f64::min);
        }
        // The nearest box first, then every surface whose box may be nearer than the best
        // distance so far (distances are never negative, so the order of the minimum does
        // not change its bits).
        let box_distance2 = |(min, max): &(Point2<f64>, Point2<f64>)| {
            let dx = (min.x - p.x).max(p.x - max.x).max(0.0);
            let dy = (min.y - p.y).max(p.y - max.y).max(0.0);
            dx * dx + dy * dy
        };
        let Some((nearest, _)) = self
            .boxes
            .iter()
            .map(box_distance2)
            .enumerate()
            .min_by(|(_, a), (_, b)| a.total_cmp(b))
        else {
            return f64::INFINITY;
        };
        let mut best = self.edges[nearest].distance_to(p);
        for (e, b) in self.edges.iter().zip(&self.boxes) {
            let reach = best + SLACK;
            if box_distance2(b) <= reach * reach {
                best = best.min(e.distance_to(p));
            }
        }
        best
    }
}

/// Angular sectors of a [`View`].
const VIEW_SECTORS: usize = 512;

/// The wall surfaces as seen from one point, sorted into angular sectors: for many casts
/// from the same origin (the lines of sight from one place to many others).
///
/// A surface within the view's reach goes into every sector its angular span from the
/// origin touches (widened by [`ANGLE_SLACK`] and by one sector on either side), or into
/// all of them when it passes within [`NEAR`] of the origin; a cast tests only the
/// surfaces of its angle's sector, in their order. Every surface a ray meets lies in its
/// angle's sector, so [`View::cast`] gives the bits [`WallMap::cast`] gives.
#[derive(Debug, Clone, PartialEq)]
pub struct View<'a> {
    map: &'a WallMap,
    origin: Point2<f64>,
    reach: f64,
    /// Where each sector's surfaces start in `ids` (one more entry than sectors).
    starts: Vec<u32>,
    ids: Vec<u32>,
}

/// The sector of an angle, rad (any angle; sector 0 starts at -pi).
fn sector_of(angle: f64) -> usize {
    let width = std::f64::consts::TAU / VIEW_SECTORS as f64;
    let turned = (angle + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU);
    ((turned / width) as usize).min(VIEW_SECTORS - 1)
}

impl WallMap {
    /// The view from `origin` for casts up to `reach` metres.
    pub fn view(&self, origin: &Point2<f64>, reach: f64) -> View<'_> {
        let tau = std::f64::consts::TAU;
        let width = tau / VIEW_SECTORS as f64;
        let ordinary = origin.x.is_finite() && origin.y.is_finite();
        // Each surface within reach, with the first of its sectors and their count.
        let mut spans: Vec<(u32, usize, usize)> = Vec::with_capacity(self.edges.len());
        for (i, e) in self.edges.iter().enumerate() {
            let distance = e.distance_to(origin);
            if distance > reach + SLACK {
                continue;
            }
            if !ordinary || distance < NEAR {
                spans.push((i as u32, 0, VIEW_SECTORS));
                continue;
            }
            let (a, b) = (e.a - origin, e.b - origin);
            let ta = a.y.atan2(a.x);
            let sweep =
                (b.y.atan2(b.x) - ta + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI;
            let lo = ta.min(ta + sweep) - ANGLE_SLACK;
            let span = sweep.abs() + 2.0 * ANGLE_SLACK;
            let count = ((span / width).ceil() as usize + 3).min(VIEW_SECTORS);
            spans.push((i as u32, sector_of(lo) + VIEW_SECTORS - 1, count));
        }
        let sectors = |&(_, first, count): &(u32, usize, usize)| {
            (first..first + count).map(|k| k % VIEW_SECTORS)
        };
        let mut starts = vec![0u32; VIEW_SECTORS + 1];
        for k in spans.iter().flat_map(sectors) {
            starts[k + 1] += 1;
        }
        for k in 0..VIEW_SECTORS {
            starts[k + 1] += starts[k];
        }
        let mut fill = starts.clone();
        let mut ids = vec![0u32; starts[VIEW_SECTORS] as usize];
        for span in &spans {
            for k in sectors(span) {
                ids[fill[k] as usize] = span.0;
                fill[k] += 1;
            }
        }
        View {
            map: self,
            origin: *origin,
            reach,
            starts,
            ids,
        }
    }
}

impl View<'_> {
    /// [`WallMap::cast`] from the view's origin along `angle` up to `max`, for `max` up to
    /// the view's reach (beyond it, the map's own cast).
    pub fn cast(&self, angle: f64, max: f64) -> Option<f64> {
        if max.is_nan() || max > self.reach || !angle.is_finite() {
            return self.map.cast(&self.origin, angle, max);
        }
        let dir = Vector2::new(angle.cos(), angle.sin());
        let k = sector_of(angle);
        let ids = &self.ids[self.starts[k] as usize..self.starts[k + 1] as usize];
        let mut best: Option<f64> = None;
        for &i in ids {
            if let Some(t) = ray_segment(&self.origin, &dir, &self.map.edges[i as usize]) {
                best = Some(best.map_or(t, |b| b.min(t)));
            }
        }
        best.filter(|&t| t <= max)
    }
}

/// Folds the hits of rays `rays` on `edge` into their nearest distances so far.
fn hit_rays(
    origin: &Point2<f64>,
    edge: &Segment,
    directions: &[Vector2<f64>],
    out: &mut [f64],
    rays: std::ops::Range<usize>,
) {
    for (dir, best) in directions[rays.clone()].iter().zip(&mut out[rays]) {
        if let Some(t) = ray_segment(origin, dir, edge) {
            *best = best.min(t);
        }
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

    /// The full tests the culled queries must equal: every surface, nearest hit kept.
    fn cast_every(map: &WallMap, origin: &Point2<f64>, angle: f64, max: f64) -> Option<f64> {
        let dir = Vector2::new(angle.cos(), angle.sin());
        map.edges()
            .iter()
            .filter_map(|e| ray_segment(origin, &dir, e))
            .fold(None, |best: Option<f64>, t| {
                Some(best.map_or(t, |b| b.min(t)))
            })
            .filter(|&t| t <= max)
    }

    fn distance_every(map: &WallMap, p: &Point2<f64>) -> f64 {
        map.edges()
            .iter()
            .map(|e| e.distance_to(p))
            .fold(f64::INFINITY, f64::min)
    }

    fn bits(d: Option<f64>) -> Option<u64> {
        d.map(f64::to_bits)
    }

    /// The map of random walls `(ax, ay, bx, by)` of `thickness`.
    fn room(walls: &[(f64, f64, f64, f64)], thickness: f64) -> WallMap {
        let walls: Vec<Segment> = walls
            .iter()
            .map(|&(ax, ay, bx, by)| Segment::new(p(ax, ay), p(bx, by)))
            .collect();
        WallMap::new(&walls, thickness)
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

        /// Random rooms of thick walls, rays aimed anywhere and right at the surfaces'
        /// corners: the culled queries give the full tests' bits.
        #[test]
        fn culled_queries_equal_the_full_tests(
            walls in proptest::collection::vec((0.0..20.0f64, 0.0..15.0f64, 0.0..20.0f64, 0.0..15.0f64), 1..30),
            thickness in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.05..0.3f64],
            origin in (0.0..20.0f64, 0.0..15.0f64),
            first in -7.0..7.0f64,
            beams in 1usize..400,
            increment in 0.001..0.1f64,
            max in proptest::prop_oneof![proptest::strategy::Just(f64::INFINITY), 0.5..12.0f64],
            probes in proptest::collection::vec((-5.0..25.0f64, -5.0..20.0f64), 32),
        ) {
            let map = room(&walls, thickness);
            let o = p(origin.0, origin.1);
            proptest::prop_assert_eq!(fan_mismatch(&map, &o, first, increment, beams, max), None);
            let corners = map.edges().iter().flat_map(|e| [e.a, e.b]);
            for target in corners.take(40) {
                let d = target - o;
                let angle = d.y.atan2(d.x);
                for a in [angle, angle + 1e-12, angle - 1e-12, first] {
                    proptest::prop_assert_eq!(bits(map.cast(&o, a, max)), bits(cast_every(&map, &o, a, max)));
                    proptest::prop_assert_eq!(bits(map.cast(&o, a, d.norm())), bits(cast_every(&map, &o, a, d.norm())));
                }
                let on = target + (o - target) * 1e-9;
                proptest::prop_assert_eq!(map.distance_to(&on).to_bits(), distance_every(&map, &on).to_bits());
            }
            for q in probes.iter().map(|&(x, y)| p(x, y)).chain([o]) {
                proptest::prop_assert_eq!(map.distance_to(&q).to_bits(), distance_every(&map, &q).to_bits());
            }
        }

        /// Random rooms: a view's casts, aimed anywhere, at the surfaces' corners and at
        /// random points (their length the point's distance), give the map's bits.
        #[test]
        fn views_cast_as_the_map(
            walls in proptest::collection::vec((0.0..20.0f64, 0.0..15.0f64, 0.0..20.0f64, 0.0..15.0f64), 1..30),
            thickness in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.05..0.3f64],
            origin in (0.0..20.0f64, 0.0..15.0f64),
            reach in 0.5..25.0f64,
            angles in proptest::collection::vec(-10.0..10.0f64, 16),
            probes in proptest::collection::vec((-5.0..25.0f64, -5.0..20.0f64), 32),
        ) {
            let map = room(&walls, thickness);
            let o = p(origin.0, origin.1);
            let view = map.view(&o, reach);
            let corners = map.edges().iter().flat_map(|e| [e.a, e.b]);
            let points = corners.take(40).chain(probes.iter().map(|&(x, y)| p(x, y)));
            for target in points {
                let d = target - o;
                let angle = d.y.atan2(d.x);
                for a in [angle, angle + 1e-12, angle - 1e-12] {
                    for m in [d.norm(), reach, reach * 0.5, reach * 2.0, f64::INFINITY] {
                        proptest::prop_assert_eq!(bits(view.cast(a, m)), bits(map.cast(&o, a, m)));
                    }
                }
            }
            for &a in &angles {
                proptest::prop_assert_eq!(bits(view.cast(a, reach)), bits(map.cast(&o, a, reach)));
            }
        }
    }

    /// The walls around the 4 m square room from the origin.
    fn square_room() -> [Segment; 4] {
        [
            Segment::new(p(0.0, 0.0), p(4.0, 0.0)),
            Segment::new(p(4.0, 0.0), p(4.0, 4.0)),
            Segment::new(p(4.0, 4.0), p(0.0, 4.0)),
            Segment::new(p(0.0, 4.0), p(0.0, 0.0)),
        ]
    }

    /// The first ray of the fan whose distance differs in any bit from the full test's.
    fn fan_mismatch(
        map: &WallMap,
        origin: &Point2<f64>,
        first: f64,
        increment: f64,
        beams: usize,
        max: f64,
    ) -> Option<usize> {
        let (mut out, mut directions) = (Vec::new(), Vec::new());
        map.cast_fan(
            origin,
            first,
            increment,
            beams,
            max,
            &mut out,
            &mut directions,
        );
        assert_eq!(out.len(), beams);
        out.iter().enumerate().position(|(i, got)| {
            let want = cast_every(map, origin, first + increment * i as f64, max);
            got.to_bits() != want.unwrap_or(f64::INFINITY).to_bits()
        })
    }

    #[test]
    fn fan_from_on_a_wall_and_across_the_seam() {
        let walls = square_room();
        let map = WallMap::new(&walls, 0.1);
        for origin in [p(2.0, 0.05), p(3.95, 2.0), p(0.0, 0.0), p(2.0, 2.0)] {
            for first in [-PI, PI - 0.01, 0.0, 3.0 * PI] {
                assert_eq!(fan_mismatch(&map, &origin, first, 0.0175, 360, 8.0), None);
            }
        }
        assert_eq!(fan_mismatch(&map, &p(2.0, 2.0), 0.0, -0.1, 10, 8.0), None);
    }

    #[test]
    fn fan_from_inside_a_square_room() {
        let walls = square_room();
        let map = WallMap::new(&walls, 0.0);
        let (mut out, mut directions) = (vec![7.0; 3], Vec::new());
        map.cast_fan(
            &p(1.0, 2.0),
            -PI,
            FRAC_PI_2,
            4,
            8.0,
            &mut out,
            &mut directions,
        );
        let want = [1.0, 2.0, 3.0, 2.0];
        assert_eq!(out.len(), 4);
        for (got, want) in out.iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{out:?}");
        }
        map.cast_fan(&p(1.0, 2.0), 0.0, 0.0, 1, 2.5, &mut out, &mut directions);
        assert_eq!(out, vec![f64::INFINITY]);
    }
}
