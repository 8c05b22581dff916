//! The LaserTag benchmark (Somani et al. 2013) on a 7 x 11 grid with 8 obstacles placed by a
//! fixed seed: Tag's actions, rewards and opponent, an unknown start cell for the robot, and
//! an 8-beam laser whose readings are only ever shortened by noise.
//!
//! The map of [`LaserTag::new`] ([`LASER_TAG_MAP_SEED`], `#` an obstacle, row 0 at the top,
//! 69 free cells):
//!
//! ```text
//! .....#.....
//! #.......#..
//! ..#......#.
//! ...........
//! ..#..#.....
//! ......#....
//! ...........
//! ```

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::grid_chase::{ChaseGrid, ChaseHeuristics, ChaseState, TAG, chase_step};
use crate::solvers::pomdp::bounds::{DefaultPolicy, Particle, UpperBound};
use crate::solvers::pomdp::model::{GenerativeModel, ObservationLikelihood, Step, uniform01};

/// Discount of LaserTag.
pub const LASER_TAG_DISCOUNT: f64 = 0.95;
/// Seed that places the obstacles (the first seed from this one whose map is connected).
pub const LASER_TAG_MAP_SEED: u64 = 2013;
/// Rows of the map.
pub const LASER_TAG_ROWS: usize = 7;
/// Columns of the map.
pub const LASER_TAG_COLS: usize = 11;
/// Number of obstacle cells.
pub const LASER_TAG_OBSTACLES: usize = 8;
/// Standard deviation of the laser noise.
pub const LASER_NOISE_SIGMA: f64 = 2.5;
/// The observation that robot and opponent share a cell (all beams report it).
pub const SAME_CELL: u64 = u64::MAX;

/// Beam directions `(d_row, d_col)`: N, E, S, W, NE, SE, SW, NW.
const BEAMS: [(isize, isize); 8] = [
    (-1, 0),
    (0, 1),
    (1, 0),
    (0, -1),
    (-1, 1),
    (1, 1),
    (1, -1),
    (-1, -1),
];

/// LaserTag. Observations pack the 8 readings (4 bits each, beam `i` at bits `4i..4i+4`),
/// or are [`SAME_CELL`].
#[derive(Debug, Clone, PartialEq)]
pub struct LaserTag {
    grid: ChaseGrid,
    obstacles: Vec<(usize, usize)>,
    /// Steps to the first blocking cell, per `(robot * n + opponent) * 8 + beam`.
    steps: Vec<u8>,
    /// Reading probabilities per `[diagonal][steps]`.
    pmf: [Vec<Vec<f64>>; 2],
}

fn erf(x: f64) -> f64 {
    // Abramowitz and Stegun 7.1.26 (absolute error below 1.5e-7).
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let y = 1.0 - poly * (-x * x).exp();
    if x >= 0.0 { y } else { -y }
}

fn phi(x: f64) -> f64 {
    0.5 * (1.0 + erf(x / (LASER_NOISE_SIGMA * std::f64::consts::SQRT_2)))
}

/// Probabilities of the readings `0..ceil(d)` for true range `d`:
/// `P(k) = 2 [Phi(min(d, k + 1) - d) - Phi(k - d)]`, the subtracted term 0 for `k = 0`.
pub fn reading_distribution(d: f64) -> Vec<f64> {
    let top = d.ceil() as usize;
    let mut p: Vec<f64> = (0..top)
        .map(|k| {
            let k = k as f64;
            let low = if k == 0.0 { 0.0 } else { phi(k - d) };
            2.0 * (phi((k + 1.0).min(d) - d) - low)
        })
        .collect();
    let total: f64 = p.iter().sum();
    for x in &mut p {
        *x /= total;
    }
    p
}

impl Default for LaserTag {
    fn default() -> Self {
        Self::new()
    }
}

