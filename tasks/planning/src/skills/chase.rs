//! Greedy chase rules on a particle belief over a target's cell: go for the cell where the
//! belief puts the most particles ([`most_likely_cell`], the simple baseline that planning
//! under uncertainty is compared with), or for the nearest cell any particle holds
//! ([`nearest_cell`], which sweeps the belief from near to far, a default policy for an
//! online planner's rollouts), by the neighbouring cell that comes closest to it
//! ([`step_towards`]).
//!
//! Cells are indices `0..num_cells` of any cell graph; the caller gives a particle's cell
//! and the shortest-path distances of its graph.

/// The cell holding the most of `cells` (a belief's particles, each named by its cell),
/// ties to the lowest cell; `None` when there are none. `counts` is scratch space of at
/// least `num_cells` zeros, left zeroed (reusing it across calls makes the rule
/// allocation-free, and its cost grows with the particles, not the cells); every cell must
/// be below `num_cells`.
pub fn most_likely_cell<I>(cells: I, num_cells: usize, counts: &mut Vec<u32>) -> Option<usize>
where
    I: IntoIterator<Item = usize> + Clone,
{
    if counts.len() < num_cells {
        counts.resize(num_cells, 0);
    }
    let mut best: Option<(usize, u32)> = None;
    for c in cells.clone() {
        counts[c] += 1;
        let n = counts[c];
        if best.is_none_or(|(b, bn)| n > bn || (n == bn && c < b)) {
            best = Some((c, n));
        }
    }
    for c in cells {
        counts[c] = 0;
    }
    best.map(|b| b.0)
}

/// The cell of `cells` (a belief's particles, each named by its cell) nearest by
/// `distance` (from the chaser), ties to the lowest cell; `None` when there are none.
pub fn nearest_cell(
    cells: impl IntoIterator<Item = usize>,
    distance: impl Fn(usize) -> u32,
) -> Option<usize> {
    cells
        .into_iter()
        .map(|c| (distance(c), c))
        .min()
        .map(|best| best.1)
}

/// The move towards `goal`: among `moves` (the move's index and the cell it leads to, in the
/// caller's order), the first one whose cell is nearest to the goal by `distance`; `None`
/// when there is no move.
pub fn step_towards(
    moves: impl IntoIterator<Item = (usize, usize)>,
    goal: usize,
    distance: impl Fn(usize, usize) -> u32,
) -> Option<usize> {
    moves
        .into_iter()
        .fold(None, |best: Option<(usize, u32)>, (m, cell)| {
            let d = distance(cell, goal);
            match best {
                Some((_, bd)) if bd <= d => best,
                _ => Some((m, d)),
            }
        })
        .map(|(m, _)| m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_most_likely_cell_is_the_most_frequent_and_ties_go_low() {
        let mut counts = Vec::new();
        assert_eq!(most_likely_cell([3, 1, 3, 2], 5, &mut counts), Some(3));
        assert_eq!(most_likely_cell([4, 2, 2, 4], 5, &mut counts), Some(2));
        assert_eq!(most_likely_cell([], 5, &mut counts), None);
    }

    #[test]
    fn the_nearest_cell_is_the_closest_and_ties_go_low() {
        let from_five = |c: usize| c.abs_diff(5) as u32;
        assert_eq!(nearest_cell([9, 2, 7, 8], from_five), Some(7));
        assert_eq!(nearest_cell([7, 3, 9], from_five), Some(3));
        assert_eq!(nearest_cell([], from_five), None);
    }

    #[test]
    fn the_step_goes_to_the_nearest_neighbour_first_in_order() {
        // Cells on a line 0..10, distance |a - b|.
        let d = |a: usize, b: usize| a.abs_diff(b) as u32;
        assert_eq!(step_towards([(0, 4), (1, 6)], 9, d), Some(1));
        assert_eq!(step_towards([(0, 4), (1, 6)], 0, d), Some(0));
        // Equally near: the first move in the caller's order.
        assert_eq!(step_towards([(2, 4), (0, 6)], 5, d), Some(2));
        assert_eq!(step_towards([], 5, d), None);
    }
}
