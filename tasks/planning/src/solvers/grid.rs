//! Occupancy grid rasterized from a map's geometry and inflated by the robot radius, with
//! the 8-connected move model and straight-line visibility that the path planners share.

use nalgebra::{Point2, Vector2};
use thiserror::Error;

use super::geometry::{Polygon, Segment};

/// A grid cell, column `x` and row `y`, counted from the grid origin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cell {
    /// Column.
    pub x: usize,
    /// Row.
    pub y: usize,
}

impl Cell {
    /// The cell in column `x`, row `y`.
    pub fn new(x: usize, y: usize) -> Self {
        Self { x, y }
    }
}

/// Why a grid could not be built.
#[derive(Debug, Error, PartialEq)]
pub enum GridError {
    /// The resolution is not a positive finite number.
    #[error("grid resolution must be positive and finite, got {0}")]
    BadResolution(f64),
    /// The map bounds are empty, inverted or not finite.
    #[error("map bounds ({min_x}, {min_y})..({max_x}, {max_y}) are empty or not finite")]
    BadBounds {
        /// Lower x bound.
        min_x: f64,
        /// Lower y bound.
        min_y: f64,
        /// Upper x bound.
        max_x: f64,
        /// Upper y bound.
        max_y: f64,
    },
    /// The inflation radius is negative or not finite.
    #[error("inflation radius must be non-negative and finite, got {0}")]
    BadInflation(f64),
}

/// Cost of an orthogonal move, in cells.
const STRAIGHT: f64 = 1.0;
/// Cost of a diagonal move, in cells.
const DIAGONAL: f64 = std::f64::consts::SQRT_2;

/// A rectangular occupancy grid in the world frame. Cells outside the grid count as blocked.
///
/// Built by [`OccupancyGrid::from_geometry`], a free cell has every one of its points
/// farther than the inflation radius from every obstacle, so a straight segment that only
/// crosses free cells (see [`OccupancyGrid::segment_free`]) keeps that clearance.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    origin: Point2<f64>,
    resolution: f64,
    width: usize,
    height: usize,
    blocked: Vec<bool>,
}