impl LaserTag {
    /// The map of [`LASER_TAG_MAP_SEED`].
    pub fn new() -> Self {
        Self::with_seed(LASER_TAG_MAP_SEED)
    }

    /// The map whose obstacles come from `seed` (or the first following seed giving a
    /// connected map).
    pub fn with_seed(seed: u64) -> Self {
        let (rows, cols) = (LASER_TAG_ROWS, LASER_TAG_COLS);
        let (grid, obstacles) = (seed..)
            .map(|s| {
                let mut rng = ChaCha8Rng::seed_from_u64(s);
                let mut obstacles: Vec<(usize, usize)> = Vec::new();
                while obstacles.len() < LASER_TAG_OBSTACLES {
                    let cell = (uniform01(&mut rng) * (rows * cols) as f64) as usize;
                    let rc = (cell / cols, cell % cols);
                    if !obstacles.contains(&rc) {
                        obstacles.push(rc);
                    }
                }
                obstacles.sort_unstable();
                let grid = ChaseGrid::new(rows, cols, |r, c| !obstacles.contains(&(r, c)));
                (grid, obstacles)
            })
            .find(|(g, _)| g.is_connected())
            .expect("some seed gives a connected map");
        let n = grid.num_cells();
        let mut steps = vec![0u8; n * n * 8];
        for r in 0..n {
            for o in 0..n {
                for (b, &(dr, dc)) in BEAMS.iter().enumerate() {
                    let mut k = 1u8;
                    let mut cell = r;
                    while let Some(next) = grid.offset(cell, dr, dc) {
                        if next == o {
                            break;
                        }
                        cell = next;
                        k += 1;
                    }
                    steps[(r * n + o) * 8 + b] = k;
                }
            }
        }
        let longest = rows.max(cols) + 1;
        let pmf = [
            (0..=longest)
                .map(|k| reading_distribution(k as f64))
                .collect(),
            (0..=longest)
                .map(|k| reading_distribution(k as f64 * std::f64::consts::SQRT_2))
                .collect(),
        ];
        LaserTag {
            grid,
            obstacles,
            steps,
            pmf,
        }
    }

    /// The grid of free cells.
    pub fn grid(&self) -> &ChaseGrid {
        &self.grid
    }

    /// The obstacle cells `(row, column)`.
    pub fn obstacles(&self) -> &[(usize, usize)] {
        &self.obstacles
    }

    /// The map as text: `#` obstacle, `.` free, one line per row.
    pub fn map_text(&self) -> String {
        let mut out = String::new();
        for r in 0..LASER_TAG_ROWS {
            for c in 0..LASER_TAG_COLS {
                out.push(if self.grid.cell_at(r, c).is_some() {
                    '.'
                } else {
                    '#'
                });
            }
            out.push('\n');
        }
        out
    }

    /// The readings' distribution of beam `beam` in `state`.
    fn beam_pmf(&self, state: &ChaseState, beam: usize) -> &[f64] {
        let n = self.grid.num_cells();
        let k = self.steps[(state.robot * n + state.opponent) * 8 + beam] as usize;
        &self.pmf[usize::from(beam >= 4)][k]
    }

    /// The online planner's default policy and upper bound for LaserTag.
    pub fn heuristics(&self) -> LaserTagHeuristics {
        LaserTagHeuristics::new(&self.grid)
    }
}

impl GenerativeModel for LaserTag {
    type State = ChaseState;
    type Action = usize;
    type Observation = u64;

