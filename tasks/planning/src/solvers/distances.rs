//! Grid distances between many places: one Dijkstra per source over the same 8-connected
//! move model as A*, collected into a distance matrix; and shortest move counts between
//! all pairs of a cell graph's nodes ([`MoveCounts`], one breadth-first search per node),
//! for planners that count moves rather than metres.

use std::collections::VecDeque;

use nalgebra::DMatrix;

use super::grid::{Cell, OccupancyGrid};

/// Shortest 8-connected path lengths (metres) from one source cell to every cell.
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceField {
    width: usize,
    distances: Vec<f64>,
}

impl DistanceField {
    /// Path length from the source to `cell`; infinite when unreachable or outside.
    pub fn distance(&self, cell: Cell) -> f64 {
        if cell.x >= self.width {
            return f64::INFINITY;
        }
        self.distances
            .get(cell.y * self.width + cell.x)
            .copied()
            .unwrap_or(f64::INFINITY)
    }
}

/// Dijkstra from `source` over the whole grid (a blocked source reaches nothing).
///
/// The cells wait in buckets of half a straight move's cost. Every move costs at least a
/// straight move, so a cell cannot improve another of its own bucket, and the cells of a
/// bucket are final when it is reached. Each distance is the least, over the paths to the
/// cell, of the path's move costs summed from the source in floating point (rounding is
/// monotone), so it does not depend on the order in which a bucket's cells are settled.
pub fn distance_field(grid: &OccupancyGrid, source: Cell) -> DistanceField {
    DistanceField {
        width: grid.width(),
        distances: dijkstra(grid, source, None),
    }
}

/// The moves of a grid's cells for searches from many sources: per cell, which of the
/// eight moves [`OccupancyGrid::for_each_neighbour_index`] makes from it (bit `k` for the
/// index offset `offsets[k]`), with each move's cost as it gives it. Looking the moves up
/// once serves every source.
struct MoveTable {
    masks: Vec<u8>,
    offsets: [isize; 8],
    costs: [f64; 8],
}

impl MoveTable {
    fn new(grid: &OccupancyGrid) -> MoveTable {
        let w = grid.width() as isize;
        let offsets = [1, -1, w, -w, w + 1, 1 - w, w - 1, -w - 1];
        let mut costs = [0.0; 8];
        let masks = (0..grid.len())
            .map(|i| {
                let mut mask = 0u8;
                grid.for_each_neighbour_index(i, |j, cost| {
                    let k = offsets
                        .iter()
                        .position(|&o| i as isize + o == j as isize)
                        .expect("a neighbour is one of the eight cells around");
                    mask |= 1 << k;
                    costs[k] = cost;
                });
                mask
            })
            .collect();
        MoveTable {
            masks,
            offsets,
            costs,
        }
    }

    /// Calls `visit` with each move from cell `index`, as `for_each_neighbour_index` does.
    #[inline]
    fn for_each(&self, index: usize, mut visit: impl FnMut(usize, f64)) {
        let mut mask = self.masks[index];
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            visit((index as isize + self.offsets[k]) as usize, self.costs[k]);
        }
    }
}

/// Where a search finds a cell's moves.
trait Moves {
    fn for_each(&self, index: usize, visit: impl FnMut(usize, f64));
}

impl Moves for OccupancyGrid {
    #[inline]
    fn for_each(&self, index: usize, visit: impl FnMut(usize, f64)) {
        self.for_each_neighbour_index(index, visit);
    }
}

impl Moves for MoveTable {
    #[inline]
    fn for_each(&self, index: usize, visit: impl FnMut(usize, f64)) {
        MoveTable::for_each(self, index, visit);
    }
}

/// The distances of [`distance_field`] from `source`; with `targets`, the search stops once
/// every target inside the grid is settled, and only the targets' distances are final.
fn dijkstra(grid: &OccupancyGrid, source: Cell, targets: Option<&[Cell]>) -> Vec<f64> {
    search(grid, grid, source, targets)
}

