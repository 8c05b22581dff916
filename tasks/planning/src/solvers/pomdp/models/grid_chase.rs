//! The grid world shared by Tag and LaserTag, on the path planners' occupancy grid and
//! move counts: free cells, the robot's four moves, the opponent's evasive random walk,
//! shortest-path distances, and the default policy and upper bound the online planner uses
//! on both.

use nalgebra::Point2;

use crate::solvers::distances::MoveCounts;
use crate::solvers::grid::{Cell, OccupancyGrid};
use crate::solvers::pomdp::mdp::value_iteration;

/// Action index: move north (row - 1).
pub const NORTH: usize = 0;
/// Action index: move east (column + 1).
pub const EAST: usize = 1;
/// Action index: move south (row + 1).
pub const SOUTH: usize = 2;
/// Action index: move west (column - 1).
pub const WEST: usize = 3;
/// Action index: tag the opponent.
pub const TAG: usize = 4;
/// Names of the five actions, by index.
pub const ACTION_NAMES: [&str; 5] = ["north", "east", "south", "west", "tag"];

/// Reward of a move.
pub const MOVE_REWARD: f64 = -1.0;
/// Reward of a tag on the opponent's cell (ends the episode).
pub const TAG_REWARD: f64 = 10.0;
/// Reward of a tag elsewhere.
pub const FAILED_TAG_REWARD: f64 = -10.0;

/// A rectangular grid with blocked cells, on the path planners' [`OccupancyGrid`] of unit
/// cells (column `x`, row `y`); free cells are numbered row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct ChaseGrid {
    grid: OccupancyGrid,
    /// The number of each free cell per grid index (`usize::MAX` for a blocked cell).
    index: Vec<usize>,
    cells: Vec<(usize, usize)>,
    moves: Vec<[usize; 4]>,
    distances: MoveCounts,
    /// The opponent's next cell per `robot * n + opponent` and fifth of `[0, 1)` (every
    /// probability of its walk is a multiple of 0.2).
    opponent_next: Vec<[u16; 5]>,
    /// The same walk as a distribution: for `robot * n + opponent`, the range
    /// `spread_start[i]..spread_start[i + 1]` of `spread` holds each distinct next cell
    /// with its probability, in ascending order of cells.
    spread_start: Vec<u32>,
    spread: Vec<(u16, f64)>,
}