    fn discount(&self) -> f64 {
        LASER_TAG_DISCOUNT
    }
    fn actions(&self) -> Vec<usize> {
        (0..=TAG).collect()
    }
    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> ChaseState {
        let n = self.grid.num_cells();
        let robot = ((uniform01(rng) * n as f64) as usize).min(n - 1);
        let opponent = ((uniform01(rng) * n as f64) as usize).min(n - 1);
        ChaseState {
            robot,
            opponent,
            tagged: false,
        }
    }
    #[inline(always)]
    fn step<R: Rng + ?Sized>(
        &self,
        state: &ChaseState,
        action: &usize,
        rng: &mut R,
    ) -> Step<ChaseState, u64> {
        let (next, reward) = chase_step(&self.grid, state, *action, uniform01(rng));
        if next.tagged || next.robot == next.opponent {
            return Step {
                next,
                observation: SAME_CELL,
                reward,
            };
        }
        let mut observation = 0u64;
        for beam in 0..8 {
            let u = uniform01(rng);
            let mut acc = 0.0;
            let pmf = self.beam_pmf(&next, beam);
            let mut k = pmf.len() - 1;
            for (i, p) in pmf.iter().enumerate() {
                acc += p;
                if u < acc {
                    k = i;
                    break;
                }
            }
            observation |= (k as u64) << (4 * beam);
        }
        Step {
            next,
            observation,
            reward,
        }
    }
    #[inline(always)]
    fn step_unobserved<R: Rng + ?Sized>(
        &self,
        state: &ChaseState,
        action: &usize,
        rng: &mut R,
    ) -> (ChaseState, f64) {
        chase_step(&self.grid, state, *action, uniform01(rng))
    }
    fn is_terminal(&self, state: &ChaseState) -> bool {
        state.tagged
    }
}

impl ObservationLikelihood for LaserTag {
    fn observation_likelihood(&self, _action: &usize, next: &ChaseState, observation: &u64) -> f64 {
        let same = next.tagged || next.robot == next.opponent;
        if same || *observation == SAME_CELL {
            return f64::from(u8::from(same && *observation == SAME_CELL));
        }
        (0..8)
            .map(|beam| {
                let k = ((observation >> (4 * beam)) & 0xF) as usize;
                self.beam_pmf(next, beam).get(k).copied().unwrap_or(0.0)
            })
            .product()
    }
}

/// LaserTag's default policy and upper bound (MDP values).
///
/// The default policy sweeps the root belief: before its first trial a search plans a tour
/// from the root's most likely robot cell, each step one move along a shortest path towards
/// the cell with the most root probability discounted by its distance
/// (`mass * discount^moves`) among the cells the tour has not entered yet (once it has
/// entered every cell with probability, it starts over). At depth `d` below the root the
/// policy moves towards the tour's cell for depth `d + 1` (a node the tree's actions took
/// off the tour heads back to where the tour is by then); where the robot is already on
/// it, it takes the fully observable chase's action towards the goal the root belief gives
/// its cell alone. It tags when the robot is on the opponent, which the robot observes.
///
/// It reads no hidden state of a node but the robot's cell. LaserTag's readings make almost
/// every observation unique, so below the root nearly every node holds one scenario, and a
/// policy that read the opponent's cell from its node's particles (the policy of Tag)
/// would chase that one scenario's opponent as if it saw it: the tree would value
/// every belief as the fully observable chase does (QMDP), and the robot would wait where
/// the belief's modes pull equally, since QMDP expects them to be resolved at the next
/// step. A policy that heads for the root belief's best cell from wherever it stands, on
/// the other hand, goes back and forth between the two best cells once it reaches the
/// first: the tour carries on to the next mode instead, as the belief would once the robot
/// has not found the opponent where it looked (the depth stands in for that history).
#[derive(Debug, Clone, PartialEq)]
pub struct LaserTagHeuristics {
    chase: ChaseHeuristics,
    /// The root belief's probability of each opponent cell (of the last search).
    root_opponents: Vec<f64>,
    /// The goal for each robot cell under `root_opponents` (`None`: no opponent cell but
    /// the robot's has any).
    goals: Vec<Option<usize>>,
    /// The robot's cell at each depth of the last search's sweep.
    tour: Vec<usize>,
}