/// [`dijkstra`] over the moves `moves` gives (those of `grid`).
fn search(
    grid: &OccupancyGrid,
    moves: &impl Moves,
    source: Cell,
    targets: Option<&[Cell]>,
) -> Vec<f64> {
    /// Buckets in use at once: a move reaches at most `2 * sqrt(2) + 1` buckets ahead.
    const RING: usize = 8;
    let mut distances = vec![f64::INFINITY; grid.len()];
    if !grid.is_free(source) {
        return distances;
    }
    let mut wanted = vec![false; if targets.is_some() { grid.len() } else { 0 }];
    let mut unsettled = usize::MAX;
    if let Some(targets) = targets {
        for &t in targets.iter().filter(|&&t| grid.contains(t)) {
            wanted[grid.index(t)] = true;
        }
        unsettled = wanted.iter().filter(|&&w| w).count();
    }
    let width = grid.resolution() / 2.0;
    let mut buckets: [Vec<usize>; RING] = Default::default();
    let mut settled = vec![false; grid.len()];
    let s = grid.index(source);
    distances[s] = 0.0;
    buckets[0].push(s);
    let mut waiting = 1;
    let mut k = 0;
    while waiting > 0 && unsettled > 0 {
        let mut bucket = std::mem::take(&mut buckets[k % RING]);
        waiting -= bucket.len();
        for &index in &bucket {
            if std::mem::replace(&mut settled[index], true) {
                continue;
            }
            if wanted.get(index) == Some(&true) {
                unsettled -= 1;
            }
            let key = distances[index];
            moves.for_each(index, |j, step| {
                let candidate = key + step;
                if candidate < distances[j] {
                    distances[j] = candidate;
                    let b = (candidate / width) as usize;
                    debug_assert!(b > k && b < k + RING, "a move of {step} m");
                    buckets[b % RING].push(j);
                    waiting += 1;
                }
            });
        }
        bucket.clear();
        buckets[k % RING] = bucket;
        k += 1;
    }
    distances
}

/// The distances of [`distance_field`] from `source` to each of `targets` (infinite for a
/// target outside the grid or out of reach), bit for bit, from a search that stops once
/// every target is settled.
pub fn distances_to(grid: &OccupancyGrid, source: Cell, targets: &[Cell]) -> Vec<f64> {
    let field = DistanceField {
        width: grid.width(),
        distances: dijkstra(grid, source, Some(targets)),
    };
    targets.iter().map(|&t| field.distance(t)).collect()
}

/// The cells [`distance_field`] from `source` gives a finite distance, per linear index:
/// those a search over the same moves reaches (none from a blocked source).
pub fn reachable(grid: &OccupancyGrid, source: Cell) -> Vec<bool> {
    let mut reached = vec![false; grid.len()];
    if !grid.is_free(source) {
        return reached;
    }
    let s = grid.index(source);
    reached[s] = true;
    let mut stack = vec![s];
    while let Some(index) = stack.pop() {
        grid.for_each_neighbour_index(index, |j, _| {
            if !reached[j] {
                reached[j] = true;
                stack.push(j);
            }
        });
    }
    reached
}

/// The matrix of shortest path lengths between all pairs of `cells` (entry `(i, j)` from
/// `cells[i]` to `cells[j]`), computed with one Dijkstra per source that stops once every
/// cell of `cells` is settled (the cells' moves looked up once for all of them); infinite
/// entries mark unreachable pairs.
pub fn distance_matrix(grid: &OccupancyGrid, cells: &[Cell]) -> DMatrix<f64> {
    let n = cells.len();
    let mut m = DMatrix::from_element(n, n, f64::INFINITY);
    let moves = MoveTable::new(grid);
    for (i, &source) in cells.iter().enumerate() {
        let field = DistanceField {
            width: grid.width(),
            distances: search(grid, &moves, source, Some(cells)),
        };
        for (j, &target) in cells.iter().enumerate() {
            m[(i, j)] = field.distance(target);
        }
    }
    m
}

