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
        LaserTagHeuristics(ChaseHeuristics::new(&self.grid, LASER_TAG_DISCOUNT))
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

/// LaserTag's default policy (mode-MDP, valued by rollouts) and upper bound (MDP values).
#[derive(Debug, Clone, PartialEq)]
pub struct LaserTagHeuristics(ChaseHeuristics);

impl DefaultPolicy<LaserTag> for LaserTagHeuristics {
    fn action(&self, _model: &LaserTag, particles: &[Particle<ChaseState>]) -> usize {
        self.0.policy_action(particles.iter().map(|p| &p.state))
    }

    fn tail_value(&self, _model: &LaserTag, _state: &ChaseState) -> f64 {
        self.0.tail_value()
    }
}

impl UpperBound<LaserTag> for LaserTagHeuristics {
    fn value(&self, _model: &LaserTag, state: &ChaseState) -> f64 {
        self.0.upper_value(state)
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