impl ChaseGrid {
    /// The grid of `rows x cols` cells where `free(row, col)` says which are free.
    ///
    /// # Panics
    /// When `rows` or `cols` is zero, or more than 65535 cells are free.
    pub fn new(rows: usize, cols: usize, free: impl Fn(usize, usize) -> bool) -> Self {
        let mut grid =
            OccupancyGrid::free(Point2::origin(), Point2::new(cols as f64, rows as f64), 1.0)
                .expect("a chase grid has at least one row and one column");
        let mut index = vec![usize::MAX; grid.len()];
        let mut cells = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                let cell = Cell::new(c, r);
                if free(r, c) {
                    index[grid.index(cell)] = cells.len();
                    cells.push((r, c));
                } else {
                    grid.set_blocked(cell, true);
                }
            }
        }
        let mut grid = ChaseGrid {
            grid,
            index,
            cells,
            moves: Vec::new(),
            distances: MoveCounts::new(0, |_| []),
            opponent_next: Vec::new(),
            spread_start: Vec::new(),
            spread: Vec::new(),
        };
        grid.moves = (0..grid.cells.len())
            .map(|cell| {
                let (r, c) = grid.cells[cell];
                let mut m = [cell; 4];
                for (dir, target) in m.iter_mut().enumerate() {
                    let (dr, dc) = [(-1, 0), (0, 1), (1, 0), (0, -1)][dir];
                    if let Some(t) = grid.grid.step(Cell::new(c, r), dc, dr) {
                        *target = grid.index[grid.grid.index(t)];
                    }
                }
                m
            })
            .collect();
        grid.distances = MoveCounts::new(grid.cells.len(), |c| grid.moves[c]);
        let n = grid.cells.len();
        assert!(n <= usize::from(u16::MAX), "at most 65535 free cells");
        grid.opponent_next = (0..n * n)
            .map(|s| std::array::from_fn(|fifth| grid.opponent_fifth(s / n, s % n, fifth) as u16))
            .collect();
        grid.spread_start.push(0);
        for s in 0..n * n {
            let moves = grid.opponent_moves(s / n, s % n);
            grid.spread
                .extend(moves.into_iter().map(|(cell, p)| (cell as u16, p)));
            grid.spread_start.push(grid.spread.len() as u32);
        }
        grid
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.grid.height()
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.grid.width()
    }

    /// Number of free cells.
    pub fn num_cells(&self) -> usize {
        self.cells.len()
    }

    /// `(row, column)` of a free cell.
    pub fn coords(&self, cell: usize) -> (usize, usize) {
        self.cells[cell]
    }

    /// The free cell at `(row, column)`, if any.
    pub fn cell_at(&self, row: usize, col: usize) -> Option<usize> {
        let cell = Cell::new(col, row);
        self.grid
            .is_free(cell)
            .then(|| self.index[self.grid.index(cell)])
    }

    /// The free cell `(dr, dc)` away from `cell`, if any.
    pub fn offset(&self, cell: usize, dr: isize, dc: isize) -> Option<usize> {
        let (r, c) = self.cells[cell];
        let (r, c) = (r.checked_add_signed(dr)?, c.checked_add_signed(dc)?);
        self.cell_at(r, c)
    }

    /// Where a move action takes the robot (a blocked move stays).
    #[inline]
    pub fn move_robot(&self, cell: usize, action: usize) -> usize {
        self.moves[cell][action]
    }

    /// Shortest-path distance in moves between two free cells (`u32::MAX` if unreachable).
    pub fn distance(&self, from: usize, to: usize) -> u32 {
        self.distances.get(from, to).unwrap_or(u32::MAX)
    }

    /// Whether every free cell can reach every other.
    pub fn is_connected(&self) -> bool {
        (0..self.cells.len()).all(|c| self.distances.get(0, c).is_some())
    }

    /// The opponent's cell after the move that the fifth `fifth` (0 to 4) of `[0, 1)`
    /// stands for, given the robot's cell before its move: fifths 0 and 1 an x move away
    /// from the robot's column (east for 0 and west for 1 when they share it), fifths 2 and
    /// 3 a y move by the same rule (south, then north), fifth 4 staying; a blocked step
    /// stays.
    fn opponent_fifth(&self, robot: usize, opponent: usize, fifth: usize) -> usize {
        let (rr, rc) = self.cells[robot];
        let (or, oc) = self.cells[opponent];
        let away = |own: usize, robot: usize, first: bool| -> isize {
            match own.cmp(&robot) {
                std::cmp::Ordering::Greater => 1,
                std::cmp::Ordering::Less => -1,
                std::cmp::Ordering::Equal if first => 1,
                std::cmp::Ordering::Equal => -1,
            }
        };
        let (dr, dc) = match fifth {
            0 | 1 => (0, away(oc, rc, fifth == 0)),
            2 | 3 => (away(or, rr, fifth == 2), 0),
            _ => (0, 0),
        };
        self.offset(opponent, dr, dc).unwrap_or(opponent)
    }

    /// The opponent's next-cell distribution given the robot's cell before its move: an x
    /// move with probability 0.4 (away from the robot's column, or either way with 0.2 each
    /// when they share it), a y move with 0.4 by the same rule, staying with 0.2; a blocked
    /// step stays. Sorted by cell.
    pub fn opponent_moves(&self, robot: usize, opponent: usize) -> Vec<(usize, f64)> {
        let mut fifths: Vec<(usize, u32)> = Vec::with_capacity(5);
        for &cell in &self.opponent_next[robot * self.cells.len() + opponent] {
            let cell = usize::from(cell);
            match fifths.iter_mut().find(|(c, _)| *c == cell) {
                Some(e) => e.1 += 1,
                None => fifths.push((cell, 1)),
            }
        }
        fifths.sort_by_key(|e| e.0);
        fifths
            .into_iter()
            .map(|(cell, k)| (cell, f64::from(k) * 0.2))
            .collect()
    }

    /// The opponent's next cell for each fifth of `[0, 1)` (see [`Self::sample_opponent`]),
    /// given the robot's cell before its move.
    pub fn opponent_fifths(&self, robot: usize, opponent: usize) -> [usize; 5] {
        self.opponent_next[robot * self.cells.len() + opponent].map(usize::from)
    }

    /// [`Self::opponent_moves`] without allocating: each distinct next cell (ascending)
    /// with its probability.
    #[inline]
    pub fn opponent_spread(&self, robot: usize, opponent: usize) -> &[(u16, f64)] {
        let i = robot * self.cells.len() + opponent;
        &self.spread[self.spread_start[i] as usize..self.spread_start[i + 1] as usize]
    }

    /// Samples the opponent's next cell from a uniform number `u` in `[0, 1)`.
    #[inline]
    pub fn sample_opponent(&self, robot: usize, opponent: usize, u: f64) -> usize {
        let fifth = usize::from(u >= 0.2)
            + usize::from(u >= 0.4)
            + usize::from(u >= 0.6)
            + usize::from(u >= 0.8);
        usize::from(self.opponent_next[robot * self.cells.len() + opponent][fifth])
    }
}