impl LaserTagHeuristics {
    fn new(grid: &ChaseGrid) -> Self {
        let n = grid.num_cells();
        let mut heuristics = LaserTagHeuristics {
            chase: ChaseHeuristics::new(grid, LASER_TAG_DISCOUNT),
            root_opponents: vec![1.0 / n as f64; n],
            goals: Vec::new(),
            tour: Vec::new(),
        };
        heuristics.set_goals();
        heuristics
    }

    /// The goal of each robot cell: the opponent cell other than the robot's with the
    /// most root probability discounted by its distance (the first of equal ones).
    fn set_goals(&mut self) {
        let goals = (0..self.chase.grid().num_cells())
            .map(|robot| self.best_cell(robot, &self.root_opponents));
        self.goals = goals.collect();
    }

    /// The cell other than `from` with the largest `mass * discount^moves` from it (the
    /// first of equal ones), `None` if no other cell has mass.
    fn best_cell(&self, from: usize, masses: &[f64]) -> Option<usize> {
        let grid = self.chase.grid();
        let mut goal = None;
        let mut best = 0.0;
        for (cell, &mass) in masses.iter().enumerate() {
            if cell == from || mass <= 0.0 {
                continue;
            }
            let value = mass * self.chase.discount_after(grid.distance(from, cell));
            if value > best {
                (goal, best) = (Some(cell), value);
            }
        }
        goal
    }

    /// The sweep from `start`: at each step one move along a shortest path towards the
    /// cell with the most uncleared root probability discounted by its distance, clearing
    /// each cell the robot enters (all cleared: the root probabilities again).
    fn sweep(&self, start: usize, steps: usize) -> Vec<usize> {
        let mut masses = self.root_opponents.clone();
        masses[start] = 0.0;
        let mut tour = vec![start];
        let mut cur = start;
        let mut fresh = true;
        while tour.len() <= steps {
            let Some(goal) = self.best_cell(cur, &masses) else {
                if fresh {
                    break;
                }
                masses.clone_from(&self.root_opponents);
                masses[cur] = 0.0;
                fresh = true;
                continue;
            };
            fresh = false;
            if let Some(a) = self.move_towards(cur, goal) {
                cur = self.chase.grid().move_robot(cur, a);
            }
            masses[cur] = 0.0;
            tour.push(cur);
        }
        tour
    }

    /// The first move (in action order) that shortens the way from `from` to `goal`, if
    /// any.
    fn move_towards(&self, from: usize, goal: usize) -> Option<usize> {
        let grid = self.chase.grid();
        let d = grid.distance(from, goal);
        (0..TAG).find(|&a| grid.distance(grid.move_robot(from, a), goal) < d)
    }

    /// The most frequent robot cell of `particles` (the lowest of equal ones).
    fn robot_cell(&self, particles: &[Particle<ChaseState>]) -> usize {
        let first = particles.first().map_or(0, |p| p.state.robot);
        if particles.iter().all(|p| p.state.robot == first) {
            return first;
        }
        let mut counts = vec![0u32; self.chase.grid().num_cells()];
        for p in particles {
            counts[p.state.robot] += 1;
        }
        let (best, _) = counts
            .iter()
            .enumerate()
            .fold((0, 0), |b, (c, &k)| if k > b.1 { (c, k) } else { b });
        best
    }
}

impl DefaultPolicy<LaserTag> for LaserTagHeuristics {
    fn action(&self, _model: &LaserTag, particles: &[Particle<ChaseState>]) -> usize {
        if particles.is_empty() || particles.iter().all(|p| p.state.robot == p.state.opponent) {
            return TAG;
        }
        let robot = self.robot_cell(particles);
        match self.goals[robot] {
            Some(goal) => self.chase.mdp_action(robot, goal),
            None => self.chase.policy_action(particles.iter().map(|p| &p.state)),
        }
    }

