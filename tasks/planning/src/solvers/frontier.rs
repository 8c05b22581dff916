//! The priority queue entry of A* (and of the reference Dijkstra in the distances' tests):
//! a cost key ordered as a min-heap.

use std::cmp::Ordering;

/// A queue entry: the linear index of a grid cell and its priority (lower comes first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frontier {
    /// Priority; lower pops first from a `BinaryHeap`.
    pub(crate) key: f64,
    /// Tie-breaker preferring entries with a larger cost so far (deeper nodes).
    pub(crate) depth: f64,
    /// Linear index of the cell.
    pub(crate) index: usize,
}

impl Eq for Frontier {}

impl Ord for Frontier {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .key
            .total_cmp(&self.key)
            .then_with(|| self.depth.total_cmp(&other.depth))
            .then_with(|| other.index.cmp(&self.index))
    }
}

impl PartialOrd for Frontier {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BinaryHeap;

    #[test]
    fn pops_lowest_key_then_deepest() {
        let mut heap = BinaryHeap::new();
        for (key, depth, index) in [(3.0, 0.0, 0), (1.0, 0.0, 1), (1.0, 0.5, 2), (2.0, 0.0, 3)] {
            heap.push(Frontier { key, depth, index });
        }
        let order: Vec<usize> = std::iter::from_fn(|| heap.pop().map(|f| f.index)).collect();
        assert_eq!(order, vec![2, 1, 3, 0]);
    }
}