/// The first index of the largest count (`None` when all are zero).
fn most_frequent(counts: &[u32]) -> Option<usize> {
    let (best, &top) = counts
        .iter()
        .enumerate()
        .fold((0, &0), |best, c| if c.1 > best.1 { c } else { best });
    (top > 0).then_some(best)
}

/// The state of a chase: robot cell, opponent cell, and whether the opponent is tagged
/// (the terminal state).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ChaseState {
    /// The robot's cell.
    pub robot: usize,
    /// The opponent's cell.
    pub opponent: usize,
    /// Whether the opponent has been tagged.
    pub tagged: bool,
}

/// The reward of an action and the distribution of next `(robot, opponent)` cells, `None`
/// standing for the tagged state.
pub type ChaseOutcome = (f64, Vec<(Option<(usize, usize)>, f64)>);

/// The dynamics of one action in a chase, shared by Tag and LaserTag: the reward and the
/// distribution of next states (`None` is the tagged state).
pub fn chase_transitions(
    grid: &ChaseGrid,
    robot: usize,
    opponent: usize,
    action: usize,
) -> ChaseOutcome {
    if action == TAG && robot == opponent {
        return (TAG_REWARD, vec![(None, 1.0)]);
    }
    let (reward, next_robot) = if action == TAG {
        (FAILED_TAG_REWARD, robot)
    } else {
        (MOVE_REWARD, grid.move_robot(robot, action))
    };
    let next = grid
        .opponent_moves(robot, opponent)
        .into_iter()
        .map(|(o, p)| (Some((next_robot, o)), p))
        .collect();
    (reward, next)
}

/// Samples one chase step: the next state and the reward.
#[inline(always)]
pub fn chase_step(
    grid: &ChaseGrid,
    state: &ChaseState,
    action: usize,
    u: f64,
) -> (ChaseState, f64) {
    if state.tagged {
        return (*state, 0.0);
    }
    if action == TAG && state.robot == state.opponent {
        return (
            ChaseState {
                tagged: true,
                ..*state
            },
            TAG_REWARD,
        );
    }
    let opponent = grid.sample_opponent(state.robot, state.opponent, u);
    let (robot, reward) = if action == TAG {
        (state.robot, FAILED_TAG_REWARD)
    } else {
        (grid.move_robot(state.robot, action), MOVE_REWARD)
    };
    (
        ChaseState {
            robot,
            opponent,
            tagged: false,
        },
        reward,
    )
}