/// Shortest move counts between all pairs of the nodes `0..n` of a graph, by one
/// breadth-first search per node; at most [`MoveCounts::MAX`] moves (farther or unconnected
/// pairs count as unreachable).
#[derive(Debug, Clone, PartialEq)]
pub struct MoveCounts {
    n: usize,
    counts: Vec<u16>,
}

impl MoveCounts {
    /// The largest move count kept.
    pub const MAX: u32 = u16::MAX as u32 - 1;

    /// The move counts of the graph of `n` nodes where `moves(a)` lists the nodes one move
    /// from `a` (each below `n`).
    pub fn new<I: IntoIterator<Item = usize>>(n: usize, moves: impl Fn(usize) -> I) -> Self {
        let mut counts = vec![u16::MAX; n * n];
        let mut queue = VecDeque::new();
        for from in 0..n {
            let row = &mut counts[from * n..(from + 1) * n];
            row[from] = 0;
            queue.push_back(from);
            while let Some(c) = queue.pop_front() {
                if u32::from(row[c]) == Self::MAX {
                    continue;
                }
                for m in moves(c) {
                    if row[m] == u16::MAX {
                        row[m] = row[c] + 1;
                        queue.push_back(m);
                    }
                }
            }
        }
        Self { n, counts }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the graph has no node.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The fewest moves from `a` to `b`, `None` when `b` is unreachable from `a`.
    pub fn get(&self, a: usize, b: usize) -> Option<u32> {
        let c = self.counts[a * self.n + b];
        (c != u16::MAX).then_some(u32::from(c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::astar::astar;
    use nalgebra::Point2;

    #[test]
    fn matrix_matches_astar_and_is_symmetric() {
        let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(12.0, 9.0), 1.0).unwrap();
        for y in 0..7 {
            g.set_blocked(Cell::new(5, y), true);
        }
        g.set_blocked(Cell::new(9, 8), true);
        g.set_blocked(Cell::new(10, 7), true);
        g.set_blocked(Cell::new(11, 7), true);
        g.set_blocked(Cell::new(9, 7), true);
        let cells = [
            Cell::new(0, 0),
            Cell::new(11, 0),
            Cell::new(2, 8),
            Cell::new(10, 8),
        ];
        let m = distance_matrix(&g, &cells);
        for i in 0..cells.len() {
            assert_eq!(m[(i, i)], 0.0);
            for j in 0..cells.len() {
                let (a, b) = (m[(i, j)], m[(j, i)]);
                assert!(a == b || (a - b).abs() < 1e-9);
                match astar(&g, cells[i], cells[j]) {
                    Some(p) => assert!((p.cost - m[(i, j)]).abs() < 1e-9),
                    None => assert!(m[(i, j)].is_infinite()),
                }
            }
        }
        assert!(m[(0, 3)].is_infinite(), "cell (10, 8) is walled in");
        assert!(m[(0, 1)].is_finite());
    }

    /// Dijkstra with a binary heap, the field the buckets must give bit for bit.
    fn heap_field(grid: &OccupancyGrid, source: Cell) -> Vec<f64> {
        use crate::solvers::frontier::Frontier;
        let mut distances = vec![f64::INFINITY; grid.len()];
        let mut open = std::collections::BinaryHeap::new();
        distances[grid.index(source)] = 0.0;
        open.push(Frontier {
            key: 0.0,
            depth: 0.0,
            index: grid.index(source),
        });
        while let Some(Frontier { key, index, .. }) = open.pop() {
            if key > distances[index] {
                continue;
            }
            for (next, step) in grid.neighbours(grid.cell_at(index)) {
                let j = grid.index(next);
                if key + step < distances[j] {
                    distances[j] = key + step;
                    open.push(Frontier {
                        key: key + step,
                        depth: key + step,
                        index: j,
                    });
                }
            }
        }
        distances
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]

        /// On random grids of several resolutions the bucketed field is the heap's.
        #[test]
        fn buckets_give_the_heap_field(
            resolution in proptest::prop_oneof![
                proptest::strategy::Just(0.05), proptest::strategy::Just(0.1), 0.01..1.0f64
            ],
            blocked in proptest::collection::vec((0usize..40, 0usize..30), 0..300),
            source in (0usize..40, 0usize..30),
        ) {
            let max = Point2::new(40.0 * resolution, 30.0 * resolution);
            let mut g = OccupancyGrid::free(Point2::origin(), max, resolution).unwrap();
            for &(x, y) in &blocked {
                if g.contains(Cell::new(x, y)) {
                    g.set_blocked(Cell::new(x, y), true);
                }
            }
            let source = Cell::new(source.0.min(g.width() - 1), source.1.min(g.height() - 1));
            proptest::prop_assume!(g.is_free(source));
            let field = distance_field(&g, source);
            let want = heap_field(&g, source);
            for (i, w) in want.iter().enumerate() {
                let got = field.distance(g.cell_at(i));
                proptest::prop_assert_eq!(got.to_bits(), w.to_bits(), "cell {}", i);
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn the_matrix_stops_early_with_the_fields_distances(
            blocked in proptest::collection::vec((0usize..30, 0usize..20), 0..200),
            cells in proptest::collection::vec((0usize..30, 0usize..20), 1..6),
        ) {
            let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(3.0, 2.0), 0.1).unwrap();
            for &(x, y) in &blocked {
                g.set_blocked(Cell::new(x, y), true);
            }
            let cells: Vec<Cell> = cells.iter().map(|&(x, y)| Cell::new(x, y)).collect();
            let m = distance_matrix(&g, &cells);
            for (i, &from) in cells.iter().enumerate() {
                let field = distance_field(&g, from);
                for (j, &to) in cells.iter().enumerate() {
                    proptest::prop_assert_eq!(m[(i, j)].to_bits(), field.distance(to).to_bits());
                }
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn reach_and_early_distances_are_the_fields(
            blocked in proptest::collection::vec((0usize..30, 0usize..20), 0..250),
            source in (0usize..30, 0usize..20),
            targets in proptest::collection::vec((0usize..32, 0usize..22), 0..7),
        ) {
            let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(3.0, 2.0), 0.1).unwrap();
            for &(x, y) in &blocked {
                g.set_blocked(Cell::new(x, y), true);
            }
            let source = Cell::new(source.0, source.1);
            let field = distance_field(&g, source);
            let reached = reachable(&g, source);
            for (i, r) in reached.iter().enumerate() {
                proptest::prop_assert_eq!(*r, field.distance(g.cell_at(i)).is_finite(), "cell {}", i);
            }
            let targets: Vec<Cell> = targets.iter().map(|&(x, y)| Cell::new(x, y)).collect();
            let near = distances_to(&g, source, &targets);
            for (t, d) in targets.iter().zip(&near) {
                proptest::prop_assert_eq!(d.to_bits(), field.distance(*t).to_bits());
            }
        }
    }

    #[test]
    fn blocked_source_reaches_nothing() {
        let mut g = OccupancyGrid::free(Point2::origin(), Point2::new(3.0, 3.0), 1.0).unwrap();
        g.set_blocked(Cell::new(1, 1), true);
        let f = distance_field(&g, Cell::new(1, 1));
        assert!(f.distance(Cell::new(0, 0)).is_infinite());
        assert!(f.distance(Cell::new(7, 0)).is_infinite());
        let f = distance_field(&g, Cell::new(0, 0));
        assert!((f.distance(Cell::new(2, 2)) - 4.0).abs() < 1e-9);
    }

    #[test]
    fn move_counts_are_breadth_first_and_mark_the_unreachable() {
        // A path 0 - 1 - 2 - 3 with a shortcut 0 - 2, and node 4 on its own.
        let edges: [&[usize]; 5] = [&[1, 2], &[0, 2], &[1, 3, 0], &[2], &[]];
        let m = MoveCounts::new(5, |a| edges[a].iter().copied());
        assert_eq!(m.len(), 5);
        assert_eq!(m.get(0, 3), Some(2));
        assert_eq!(m.get(3, 0), Some(2));
        assert_eq!(m.get(1, 1), Some(0));
        assert_eq!(m.get(0, 4), None);
        assert_eq!(m.get(4, 4), Some(0));
    }
}