    fn action_at(
        &self,
        model: &LaserTag,
        particles: &[Particle<ChaseState>],
        depth: usize,
    ) -> usize {
        if particles.is_empty() || particles.iter().all(|p| p.state.robot == p.state.opponent) {
            return TAG;
        }
        let robot = self.robot_cell(particles);
        let scheduled = self.tour[(depth + 1).min(self.tour.len() - 1)];
        if scheduled == robot {
            return self.action(model, particles);
        }
        self.move_towards(robot, scheduled)
            .unwrap_or_else(|| self.action(model, particles))
    }

    fn start_search(&mut self, _model: &LaserTag, root: &[Particle<ChaseState>]) {
        self.root_opponents.fill(0.0);
        let share = 1.0 / root.len().max(1) as f64;
        for p in root {
            self.root_opponents[p.state.opponent] += share;
        }
        self.set_goals();
        let start = self.robot_cell(root);
        self.tour = self.sweep(start, 100);
    }

    fn tail_value(&self, _model: &LaserTag, _state: &ChaseState) -> f64 {
        self.chase.tail_value()
    }
}

impl UpperBound<LaserTag> for LaserTagHeuristics {
    fn value(&self, _model: &LaserTag, state: &ChaseState) -> f64 {
        self.chase.upper_value(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_only_shorten_and_sum_to_one() {
        for d in [
            1.0,
            2.0,
            std::f64::consts::SQRT_2,
            5.0,
            7.0 * std::f64::consts::SQRT_2,
            11.0,
        ] {
            let p = reading_distribution(d);
            assert_eq!(p.len(), d.ceil() as usize);
            assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            assert!(p.iter().all(|&x| x >= 0.0));
        }
        assert_eq!(reading_distribution(1.0), vec![1.0]);
        // Phi(-0.4) = 0.344578 for sigma 2.5: P(0 | d = 2) = 2 Phi(-0.4), and the reading
        // just below an integer range always has 2 (Phi(0) - Phi(-0.4)).
        let p = reading_distribution(2.0);
        assert!((p[0] - 0.689156).abs() < 1e-5, "{p:?}");
        let p = reading_distribution(11.0);
        assert!((p[10] - 0.310844).abs() < 1e-5, "{p:?}");
    }

    #[test]
    fn observations_have_the_likelihood_of_their_beams() {
        let m = LaserTag::new();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for _ in 0..200 {
            let s = m.sample_initial(&mut rng);
            let step = m.step(&s, &0, &mut rng);
            let l = m.observation_likelihood(&0, &step.next, &step.observation);
            assert!(l > 0.0 && l <= 1.0);
            if step.observation != SAME_CELL {
                let other = ChaseState {
                    opponent: step.next.robot,
                    ..step.next
                };
                assert_eq!(m.observation_likelihood(&0, &other, &step.observation), 0.0);
            }
        }
    }

    #[test]
    fn the_default_policy_heads_for_the_root_belief_not_for_a_nodes_hidden_opponent() {
        let m = LaserTag::new();
        let g = m.grid();
        let mut h = m.heuristics();
        let particle = |robot, opponent, scenario| Particle {
            state: ChaseState {
                robot,
                opponent,
                tagged: false,
            },
            scenario,
        };
        let robot = g.cell_at(3, 5).unwrap();
        // The root belief: the opponent at (3, 0) three times as often as at (3, 10), both
        // five moves away.
        let (west, east) = (g.cell_at(3, 0).unwrap(), g.cell_at(3, 10).unwrap());
        let root: Vec<_> = [west, west, west, east]
            .into_iter()
            .enumerate()
            .map(|(i, o)| particle(robot, o, i as u32))
            .collect();
        h.start_search(&m, &root);
        let goal = h.chase.mdp_action(robot, west);
        assert_eq!(g.distance(g.move_robot(robot, goal), west), 4);
        // A node of one scenario gets the same action wherever its opponent is.
        for opponent in (0..g.num_cells()).filter(|&o| o != robot) {
            assert_eq!(h.action(&m, &[particle(robot, opponent, 0)]), goal);
        }
        // On the opponent's cell (which the robot observes) it tags.
        assert_eq!(h.action(&m, &[particle(robot, robot, 0)]), TAG);
        // The goal weighs distance: five particles next to the robot beat six five moves
        // away (5 * 0.95 > 6 * 0.95^5), four do not.
        let near = g.cell_at(2, 5).unwrap();
        for (count, goal) in [(5, near), (4, west)] {
            let root: Vec<_> = std::iter::repeat_n(near, count)
                .chain(std::iter::repeat_n(west, 6))
                .enumerate()
                .map(|(i, o)| particle(robot, o, i as u32))
                .collect();
            h.start_search(&m, &root);
            assert_eq!(
                h.action(&m, &[particle(robot, east, 0)]),
                h.chase.mdp_action(robot, goal),
                "{count}"
            );
        }
        assert_ne!(
            h.chase.mdp_action(robot, near),
            h.chase.mdp_action(robot, west)
        );
    }

    #[test]
    fn the_default_policy_sweeps_on_to_the_next_mode_instead_of_going_back_and_forth() {
        let m = LaserTag::new();
        let g = m.grid();
        let mut h = m.heuristics();
        let at = |row, col| g.cell_at(row, col).unwrap();
        let node = |robot| {
            [Particle {
                state: ChaseState {
                    robot,
                    opponent: at(6, 10),
                    tagged: false,
                },
                scenario: 0,
            }]
        };
        // From (3, 5) the root belief has the opponent at (3, 0) three times, next to it at
        // (3, 1) twice and at (3, 10) once; row 3 is free.
        let root: Vec<_> = [(3, 0), (3, 0), (3, 0), (3, 1), (3, 1), (3, 10)]
            .into_iter()
            .enumerate()
            .map(|(i, (row, col))| Particle {
                state: ChaseState {
                    robot: at(3, 5),
                    opponent: at(row, col),
                    tagged: false,
                },
                scenario: i as u32,
            })
            .collect();
        h.start_search(&m, &root);
        let (east, west) = (1, 3);
        // West first, through (3, 1), to (3, 0) at depth 5.
        for depth in 0..5 {
            assert_eq!(h.action_at(&m, &node(at(3, 5 - depth)), depth), west);
        }
        // Then on east: both western cells have been entered.
        for depth in 5..15 {
            assert_eq!(
                h.action_at(&m, &node(at(3, depth - 5)), depth),
                east,
                "{depth}"
            );
        }
        // Heading for the best cell from wherever it stands would turn back at (3, 1).
        assert_eq!(
            h.action(&m, &node(at(3, 1))),
            h.chase.mdp_action(at(3, 1), at(3, 0))
        );
        assert_eq!(
            g.move_robot(at(3, 1), h.action(&m, &node(at(3, 1)))),
            at(3, 0)
        );
        // Off the tour, a node heads for where the tour is at its depth.
        assert_eq!(h.action_at(&m, &node(at(3, 8)), 10), west);
    }

    #[test]
    fn a_step_without_its_observation_has_the_steps_state_and_reward() {
        let m = LaserTag::new();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for i in 0..500u64 {
            let s = m.sample_initial(&mut rng);
            let a = (i % 5) as usize;
            let step = m.step(&s, &a, &mut ChaCha8Rng::seed_from_u64(i));
            let unobserved = m.step_unobserved(&s, &a, &mut ChaCha8Rng::seed_from_u64(i));
            assert_eq!(unobserved, (step.next, step.reward));
        }
    }

    #[test]
    fn the_fixed_seed_gives_the_documented_map() {
        let m = LaserTag::new();
        assert_eq!(m.map_text(), MAP_TEXT);
    }

    /// The map documented in this module's docs.
    const MAP_TEXT: &str = "\
.....#.....
#.......#..
..#......#.
...........
..#..#.....
......#....
...........
";
}