impl OccupancyGrid {
    /// An all-free grid covering `min`..`max` (metres) with square cells of `resolution`.
    pub fn free(min: Point2<f64>, max: Point2<f64>, resolution: f64) -> Result<Self, GridError> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(GridError::BadResolution(resolution));
        }
        let size = max - min;
        if !(size.x.is_finite() && size.y.is_finite() && size.x > 0.0 && size.y > 0.0) {
            return Err(GridError::BadBounds {
                min_x: min.x,
                min_y: min.y,
                max_x: max.x,
                max_y: max.y,
            });
        }
        let width = (size.x / resolution).ceil() as usize;
        let height = (size.y / resolution).ceil() as usize;
        Ok(Self {
            origin: min,
            resolution,
            width,
            height,
            blocked: vec![false; width * height],
        })
    }

    /// The grid covering `min`..`max` with the walls and solid polygons inflated by
    /// `inflation` (normally the robot radius plus a safety margin). A cell is blocked when
    /// its centre is within `inflation` plus half a cell diagonal of an obstacle.
    pub fn from_geometry(
        min: Point2<f64>,
        max: Point2<f64>,
        resolution: f64,
        walls: &[Segment],
        polygons: &[Polygon],
        inflation: f64,
    ) -> Result<Self, GridError> {
        if !(inflation.is_finite() && inflation >= 0.0) {
            return Err(GridError::BadInflation(inflation));
        }
        let mut grid = Self::free(min, max, resolution)?;
        let reach = inflation + resolution * std::f64::consts::FRAC_1_SQRT_2;
        for wall in walls {
            let (lo, hi) = wall.bounds();
            grid.block_within(lo, hi, reach, |p| wall.distance_to(p));
        }
        for polygon in polygons {
            if let Some((lo, hi)) = polygon.bounds() {
                grid.block_within(lo, hi, reach, |p| polygon.distance_to(p));
            }
        }
        Ok(grid)
    }

    /// Blocks the cells near the box `lo`..`hi` whose centre is within `reach` of the shape.
    fn block_within(
        &mut self,
        lo: Point2<f64>,
        hi: Point2<f64>,
        reach: f64,
        distance: impl Fn(&Point2<f64>) -> f64,
    ) {
        let pad = Vector2::new(reach, reach);
        let (x0, y0) = self.clamped_index(lo - pad);
        let (x1, y1) = self.clamped_index(hi + pad);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let cell = Cell::new(x, y);
                if distance(&self.center_of(cell)) <= reach {
                    self.set_blocked(cell, true);
                }
            }
        }
    }

    /// The cell indices of `p`, clamped into the grid.
    fn clamped_index(&self, p: Point2<f64>) -> (usize, usize) {
        let g = (p - self.origin) / self.resolution;
        let clamp = |v: f64, n: usize| (v.floor().max(0.0) as usize).min(n - 1);
        (clamp(g.x, self.width), clamp(g.y, self.height))
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Cell side length in metres.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// World position of the corner of cell (0, 0).
    pub fn origin(&self) -> Point2<f64> {
        self.origin
    }

    /// Linear index of a cell inside the grid (row-major), for per-cell tables.
    pub fn index(&self, cell: Cell) -> usize {
        cell.y * self.width + cell.x
    }

    /// The cell with linear index `index`.
    pub fn cell_at(&self, index: usize) -> Cell {
        Cell::new(index % self.width, index / self.width)
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.blocked.len()
    }

    /// Whether the grid has no cells (never true for a grid built by the constructors).
    pub fn is_empty(&self) -> bool {
        self.blocked.is_empty()
    }

    /// Marks a cell blocked or free (for example a passage found blocked at run time).
    /// Cells outside the grid are ignored.
    pub fn set_blocked(&mut self, cell: Cell, blocked: bool) {
        if self.contains(cell) {
            let i = self.index(cell);
            self.blocked[i] = blocked;
        }
    }

    /// Whether the cell lies inside the grid.
    pub fn contains(&self, cell: Cell) -> bool {
        cell.x < self.width && cell.y < self.height
    }

    /// Whether the cell is inside the grid and free.
    pub fn is_free(&self, cell: Cell) -> bool {
        self.contains(cell) && !self.blocked[self.index(cell)]
    }

    /// Whether signed cell coordinates name a free cell.
    fn is_free_signed(&self, x: i64, y: i64) -> bool {
        x >= 0 && y >= 0 && self.is_free(Cell::new(x as usize, y as usize))
    }

    /// The cell containing world point `p`, or `None` outside the grid.
    pub fn cell_of(&self, p: &Point2<f64>) -> Option<Cell> {
        let g = (p - self.origin) / self.resolution;
        if g.x < 0.0 || g.y < 0.0 || !g.x.is_finite() || !g.y.is_finite() {
            return None;
        }
        let cell = Cell::new(g.x as usize, g.y as usize);
        self.contains(cell).then_some(cell)
    }

    /// World position of the centre of a cell.
    pub fn center_of(&self, cell: Cell) -> Point2<f64> {
        self.origin + Vector2::new(cell.x as f64 + 0.5, cell.y as f64 + 0.5) * self.resolution
    }

    /// The cell one 8-connected move `(dx, dy)` (each of -1, 0, 1) away from `cell`, when
    /// that cell is free and, for a diagonal move, both orthogonal cells it passes are free
    /// (no corner cutting).
    pub fn step(&self, cell: Cell, dx: i64, dy: i64) -> Option<Cell> {
        let (x, y) = (cell.x as i64, cell.y as i64);
        if !self.is_free_signed(x + dx, y + dy) {
            return None;
        }
        let diagonal = dx != 0 && dy != 0;
        if diagonal && !(self.is_free_signed(x + dx, y) && self.is_free_signed(x, y + dy)) {
            return None;
        }
        Some(Cell::new((x + dx) as usize, (y + dy) as usize))
    }

    /// The free 8-connected neighbours of a cell with the move cost in metres (the moves of
    /// [`OccupancyGrid::step`]).
    pub fn neighbours(&self, cell: Cell) -> impl Iterator<Item = (Cell, f64)> + '_ {
        const MOVES: [(i64, i64); 8] = [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ];
        MOVES.iter().filter_map(move |&(dx, dy)| {
            let step = if dx != 0 && dy != 0 {
                DIAGONAL
            } else {
                STRAIGHT
            };
            Some((self.step(cell, dx, dy)?, step * self.resolution))
        })
    }

    /// Calls `visit` with each free 8-connected neighbour of the cell with linear index
    /// `index` (a cell of the grid), as a linear index with the move cost in metres: the
    /// moves of [`OccupancyGrid::neighbours`], in the same order, for searches over
    /// per-cell tables. Each of the eight cells around is looked up once.
    #[inline]
    pub fn for_each_neighbour_index(&self, index: usize, mut visit: impl FnMut(usize, f64)) {
        let (x, y) = ((index % self.width) as i64, (index / self.width) as i64);
        let free = |dx: i64, dy: i64| self.is_free_signed(x + dx, y + dy);
        let (east, west, north, south) = (free(1, 0), free(-1, 0), free(0, 1), free(0, -1));
        let w = self.width;
        let (straight, diagonal) = (STRAIGHT * self.resolution, DIAGONAL * self.resolution);
        if east {
            visit(index + 1, straight);
        }
        if west {
            visit(index - 1, straight);
        }
        if north {
            visit(index + w, straight);
        }
        if south {
            visit(index - w, straight);
        }
        if east && north && free(1, 1) {
            visit(index + w + 1, diagonal);
        }
        if east && south && free(1, -1) {
            visit(index - w + 1, diagonal);
        }
        if west && north && free(-1, 1) {
            visit(index + w - 1, diagonal);
        }
        if west && south && free(-1, -1) {
            visit(index - w - 1, diagonal);
        }
    }

    /// The octile distance between two cells in metres: the exact cost of the shortest
    /// 8-connected move sequence on an empty grid, so an admissible A* heuristic.
    pub fn octile(&self, a: Cell, b: Cell) -> f64 {
        let dx = a.x.abs_diff(b.x) as f64;
        let dy = a.y.abs_diff(b.y) as f64;
        (dx.max(dy) - dx.min(dy) + DIAGONAL * dx.min(dy)) * self.resolution
    }

    /// Whether the straight segment from `a` to `b` crosses only free cells. Every cell the
    /// segment touches is checked, including both cells beside a corner it passes exactly.
    pub fn segment_free(&self, a: &Point2<f64>, b: &Point2<f64>) -> bool {
        let ga = (a - self.origin) / self.resolution;
        let gb = (b - self.origin) / self.resolution;
        if !(ga.x.is_finite() && ga.y.is_finite() && gb.x.is_finite() && gb.y.is_finite()) {
            return false;
        }
        let (mut x, mut y) = (ga.x.floor() as i64, ga.y.floor() as i64);
        let (end_x, end_y) = (gb.x.floor() as i64, gb.y.floor() as i64);
        let d = gb - ga;
        let step_x: i64 = if d.x > 0.0 { 1 } else { -1 };
        let step_y: i64 = if d.y > 0.0 { 1 } else { -1 };
        let first_crossing = |g: f64, i: i64, step: i64, dg: f64| {
            if dg == 0.0 {
                f64::INFINITY
            } else {
                let boundary = if step > 0 { i as f64 + 1.0 } else { i as f64 };
                (boundary - g) / dg
            }
        };
        let mut t_x = first_crossing(ga.x, x, step_x, d.x);
        let mut t_y = first_crossing(ga.y, y, step_y, d.y);
        let dt_x = if d.x == 0.0 {
            f64::INFINITY
        } else {
            1.0 / d.x.abs()
        };
        let dt_y = if d.y == 0.0 {
            f64::INFINITY
        } else {
            1.0 / d.y.abs()
        };
        let mut remaining = (end_x - x).abs() + (end_y - y).abs();
        loop {
            if !self.is_free_signed(x, y) {
                return false;
            }
            if remaining <= 0 {
                return true;
            }
            const TIE: f64 = 1e-12;
            if (t_x - t_y).abs() <= TIE {
                if !(self.is_free_signed(x + step_x, y) && self.is_free_signed(x, y + step_y)) {
                    return false;
                }
                x += step_x;
                y += step_y;
                t_x += dt_x;
                t_y += dt_y;
                remaining -= 2;
            } else if t_x < t_y {
                x += step_x;
                t_x += dt_x;
                remaining -= 1;
            } else {
                y += step_y;
                t_y += dt_y;
                remaining -= 1;
            }
        }
    }

    /// The free cell nearest to `cell` (by Chebyshev ring, then Euclidean distance) within
    /// `max_rings` rings, `cell` itself when it is free.
    pub fn nearest_free(&self, cell: Cell, max_rings: usize) -> Option<Cell> {
        let (cx, cy) = (cell.x as i64, cell.y as i64);
        for ring in 0..=max_rings as i64 {
            let mut best: Option<(i64, Cell)> = None;
            for dy in -ring..=ring {
                for dx in -ring..=ring {
                    if dx.abs().max(dy.abs()) != ring || !self.is_free_signed(cx + dx, cy + dy) {
                        continue;
                    }
                    let d2 = dx * dx + dy * dy;
                    let candidate = Cell::new((cx + dx) as usize, (cy + dy) as usize);
                    if best.is_none_or(|(b, _)| d2 < b) {
                        best = Some((d2, candidate));
                    }
                }
            }
            if let Some((_, found)) = best {
                return Some(found);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    #[test]
    fn rejects_bad_parameters() {
        assert_eq!(
            OccupancyGrid::free(p(0.0, 0.0), p(1.0, 1.0), 0.0),
            Err(GridError::BadResolution(0.0))
        );
        assert!(matches!(
            OccupancyGrid::free(p(0.0, 0.0), p(-1.0, 1.0), 0.1),
            Err(GridError::BadBounds { .. })
        ));
        assert_eq!(
            OccupancyGrid::from_geometry(p(0.0, 0.0), p(1.0, 1.0), 0.1, &[], &[], -1.0),
            Err(GridError::BadInflation(-1.0))
        );
    }

    proptest::proptest! {
        #[test]
        fn neighbour_indices_are_the_neighbours(
            size in (1usize..12, 1usize..9),
            blocked in proptest::collection::vec((0usize..12, 0usize..9), 0..60),
        ) {
            let max = p(size.0 as f64 * 0.5, size.1 as f64 * 0.5);
            let mut g = OccupancyGrid::free(p(0.0, 0.0), max, 0.5).unwrap();
            for &(x, y) in &blocked {
                g.set_blocked(Cell::new(x, y), true);
            }
            for i in 0..g.len() {
                let mut by_index: Vec<(Cell, u64)> = Vec::new();
                g.for_each_neighbour_index(i, |j, cost| by_index.push((g.cell_at(j), cost.to_bits())));
                let by_cell: Vec<(Cell, u64)> = g
                    .neighbours(g.cell_at(i))
                    .map(|(c, cost)| (c, cost.to_bits()))
                    .collect();
                proptest::prop_assert_eq!(by_index, by_cell, "cell {}", i);
            }
        }
    }

    #[test]
    fn cell_and_center_round_trip() {
        let g = OccupancyGrid::free(p(-2.0, 1.0), p(2.0, 3.0), 0.5).unwrap();
        assert_eq!((g.width(), g.height()), (8, 4));
        let c = g.cell_of(&p(-0.1, 2.6)).unwrap();
        assert_eq!(c, Cell::new(3, 3));
        assert_eq!(g.center_of(c), p(-0.25, 2.75));
        assert_eq!(g.cell_of(&p(2.1, 2.0)), None);
        assert_eq!(g.cell_of(&p(0.0, 0.9)), None);
        assert_eq!(g.cell_at(g.index(c)), c);
    }

    #[test]
    fn inflation_keeps_every_free_point_clear() {
        let wall = Segment::new(p(1.0, 0.0), p(1.0, 2.0));
        let box_ = Polygon::rectangle(p(2.5, 0.5), p(3.0, 1.0));
        let r = 0.3;
        let g = OccupancyGrid::from_geometry(
            p(0.0, 0.0),
            p(4.0, 2.0),
            0.1,
            &[wall],
            std::slice::from_ref(&box_),
            r,
        )
        .unwrap();
        let mut free = 0;
        for i in 0..g.len() {
            let c = g.cell_at(i);
            let centre = g.center_of(c);
            let near = wall.distance_to(&centre).min(box_.distance_to(&centre));
            if g.is_free(c) {
                free += 1;
                // Corners of a free cell are still clear of both obstacles.
                for (dx, dy) in [(-0.05, -0.05), (0.05, -0.05), (-0.05, 0.05), (0.05, 0.05)] {
                    let q = centre + Vector2::new(dx, dy);
                    assert!(wall.distance_to(&q) > r && box_.distance_to(&q) > r);
                }
            } else {
                assert!(near <= r + 0.1 * std::f64::consts::FRAC_1_SQRT_2 + 1e-12);
            }
        }
        assert!(free > g.len() / 3);
        assert!(!g.is_free(g.cell_of(&p(1.0, 1.0)).unwrap()));
        assert!(!g.is_free(g.cell_of(&p(2.7, 0.7)).unwrap()));
        assert!(g.is_free(g.cell_of(&p(0.3, 1.0)).unwrap()));
    }

    #[test]
    fn diagonal_moves_do_not_cut_corners() {
        let mut g = OccupancyGrid::free(p(0.0, 0.0), p(3.0, 3.0), 1.0).unwrap();
        g.set_blocked(Cell::new(2, 1), true);
        let n: Vec<Cell> = g.neighbours(Cell::new(1, 1)).map(|(c, _)| c).collect();
        assert_eq!(n.len(), 5);
        assert!(!n.contains(&Cell::new(2, 2)) && !n.contains(&Cell::new(2, 0)));
        assert!(n.contains(&Cell::new(0, 0)));
        let corner: Vec<(Cell, f64)> = g.neighbours(Cell::new(0, 0)).collect();
        assert_eq!(corner.len(), 3);
        assert!(corner.contains(&(Cell::new(1, 1), std::f64::consts::SQRT_2)));
        assert_eq!(g.step(Cell::new(1, 1), -1, -1), Some(Cell::new(0, 0)));
        assert_eq!(
            g.step(Cell::new(1, 1), 1, 1),
            None,
            "cuts the blocked corner"
        );
        assert_eq!(g.step(Cell::new(1, 1), 1, 0), None, "blocked");
        assert_eq!(g.step(Cell::new(0, 0), -1, 0), None, "outside");
    }

    #[test]
    fn octile_matches_move_costs() {
        let g = OccupancyGrid::free(p(0.0, 0.0), p(10.0, 10.0), 0.5).unwrap();
        let d = g.octile(Cell::new(1, 2), Cell::new(6, 4));
        assert!((d - (3.0 + 2.0 * std::f64::consts::SQRT_2) * 0.5).abs() < 1e-12);
    }

    #[test]
    fn segment_visibility_sees_walls_and_corners() {
        let mut g = OccupancyGrid::free(p(0.0, 0.0), p(5.0, 5.0), 1.0).unwrap();
        g.set_blocked(Cell::new(2, 2), true);
        assert!(!g.segment_free(&p(0.5, 2.5), &p(4.5, 2.5)));
        assert!(g.segment_free(&p(0.5, 0.5), &p(4.5, 1.5)));
        assert!(
            !g.segment_free(&p(0.5, 4.5), &p(4.5, 0.5)),
            "exact diagonal through blocked"
        );
        // Passing exactly through the corner shared by (2,2) and (3,3) touches (2,3) too.
        let mut h = OccupancyGrid::free(p(0.0, 0.0), p(5.0, 5.0), 1.0).unwrap();
        h.set_blocked(Cell::new(3, 2), true);
        assert!(!h.segment_free(&p(2.5, 2.5), &p(3.5, 3.5)));
        assert!(h.segment_free(&p(2.5, 2.5), &p(2.5, 4.5)));
        assert!(
            !h.segment_free(&p(0.5, 0.5), &p(5.5, 0.5)),
            "leaves the grid"
        );
        assert!(
            h.segment_free(&p(1.2, 1.2), &p(1.7, 1.4)),
            "inside one cell"
        );
    }

    #[test]
    fn nearest_free_searches_rings() {
        let mut g = OccupancyGrid::free(p(0.0, 0.0), p(5.0, 5.0), 1.0).unwrap();
        for y in 1..4 {
            for x in 1..4 {
                g.set_blocked(Cell::new(x, y), true);
            }
        }
        g.set_blocked(Cell::new(2, 0), true);
        assert_eq!(g.nearest_free(Cell::new(0, 0), 3), Some(Cell::new(0, 0)));
        let found = g.nearest_free(Cell::new(2, 2), 2).unwrap();
        assert!(g.is_free(found));
        assert_eq!(found.x.abs_diff(2).max(found.y.abs_diff(2)), 2);
        assert!(
            found.x == 2 || found.y == 2,
            "orthogonal ring cell is nearest"
        );
        assert_eq!(g.nearest_free(Cell::new(2, 2), 1), None);
    }
}