/// The fully observable chase (robot and opponent cells known) solved by value iteration:
/// its optimal values, an upper bound of the partially observable values, and its greedy
/// actions, both indexed `robot * num_cells + opponent`.
#[derive(Debug, Clone, PartialEq)]
pub struct ChaseMdp {
    cells: usize,
    values: Vec<f64>,
    actions: Vec<u8>,
}

impl ChaseMdp {
    /// Solves the chase on `grid` with `discount` by [`value_iteration`] (to a change below
    /// 1e-9 per sweep, at most 10000 sweeps).
    pub fn solve(grid: &ChaseGrid, discount: f64) -> Self {
        let n = grid.num_cells();
        let dynamics: Vec<Vec<ChaseOutcome>> = (0..n * n)
            .map(|s| {
                (0..5)
                    .map(|a| chase_transitions(grid, s / n, s % n, a))
                    .collect()
            })
            .collect();
        let q = |v: &[f64], (r, next): &ChaseOutcome| -> f64 {
            let future: f64 = next
                .iter()
                .map(|(t, p)| t.map_or(0.0, |(rb, op)| p * v[rb * n + op]))
                .sum();
            r + discount * future
        };
        let values = value_iteration(n * n, 5, 1e-9, 10_000, |v, s, a| q(v, &dynamics[s][a]));
        let actions = dynamics
            .iter()
            .map(|outcomes| {
                // The first action within 1e-9 of the best (value iteration's residue).
                let qs: Vec<f64> = outcomes.iter().map(|o| q(&values, o)).collect();
                let best = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                qs.iter().position(|&x| x >= best - 1e-9).unwrap_or(TAG) as u8
            })
            .collect();
        ChaseMdp {
            cells: n,
            values,
            actions,
        }
    }

    /// The optimal value with the robot on `robot` and the opponent on `opponent`.
    pub fn value(&self, robot: usize, opponent: usize) -> f64 {
        self.values[robot * self.cells + opponent]
    }

    /// The optimal action with the robot on `robot` and the opponent on `opponent` (the
    /// first in action order among equally good ones).
    pub fn action(&self, robot: usize, opponent: usize) -> usize {
        usize::from(self.actions[robot * self.cells + opponent])
    }
}

/// One step of the opponent's distribution under a known robot cell.
struct MassStep {
    /// The expected reward.
    reward: f64,
    /// The robot's new cell.
    robot: usize,
    /// The mass now on the robot's cell (seen there, so tagged next).
    caught: f64,
}

/// The online planner's heuristics for a chase: a default policy that chases the nearest
/// likely opponent cell (the MDP's action for the most frequent robot cell and the opponent
/// cell with the most probability discounted by its distance, `mass * discount^moves`) and
/// the MDP upper bound.
///
/// DESPOT's own Tag chases the most frequent opponent cell however far it is (mode-MDP);
/// discounting by distance makes the policy look where the opponent is nearly as likely
/// but much closer first, as the rewards discount the moves to get there.
#[derive(Debug, Clone, PartialEq)]
pub struct ChaseHeuristics {
    grid: ChaseGrid,
    mdp: ChaseMdp,
    discount: f64,
    /// `discount^moves` for each number of moves up to the grid's longest distance.
    discounts: Vec<f64>,
}

impl ChaseHeuristics {
    /// The heuristics for `grid` with `discount`.
    pub fn new(grid: &ChaseGrid, discount: f64) -> Self {
        let n = grid.num_cells();
        let longest = (0..n)
            .flat_map(|a| (0..n).map(move |b| grid.distance(a, b)))
            .filter(|&d| d != u32::MAX)
            .max()
            .unwrap_or(0);
        ChaseHeuristics {
            grid: grid.clone(),
            mdp: ChaseMdp::solve(grid, discount),
            discount,
            discounts: (0..=longest).map(|d| discount.powi(d as i32)).collect(),
        }
    }

    /// `discount^moves` for a way of `moves` moves (0 for a cell that cannot be reached).
    pub fn discount_after(&self, moves: u32) -> f64 {
        self.discounts.get(moves as usize).copied().unwrap_or(0.0)
    }

    /// The opponent cell to chase from `robot` given the opponent's masses (`mass(cell)`,
    /// `scale` their total): the largest `mass * discount^moves`, the first cell within
    /// rounding of it so that ties go to the lowest cell however the sums were formed;
    /// `None` without mass (or with mass only where the robot cannot go).
    fn goal(&self, robot: usize, mass: impl Fn(usize) -> f64, scale: f64) -> Option<usize> {
        let weighted =
            |cell: usize| mass(cell) * self.discount_after(self.grid.distance(robot, cell));
        let n = self.grid.num_cells();
        let top = (0..n).map(weighted).fold(0.0, f64::max);
        (top > 0.0)
            .then(|| (0..n).position(|c| weighted(c) >= top - 1e-9 * scale))
            .flatten()
    }

    /// The default policy's action for a set of states: the MDP's action for the most
    /// frequent robot cell (the lowest of equal ones) and the goal [`Self::goal`] of the
    /// opponent cells' counts; tag when there are no states.
    pub fn policy_action<'a>(&self, states: impl Iterator<Item = &'a ChaseState>) -> usize {
        let n = self.grid.num_cells();
        let mut stack = [[0u32; 128]; 2];
        let mut heap = Vec::new();
        let (robots, opponents) = if n <= 128 {
            let [r, o] = &mut stack;
            (&mut r[..n], &mut o[..n])
        } else {
            heap.resize(2 * n, 0);
            heap.split_at_mut(n)
        };
        // Runs of one robot cell (all of a node's states share it when the robot's cell is
        // observed) are counted in a register, not by a chain of increments in memory.
        let (mut run_cell, mut run) = (0, 0);
        for s in states {
            if s.robot != run_cell {
                robots[run_cell] += run;
                (run_cell, run) = (s.robot, 0);
            }
            run += 1;
            opponents[s.opponent] += 1;
        }
        robots[run_cell] += run;
        let total: u32 = opponents.iter().sum();
        let goal = |r| self.goal(r, |c| f64::from(opponents[c]), f64::from(total));
        match most_frequent(robots).and_then(|r| Some((r, goal(r)?))) {
            Some((r, o)) => self.mdp.action(r, o),
            None => TAG,
        }
    }

    /// The expected discounted reward of the default policy from `states` over at most
    /// `steps` steps, summed over the states, when every step shows the robot its own cell
    /// and whether the opponent shares it (Tag's observations). The policy acts on the
    /// opponent's distribution as those observations shape it; the distribution is
    /// propagated exactly, not sampled. Its first action is the one for all of `states`
    /// ([`Self::policy_action`]); then the states split by what the robot sees.
    pub fn observed_chase_value<'a>(
        &self,
        states: impl Iterator<Item = &'a ChaseState> + Clone,
        steps: usize,
    ) -> f64 {
        if steps == 0 {
            return 0.0;
        }
        let n = self.grid.num_cells();
        let group = |groups: &mut Vec<(usize, Vec<f64>)>, robot: usize| -> usize {
            match groups.iter().position(|g| g.0 == robot) {
                Some(i) => i,
                None => {
                    groups.push((robot, vec![0.0; n]));
                    groups.len() - 1
                }
            }
        };
        let mut start = Vec::new();
        for s in states.clone().filter(|s| !s.tagged) {
            let i = group(&mut start, s.robot);
            start[i].1[s.opponent] += 1.0;
        }
        let first = self.policy_action(states);
        let mut value = 0.0;
        let mut seen = Vec::new();
        let mut rest = vec![0.0; n];
        for (robot, masses) in start {
            let step = self.step_masses(robot, &masses, first, &mut rest);
            value += step.reward;
            if steps > 1 {
                value += self.discount * TAG_REWARD * step.caught;
            }
            let i = group(&mut seen, step.robot);
            for (total, m) in seen[i].1.iter_mut().zip(&rest) {
                *total += m;
            }
        }
        let future: f64 = seen
            .into_iter()
            .map(|(robot, masses)| self.follow(robot, masses, steps - 1))
            .sum();
        value + self.discount * future
    }

    /// [`Self::observed_chase_value`] of the opponent masses seen from one robot cell.
    fn follow(&self, mut robot: usize, mut masses: Vec<f64>, steps: usize) -> f64 {
        let start: f64 = masses.iter().sum();
        let (mut value, mut discount) = (0.0, 1.0);
        let mut rest = vec![0.0; masses.len()];
        for step in 0..steps {
            let top = masses.iter().copied().fold(0.0, f64::max);
            if top <= 1e-12 * start {
                break;
            }
            let Some(opponent) = self.goal(robot, |c| masses[c], start) else {
                break;
            };
            let action = self.mdp.action(robot, opponent);
            let next = self.step_masses(robot, &masses, action, &mut rest);
            value += discount * next.reward;
            discount *= self.discount;
            if step + 1 < steps {
                value += discount * TAG_REWARD * next.caught;
            }
            robot = next.robot;
            std::mem::swap(&mut masses, &mut rest);
        }
        value
    }

    /// One step of `action` from `robot` with the opponent's `masses` (untagged); the
    /// masses left to chase go to `rest`.
    fn step_masses(
        &self,
        robot: usize,
        masses: &[f64],
        action: usize,
        rest: &mut [f64],
    ) -> MassStep {
        let mass: f64 = masses.iter().sum();
        let (reward, moved) = if action == TAG {
            let hit = masses[robot];
            let reward = TAG_REWARD * hit + FAILED_TAG_REWARD * (mass - hit);
            (reward, robot)
        } else {
            (MOVE_REWARD * mass, self.grid.move_robot(robot, action))
        };
        rest.fill(0.0);
        for (o, &m) in masses.iter().enumerate().filter(|e| *e.1 > 0.0) {
            if action == TAG && o == robot {
                continue;
            }
            for &(cell, p) in self.grid.opponent_spread(robot, o) {
                rest[usize::from(cell)] += p * m;
            }
        }
        let caught = std::mem::take(&mut rest[moved]);
        MassStep {
            reward,
            robot: moved,
            caught,
        }
    }

    /// A lower bound of a state's value: moving forever costs `-1 / (1 - discount)`.
    pub fn tail_value(&self) -> f64 {
        MOVE_REWARD / (1.0 - self.discount)
    }

    /// The grid.
    pub fn grid(&self) -> &ChaseGrid {
        &self.grid
    }

    /// The fully observable chase's optimal action with the robot on `robot` and the
    /// opponent on `opponent`.
    pub fn mdp_action(&self, robot: usize, opponent: usize) -> usize {
        self.mdp.action(robot, opponent)
    }

    /// The MDP value of a state (0 once tagged).
    pub fn upper_value(&self, state: &ChaseState) -> f64 {
        if state.tagged {
            0.0
        } else {
            self.mdp.value(state.robot, state.opponent)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tag_grid() -> ChaseGrid {
        ChaseGrid::new(5, 10, |r, c| r >= 3 || (5..=7).contains(&c))
    }

    #[test]
    fn opponent_distribution_matches_its_sampler() {
        let g = tag_grid();
        assert_eq!(g.num_cells(), 29);
        for robot in 0..g.num_cells() {
            for opp in 0..g.num_cells() {
                let dist = g.opponent_moves(robot, opp);
                assert!((dist.iter().map(|d| d.1).sum::<f64>() - 1.0).abs() < 1e-12);
                let mut counts = vec![0usize; g.num_cells()];
                let n = 1000;
                for i in 0..n {
                    counts[g.sample_opponent(robot, opp, (i as f64 + 0.5) / n as f64)] += 1;
                }
                for (c, p) in dist {
                    assert!(
                        (counts[c] as f64 / n as f64 - p).abs() < 1e-9,
                        "{robot} {opp} {c}"
                    );
                }
            }
        }
    }

    #[test]
    fn opponent_moves_away_with_point_eight_when_both_coordinates_differ() {
        let g = tag_grid();
        let robot = g.cell_at(4, 0).unwrap();
        let opp = g.cell_at(3, 2).unwrap();
        let dist = g.opponent_moves(robot, opp);
        let p = |r, c| {
            dist.iter()
                .find(|d| d.0 == g.cell_at(r, c).unwrap())
                .map_or(0.0, |d| d.1)
        };
        assert!((p(3, 3) - 0.4).abs() < 1e-12);
        // Moving up from row 3 at column 2 is blocked: that share stays.
        assert!((p(3, 2) - 0.6).abs() < 1e-12);
    }

    #[test]
    fn the_policy_takes_the_mdp_action_of_the_most_frequent_cells() {
        let g = tag_grid();
        let h = ChaseHeuristics::new(&g, 0.95);
        let state = |robot, opponent| ChaseState {
            robot,
            opponent,
            tagged: false,
        };
        // Robot cells 20 and 27 three times each (interleaved): 20; opponent 24 wins. The
        // opponent lies east of 20 and west of 27.
        let states = [
            state(20, 24),
            state(27, 24),
            state(27, 1),
            state(20, 24),
            state(20, 1),
            state(27, 4),
        ];
        let chosen = h.policy_action(states.iter());
        assert_eq!(chosen, h.mdp.action(20, 24));
        // That action closes in on the opponent, and from 27 the way is the other one.
        assert!(g.distance(g.move_robot(20, chosen), 24) < g.distance(20, 24));
        assert_eq!(chosen, EAST);
        assert_eq!(h.mdp.action(27, 24), WEST);
        let on_it = [state(7, 7), state(7, 7), state(7, 2)];
        assert_eq!(h.policy_action(on_it.iter()), TAG);
        assert_eq!(h.policy_action([].iter()), TAG);
    }

    #[test]
    fn the_policy_chases_a_near_likely_cell_before_a_far_more_likely_one() {
        let g = tag_grid();
        let h = ChaseHeuristics::new(&g, 0.95);
        let state = |opponent| ChaseState {
            robot: 20,
            opponent,
            tagged: false,
        };
        // From 20 (row 4, column 1) the corner 19 is one move away, 28 eight moves.
        assert_eq!((g.distance(20, 19), g.distance(20, 28)), (1, 8));
        let (near, far) = (h.mdp.action(20, 19), h.mdp.action(20, 28));
        assert_ne!(near, far);
        // Three at 19 against four at 28: 3 * 0.95 > 4 * 0.95^8.
        let states: Vec<_> = [28, 28, 19, 28, 19, 28, 19].map(state).into();
        assert_eq!(h.policy_action(states.iter()), near);
        // Two against four: 2 * 0.95 < 4 * 0.95^8, the far cell.
        let states: Vec<_> = [28, 28, 19, 28, 19, 28].map(state).into();
        assert_eq!(h.policy_action(states.iter()), far);
    }

    /// The first index whose mass is within rounding (relative to `scale`) of `top`.
    fn first_near(masses: &[f64], top: f64, scale: f64) -> usize {
        masses
            .iter()
            .position(|&m| m >= top - 1e-9 * scale)
            .unwrap_or(0)
    }

    /// The default policy's value by recursion over observation groups of weighted
    /// states, the reference for [`ChaseHeuristics::observed_chase_value`].
    fn grouped_value(h: &ChaseHeuristics, group: &[(ChaseState, f64)], steps: usize) -> f64 {
        if steps == 0 || group.is_empty() {
            return 0.0;
        }
        let n = h.grid.num_cells();
        let (mut robots, mut opponents) = (vec![0.0; n], vec![0.0; n]);
        for (s, w) in group {
            robots[s.robot] += w;
            opponents[s.opponent] += w;
        }
        let scale: f64 = group.iter().map(|g| g.1).sum();
        let robot = first_near(&robots, robots.iter().copied().fold(0.0, f64::max), scale);
        let near = |c: usize| opponents[c] * 0.95f64.powi(h.grid.distance(robot, c) as i32);
        let top = (0..n).map(near).fold(0.0, f64::max);
        let goal = (0..n).position(|c| near(c) >= top - 1e-9 * scale).unwrap();
        let action = h.mdp.action(robot, goal);
        let mut value = 0.0;
        // Weighted next states by what the robot sees: its cell, and whether the opponent
        // shares it.
        type Seen = (usize, bool);
        let mut next: Vec<(Seen, Vec<(ChaseState, f64)>)> = Vec::new();
        for &(s, w) in group {
            let (reward, outcomes) = chase_transitions(&h.grid, s.robot, s.opponent, action);
            value += w * reward;
            for (cells, p) in outcomes.into_iter().filter_map(|(t, p)| Some((t?, p))) {
                let state = ChaseState {
                    robot: cells.0,
                    opponent: cells.1,
                    tagged: false,
                };
                let seen = (state.robot, state.robot == state.opponent);
                match next.iter_mut().find(|e| e.0 == seen) {
                    Some(e) => e.1.push((state, w * p)),
                    None => next.push((seen, vec![(state, w * p)])),
                }
            }
        }
        let future: f64 = next
            .iter()
            .map(|(_, g)| grouped_value(h, g, steps - 1))
            .sum();
        value + 0.95 * future
    }

    #[test]
    fn the_expected_policy_value_matches_a_recursion_over_observations() {
        use rand::{RngExt, SeedableRng};
        let g = tag_grid();
        let h = ChaseHeuristics::new(&g, 0.95);
        let n = g.num_cells();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for case in 0..40 {
            // Half the cases share one robot cell (a node after the first step), half
            // spread the robot too (the root).
            let robots = if case % 2 == 0 { 1 } else { 3 };
            let cells: Vec<usize> = (0..robots).map(|_| rng.random_range(0..n)).collect();
            let states: Vec<ChaseState> = (0..12)
                .map(|_| ChaseState {
                    robot: cells[rng.random_range(0..robots)],
                    opponent: rng.random_range(0..n),
                    tagged: false,
                })
                .collect();
            let weighted: Vec<(ChaseState, f64)> = states.iter().map(|&s| (s, 1.0)).collect();
            for steps in [1, 2, 5, 9] {
                let fast = h.observed_chase_value(states.iter(), steps);
                let slow = grouped_value(&h, &weighted, steps);
                assert!((fast - slow).abs() < 1e-9, "{case} {steps}: {fast} {slow}");
            }
            // Never above the MDP's values, the upper bound the search pairs it with.
            let upper: f64 = states.iter().map(|s| h.upper_value(s)).sum();
            assert!(h.observed_chase_value(states.iter(), 90) <= upper + 1e-9);
        }
    }

    #[test]
    fn the_mdp_is_solved_and_tags_only_on_the_opponent() {
        let g = tag_grid();
        let mdp = ChaseMdp::solve(&g, 0.95);
        let n = g.num_cells();
        assert!((mdp.value(3, 3) - TAG_REWARD).abs() < 1e-9);
        // From cell 0, an opponent one cell away is worth more than one in the far corner.
        assert!(mdp.value(0, 28) < mdp.value(0, 1));
        for robot in 0..n {
            for opponent in 0..n {
                // Bellman's equation holds for the greedy action, which no action beats.
                let q = |a| {
                    let (r, next) = chase_transitions(&g, robot, opponent, a);
                    r + 0.95
                        * next
                            .iter()
                            .map(|(t, p)| t.map_or(0.0, |(rb, op)| p * mdp.value(rb, op)))
                            .sum::<f64>()
                };
                let a = mdp.action(robot, opponent);
                assert!((q(a) - mdp.value(robot, opponent)).abs() < 1e-6);
                assert!((0..5).all(|b| q(b) <= q(a) + 1e-6));
                assert_eq!(a == TAG, robot == opponent, "{robot} {opponent}");
            }
        }
    }
}
