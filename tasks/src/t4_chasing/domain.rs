//! Task 4's models, shared by its three implementations: the chase POMDP on a grid
//! abstraction of the known map, the target's motion model from the exported target
//! parameters, the observation model over the tracking skill's coarse output, the particle
//! belief, the DESPOT planner with its bounds, and how a planned move is driven.
//!
//! - [`CellMap`]: square cells of [`CELL`] m on `planning`'s occupancy grid, centred on the
//!   multiples of 0.5 m, free when the centre keeps the robot's radius plus
//!   [`CENTRE_MARGIN`] from every wall surface, joined by the grid's 8-connected moves
//!   (a diagonal move needs both cells beside it) whose straight segment keeps the radius
//!   plus [`MOVE_MARGIN`]. Every door of world t4 (1.2 m wide, centred on a multiple of
//!   0.5 m) holds a free cell on its centre, 0.55 m from either jamb's surface, so every
//!   door stays passable. The map of t4 has 1007 free cells that connect, so the chase has
//!   1007 x 1007 = 1,014,049 states (robot cell, target cell) plus the caught state;
//!   shortest move counts (`planning`'s [`MoveCounts`]), the cells' mutual visibility (line
//!   of sight within laser range) and readings are tabulated once.
//! - [`ChaseModel`]: a step is one move of the robot to a neighbouring cell at its top speed
//!   (1 s straight, 1.41 s diagonally), rewarded by minus its duration; the target follows
//!   the simulator's policy on the cells (it flees along the move that points most directly
//!   away from the robot when it sees it within its sight range, else wanders to a random
//!   neighbour), moving one cell with the probability its speed gives over the step's
//!   duration, and with [`MODEL_NOISE`] to a random neighbour instead. The chase ends
//!   (caught) when the cells' centres are within the catch distance. The observation is a
//!   [`Reading`]: the target's world bearing sector and range band from the robot, or none.
//! - [`Belief`]: particles over the target's cell, updated by `planning`'s particle filter
//!   from each [`Observation`] (a dropped scan only predicts).
//! - [`ChasePlanner`]: DESPOT with a fixed number of trials ([`TRIALS`]), the greedy chase
//!   rule of `planning::skills::chase` that goes for the nearest particle as its default
//!   policy (a cut rollout valued by the distance left to its target), and the
//!   closing-speed bound [`ChaseModel::upper_value`] as its upper bound; it keeps to the
//!   greedy chase's move ([`greedy_move`], towards the belief's most likely cell) unless
//!   the tree's best move is better by more than [`GREEDY_MARGIN`].
//! - [`Sensing`]: the tracking skill on a scan, reduced to the observation.
//! - [`move_path`] and [`pursuit`]: the path the robot follows for a planned move, on which
//!   it replans when it enters another cell or the reading changes.

use std::rc::Rc;
use std::sync::{Arc, Mutex};

use nalgebra::{Isometry2, Point2, Vector2};
use planning::skills::chase::{most_likely_cell, nearest_cell, step_towards};
use planning::skills::scan::LaserScan;
use planning::skills::tracking::{SensorNoise, Tracker, TrackerParams};
use planning::solvers::distances::MoveCounts;
use planning::solvers::grid::{Cell, OccupancyGrid};
use planning::solvers::pomdp::bounds::{DefaultPolicy, Particle, UpperBound};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::model::{GenerativeModel, ObservationLikelihood, Step};
use planning::solvers::pomdp::particles::{DepletionError, FilterConfig, ParticleBelief};
use planning::solvers::raycast::WallMap;
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sim::{KnownMap, ModelParams, TargetParams};

use crate::common::walls::segments;
use crate::interface::Decision;

/// Cell size of the grid abstraction, metres.
pub const CELL: f64 = 0.5;
/// Clearance of a cell's centre from every wall surface beyond the robot's radius, metres.
pub const CENTRE_MARGIN: f64 = 0.2;
/// Clearance along a move's segment from every wall surface beyond the robot's radius, m.
pub const MOVE_MARGIN: f64 = 0.15;
/// Number of bearing sectors of a reading (world frame, sector 0 centred on +x).
pub const SECTORS: u8 = 8;
/// Upper ends of the range bands but the last, metres.
pub const BANDS: [f64; 2] = [1.5, 3.5];
/// Probability that the tracker misses a target in sight.
pub const MISS: f64 = 0.1;
/// Probability of a reading drawn at random (a false candidate, or the target seen off its
/// sector), in sight or not.
pub const FALSE_READING: f64 = 0.02;
/// Probability of each sector beside the target's true one.
pub const SECTOR_SPREAD: f64 = 0.1;
/// Probability of each band beside the target's true one.
pub const BAND_SPREAD: f64 = 0.05;
/// Probability that the target moves to a random neighbour (or stays) instead of following
/// its policy: the cells' rendering of its continuous heading and clearance rules.
pub const MODEL_NOISE: f64 = 0.1;
/// Discount per step.
pub const DISCOUNT: f64 = 0.95;
/// A candidate's near face lies this far in front of the target's centre, metres (the
/// target's radius; the map does not give it).
pub const TARGET_DEPTH: f64 = 0.2;
/// Candidates wider than this are not taken for the target, metres.
pub const MAX_TARGET_WIDTH: f64 = 0.8;
/// The robot claims the catch when the target's estimated centre is this much nearer than
/// the catch distance, metres (the range noise is 1 cm).
pub const CAUGHT_MARGIN: f64 = 0.05;
/// DESPOT trials per plan (see `docs/results.md`, issue 17, for the pilot that chose it).
pub const TRIALS: usize = 10;
/// How much better (in the root's value: discounted seconds, averaged over the scenarios)
/// DESPOT's lower bound of its best move must be than its lower bound of the greedy chase's
/// move for [`ChasePlanner`] to leave the greedy chase (the pilot of `docs/results.md`,
/// issue 30, chose it).
pub const GREEDY_MARGIN: f64 = 0.5;
/// DESPOT scenarios per plan.
pub const SCENARIOS: usize = 20;
/// How far a duration may be from a whole number of seconds and still count as it: the
/// implementations' clocks give the same interval as f64 seconds of simulated time or as
/// the difference of nanosecond stamps, which differ by rounding.
pub const DURATION_TOLERANCE: f64 = 1e-6;
/// Depth of DESPOT's tree, steps.
pub const DEPTH: usize = 20;
/// Steps of a default-policy rollout at most (the rest is valued as a chase that never
/// ends).
pub const ROLLOUT_DEPTH: usize = 10;
/// Steps a cut rollout's chase is taken to last per move between the robot and its
/// scenario's target (see [`ChaseBounds`]'s tail value; the pilot of `docs/results.md`,
/// issue 30, chose it).
pub const TAIL_STEPS_PER_MOVE: f64 = 2.0;
/// A new node's rollout value is estimated from this many of its particles.
pub const ROLLOUT_PARTICLES: usize = 5;
/// Particles of the belief.
pub const PARTICLES: usize = 2000;
/// The stream of the belief's random numbers (the planner's seed is the episode's seed).
pub const BELIEF_STREAM: u64 = 4;

/// The compass moves `(d_col, d_row)`, counter-clockwise from east; move `k` points at
/// `k * 45` degrees in the world frame.
const MOVES: [(i64, i64); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];
/// The unit vector of each move.
const MOVE_DIRECTIONS: [(f64, f64); 8] = {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    [
        (1.0, 0.0),
        (h, h),
        (0.0, 1.0),
        (-h, h),
        (-1.0, 0.0),
        (-h, -h),
        (0.0, -1.0),
        (h, -h),
    ]
};
/// No cell.
const NONE: u32 = u32::MAX;
/// Spacing of the points checked along a move's segment, metres.
const MOVE_CHECK: f64 = 0.05;

/// The length of move `k` in cells (1 or the square root of 2).
fn move_length(k: usize) -> f64 {
    if k.is_multiple_of(2) {
        1.0
    } else {
        std::f64::consts::SQRT_2
    }
}

/// The grid abstraction of the map: free cells of `planning`'s occupancy grid, their moves,
/// shortest move counts and mutual visibility.
#[derive(Debug, Clone, PartialEq)]
pub struct CellMap {
    /// The free cells (of the largest connected set) on `planning`'s grid, cell `(x, y)`
    /// centred on `(x * CELL, y * CELL)`.
    grid: OccupancyGrid,
    /// The number of each free cell per grid index.
    index: Vec<u32>,
    centres: Vec<Point2<f64>>,
    moves: Vec<[u32; 8]>,
    distances: MoveCounts,
    visible: Vec<u64>,
    /// The reading of cell `b`'s centre from cell `a`'s, per `a * n + b`, packed as
    /// `sector * bands + band`.
    readings: Vec<u8>,
}

/// The cell maps built so far in this process, each with the bits of what it was built
/// from ([`CellMap::new`]), the newest last.
static BUILT: Mutex<Vec<(Vec<u64>, Arc<CellMap>)>> = Mutex::new(Vec::new());

/// How many cell maps [`BUILT`] keeps (the built-in worlds have one map each).
const KEPT_MAPS: usize = 4;

impl CellMap {
    /// The cells of `map` for a robot of `robot_radius` whose laser reaches `laser_range`.
    ///
    /// The tables are worked out once per process and map: a call with the same walls,
    /// extent, radius and range as an earlier one (bit for bit) gets a copy of the map that
    /// call built, equal to one built anew (a sweep runs hundreds of task-4 episodes on
    /// the one map of world t4).
    ///
    /// # Panics
    /// When the map is empty (a [`KnownMap`] of the simulator never is).
    pub fn new(map: &KnownMap, robot_radius: f64, laser_range: f64) -> CellMap {
        let mut key: Vec<u64> = [
            map.width,
            map.height,
            map.wall_thickness,
            robot_radius,
            laser_range,
        ]
        .iter()
        .map(|v| v.to_bits())
        .collect();
        key.extend(
            map.walls
                .iter()
                .flat_map(|w| [w.a.x, w.a.y, w.b.x, w.b.y].map(f64::to_bits)),
        );
        let built = |list: &Vec<(Vec<u64>, Arc<CellMap>)>| {
            list.iter()
                .find(|(k, _)| *k == key)
                .map(|(_, cells)| cells.clone())
        };
        // A poisoned lock only means another thread panicked; the list is still whole.
        let lock = || BUILT.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(cells) = built(&lock()) {
            return (*cells).clone();
        }
        let cells = Arc::new(CellMap::build(map, robot_radius, laser_range));
        let mut list = lock();
        if built(&list).is_none() {
            list.push((key, cells.clone()));
            let excess = list.len().saturating_sub(KEPT_MAPS);
            list.drain(..excess);
        }
        (*cells).clone()
    }

    /// Builds the cell map of [`CellMap::new`].
    fn build(map: &KnownMap, robot_radius: f64, laser_range: f64) -> CellMap {
        let walls = segments(&map.walls);
        let surfaces = WallMap::new(&walls, map.wall_thickness);
        let cols = (map.width / CELL).floor() as usize + 1;
        let rows = (map.height / CELL).floor() as usize + 1;
        let half = Vector2::new(CELL, CELL) / 2.0;
        let mut grid = OccupancyGrid::free(
            Point2::origin() - half,
            Point2::new(cols as f64, rows as f64) * CELL - half,
            CELL,
        )
        .expect("a map has a positive size");
        let mut index = vec![NONE; grid.len()];
        let mut centres = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                let cell = Cell::new(c, r);
                let p = grid.center_of(cell);
                if surfaces.distance_to(&p) >= robot_radius + CENTRE_MARGIN {
                    index[grid.index(cell)] = centres.len() as u32;
                    centres.push(p);
                } else {
                    grid.set_blocked(cell, true);
                }
            }
        }
        let n = centres.len();
        let clear = |a: &Point2<f64>, b: &Point2<f64>| {
            let steps = ((b - a).norm() / MOVE_CHECK).ceil() as usize;
            (0..=steps).all(|i| {
                let p = a + (b - a) * (i as f64 / steps as f64);
                surfaces.distance_to(&p) >= robot_radius + MOVE_MARGIN
            })
        };
        let all_moves: Vec<[u32; 8]> = (0..n)
            .map(|i| {
                let here = grid
                    .cell_of(&centres[i])
                    .expect("a centre lies on its cell");
                std::array::from_fn(|k| {
                    let (dc, dr) = MOVES[k];
                    match grid.step(here, dc, dr) {
                        Some(next) => {
                            let j = index[grid.index(next)];
                            if clear(&centres[i], &centres[j as usize]) {
                                j
                            } else {
                                NONE
                            }
                        }
                        None => NONE,
                    }
                })
            })
            .collect();
        // Only the largest connected set of cells is kept (a closed cabinet has free cells
        // inside that nothing can reach).
        let mut label = vec![usize::MAX; n];
        let mut sizes = Vec::new();
        for start in 0..n {
            if label[start] != usize::MAX {
                continue;
            }
            let mut stack = vec![start];
            label[start] = sizes.len();
            let mut size = 0;
            while let Some(c) = stack.pop() {
                size += 1;
                for &m in all_moves[c].iter().filter(|&&m| m != NONE) {
                    if label[m as usize] == usize::MAX {
                        label[m as usize] = sizes.len();
                        stack.push(m as usize);
                    }
                }
            }
            sizes.push(size);
        }
        let largest = (0..sizes.len()).max_by_key(|&l| (sizes[l], usize::MAX - l));
        let mut renumber = vec![NONE; n];
        let mut kept = 0;
        for (i, l) in label.iter().enumerate() {
            if Some(*l) == largest {
                renumber[i] = kept;
                kept += 1;
            }
        }
        let keep = |i: &usize| renumber[*i] != NONE;
        let moves: Vec<[u32; 8]> = (0..n)
            .filter(keep)
            .map(|i| {
                all_moves[i].map(|m| {
                    if m == NONE {
                        NONE
                    } else {
                        renumber[m as usize]
                    }
                })
            })
            .collect();
        for (g, i) in index.iter_mut().enumerate() {
            if *i != NONE {
                *i = renumber[*i as usize];
                if *i == NONE {
                    grid.set_blocked(grid.cell_at(g), true);
                }
            }
        }
        let centres: Vec<Point2<f64>> = (0..n).filter(keep).map(|i| centres[i]).collect();
        let n = centres.len();
        let distances = MoveCounts::new(n, |c| {
            moves[c]
                .into_iter()
                .filter(|&m| m != NONE)
                .map(|m| m as usize)
        });
        let words = n.div_ceil(64);
        let mut visible = vec![0u64; n * words];
        let mut set = |a: usize, b: usize| visible[a * words + b / 64] |= 1 << (b % 64);
        for a in 0..n {
            set(a, a);
            // The casts from one centre to the others share its view of the walls.
            let view = surfaces.view(&centres[a], laser_range);
            for b in a + 1..n {
                let d = centres[b] - centres[a];
                let len = d.norm();
                if len <= laser_range && view.cast(d.y.atan2(d.x), len).is_none() {
                    set(a, b);
                    set(b, a);
                }
            }
        }
        let bands = BANDS.len() as u8 + 1;
        let packed = |offset: Vector2<f64>| match Reading::of(offset) {
            Reading::Seen { sector, band } => sector * bands + band,
            Reading::Unseen => 0,
        };
        // A reading depends on the offset only, and the centres lie on the grid, so the
        // offsets repeat: each is worked out once per whole-cell offset and reused for
        // an offset of the same bits (any other is worked out on its own).
        let (span_x, span_y) = (2 * cols + 1, 2 * rows + 1);
        let mut known: Vec<Option<([u64; 2], u8)>> = vec![None; span_x * span_y];
        let mut readings = Vec::with_capacity(n * n);
        for a in &centres {
            for b in &centres {
                let offset = b - a;
                let bits = [offset.x.to_bits(), offset.y.to_bits()];
                let key = (
                    (offset.x / CELL).round() + cols as f64,
                    (offset.y / CELL).round() + rows as f64,
                );
                let slot = (key.0 >= 0.0
                    && key.1 >= 0.0
                    && (key.0 as usize) < span_x
                    && (key.1 as usize) < span_y)
                    .then(|| key.1 as usize * span_x + key.0 as usize);
                let reading = match slot.map(|k| (k, known[k])) {
                    Some((_, Some((seen, r)))) if seen == bits => r,
                    Some((k, None)) => {
                        let r = packed(offset);
                        known[k] = Some((bits, r));
                        r
                    }
                    _ => packed(offset),
                };
                readings.push(reading);
            }
        }
        CellMap {
            grid,
            index,
            centres,
            moves,
            distances,
            visible,
            readings,
        }
    }

    /// Number of free cells.
    pub fn len(&self) -> usize {
        self.centres.len()
    }

    /// Whether there is no free cell.
    pub fn is_empty(&self) -> bool {
        self.centres.is_empty()
    }

    /// The centre of a cell.
    pub fn centre(&self, cell: u32) -> Point2<f64> {
        self.centres[cell as usize]
    }

    /// The cell move `k` leads to from `cell`, if the move is open.
    pub fn neighbour(&self, cell: u32, k: usize) -> Option<u32> {
        Some(self.moves[cell as usize][k]).filter(|&m| m != NONE)
    }

    /// The open moves from `cell`, as `(move, cell it leads to)`.
    pub fn open_moves(&self, cell: u32) -> impl Iterator<Item = (usize, u32)> + '_ {
        self.moves[cell as usize]
            .iter()
            .enumerate()
            .filter(|m| *m.1 != NONE)
            .map(|(k, &m)| (k, m))
    }

    /// Shortest number of moves between two cells (`u16::MAX` if unconnected).
    pub fn distance(&self, a: u32, b: u32) -> u16 {
        self.distances
            .get(a as usize, b as usize)
            .map_or(u16::MAX, |d| d as u16)
    }

    /// Whether the centres of two cells see each other within laser range.
    pub fn visible(&self, a: u32, b: u32) -> bool {
        let words = self.len().div_ceil(64);
        self.visible[a as usize * words + b as usize / 64] >> (b % 64) & 1 == 1
    }

    /// The reading of `b`'s centre from `a`'s.
    pub fn reading(&self, a: u32, b: u32) -> Reading {
        let bands = BANDS.len() as u8 + 1;
        let r = self.readings[a as usize * self.len() + b as usize];
        Reading::Seen {
            sector: r / bands,
            band: r % bands,
        }
    }

    /// The free cell holding `p`, or the free cell nearest to it among the cells up to two
    /// rings around it.
    pub fn cell_of(&self, p: &Point2<f64>) -> Option<u32> {
        let (c, r) = ((p.x / CELL).round() as i64, (p.y / CELL).round() as i64);
        let mut best: Option<(f64, u32)> = None;
        for ring in 0..=2i64 {
            for dr in -ring..=ring {
                for dc in -ring..=ring {
                    let (c, r) = (c + dc, r + dr);
                    if c < 0 || r < 0 {
                        continue;
                    }
                    let cell = Cell::new(c as usize, r as usize);
                    if !self.grid.is_free(cell) {
                        continue;
                    }
                    let i = self.index[self.grid.index(cell)];
                    let d = nalgebra::distance(p, &self.centres[i as usize]);
                    if best.is_none_or(|b| d < b.0) {
                        best = Some((d, i));
                    }
                }
            }
            if best.is_some() {
                return best.map(|b| b.1);
            }
        }
        None
    }
}

/// What the robot observes of the target in one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Reading {
    /// No target-like candidate.
    Unseen,
    /// A target-like candidate in this world bearing sector and range band.
    Seen {
        /// Sector, `0..SECTORS`, sector `k` centred on `k * 360 / SECTORS` degrees.
        sector: u8,
        /// Band, `0..=BANDS.len()`.
        band: u8,
    },
}

impl Reading {
    /// The reading of a target `offset` away from the robot (world frame).
    pub fn of(offset: Vector2<f64>) -> Reading {
        let width = std::f64::consts::TAU / f64::from(SECTORS);
        let sector = (offset.y.atan2(offset.x) / width)
            .round()
            .rem_euclid(f64::from(SECTORS));
        let range = offset.norm();
        Reading::Seen {
            sector: sector as u8 % SECTORS,
            band: BANDS.iter().filter(|&&b| range >= b).count() as u8,
        }
    }
}

/// Number of distinct [`Reading::Seen`] readings.
const SEEN_READINGS: f64 = SECTORS as f64 * (BANDS.len() + 1) as f64;

/// A state of the chase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ChaseState {
    /// The robot's cell.
    pub robot: u32,
    /// The target's cell.
    pub target: u32,
    /// Whether the target has been caught (terminal).
    pub caught: bool,
}

/// The chase POMDP; see the module docs.
#[derive(Debug, Clone)]
pub struct ChaseModel {
    cells: Rc<CellMap>,
    target: TargetParams,
    robot_speed: f64,
}

impl ChaseModel {
    /// The model on `cells` from the exported parameters.
    pub fn new(cells: Rc<CellMap>, params: &ModelParams) -> ChaseModel {
        ChaseModel {
            cells,
            target: params.target.clone(),
            robot_speed: params.robot.max_speed,
        }
    }

    /// The cells.
    pub fn cells(&self) -> &CellMap {
        &self.cells
    }

    /// How long move `k` takes the robot, seconds.
    pub fn duration(&self, k: usize) -> f64 {
        move_length(k) * CELL / self.robot_speed
    }

    /// Whether the target on `target` is caught by the robot on `robot`.
    pub fn is_caught(&self, robot: u32, target: u32) -> bool {
        nalgebra::distance(&self.cells.centre(robot), &self.cells.centre(target))
            <= self.target.catch_distance
    }

    /// Whether the target on `target` sees the robot on `robot`.
    pub fn target_sees(&self, robot: u32, target: u32) -> bool {
        let d = nalgebra::distance(&self.cells.centre(robot), &self.cells.centre(target));
        d < self.target.sight_range && self.cells.visible(robot, target)
    }

    /// The target's policy from `target` with the robot on `robot`: the move it takes (or
    /// `None` for a random neighbour, when it wanders) and its speed.
    fn policy(&self, robot: u32, target: u32) -> (Option<usize>, f64) {
        if !self.target_sees(robot, target) {
            return (None, self.target.wander_speed);
        }
        let away = self.cells.centre(target) - self.cells.centre(robot);
        let flee = self
            .cells
            .open_moves(target)
            .map(|(k, _)| {
                let (x, y) = MOVE_DIRECTIONS[k];
                (k, away.x * x + away.y * y)
            })
            .fold(None, |best: Option<(usize, f64)>, m| match best {
                Some(b) if b.1 >= m.1 => best,
                _ => Some(m),
            });
        (flee.map(|f| f.0), self.target.flee_speed)
    }

    /// The probabilities of the target's next cell over `duration` seconds (at most the
    /// time of a diagonal move) with the robot on `robot`, as `(cell, probability)` pairs
    /// that may repeat a cell.
    pub fn target_moves(&self, robot: u32, target: u32, duration: f64) -> Vec<(u32, f64)> {
        let open: Vec<(usize, u32)> = self.cells.open_moves(target).collect();
        let noise = MODEL_NOISE / (open.len() + 1) as f64;
        let mut out: Vec<(u32, f64)> = open.iter().map(|&(_, c)| (c, noise)).collect();
        out.push((target, noise));
        let (chosen, speed) = self.policy(robot, target);
        let share = 1.0 - MODEL_NOISE;
        let mut stay = share;
        let choices: Vec<(usize, u32)> = match chosen {
            Some(k) => open.iter().copied().filter(|m| m.0 == k).collect(),
            None => open.clone(),
        };
        for &(k, c) in &choices {
            let p = share / choices.len() as f64 * self.move_probability(k, speed, duration);
            out.push((c, p));
            stay -= p;
        }
        out.push((target, stay));
        out
    }

    /// Probability that a target at `speed` makes move `k` within `duration`.
    fn move_probability(&self, k: usize, speed: f64, duration: f64) -> f64 {
        (speed * duration / (move_length(k) * CELL)).min(1.0)
    }

    /// Samples the target's next cell over `duration` seconds with the robot on `robot`
    /// (longer durations are taken in steps of at most one second). A duration within
    /// [`DURATION_TOLERANCE`] of a whole number of seconds counts as that number, so that
    /// the step count does not depend on how a clock rounded it.
    pub fn sample_target<R: Rng + ?Sized>(
        &self,
        robot: u32,
        mut target: u32,
        duration: f64,
        rng: &mut R,
    ) -> u32 {
        if duration <= DURATION_TOLERANCE {
            return target;
        }
        let steps = (duration - DURATION_TOLERANCE).ceil().max(1.0);
        let dt = duration / steps;
        for _ in 0..steps as usize {
            let open = self.cells.open_moves(target);
            if rng.random::<f64>() < MODEL_NOISE {
                let n = self.cells.open_moves(target).count();
                let pick = rng.random_range(0..=n);
                target = open.map(|m| m.1).nth(pick).unwrap_or(target);
                continue;
            }
            let (chosen, speed) = self.policy(robot, target);
            let pick = match chosen {
                Some(k) => Some(k),
                None => {
                    let n = self.cells.open_moves(target).count();
                    let i = rng.random_range(0..n.max(1));
                    open.map(|m| m.0).nth(i)
                }
            };
            let u = rng.random::<f64>();
            if let Some(k) = pick
                && u < self.move_probability(k, speed, dt)
                && let Some(next) = self.cells.neighbour(target, k)
            {
                target = next;
            }
        }
        target
    }

    /// `P(reading | robot, target)`.
    pub fn reading_likelihood(&self, robot: u32, target: u32, reading: &Reading) -> f64 {
        let random = FALSE_READING / SEEN_READINGS;
        if !self.cells.visible(robot, target) {
            return match reading {
                Reading::Unseen => 1.0 - FALSE_READING,
                Reading::Seen { .. } => random,
            };
        }
        let Reading::Seen { sector, band } = reading else {
            return MISS;
        };
        let Reading::Seen {
            sector: s0,
            band: b0,
        } = self.true_reading(robot, target)
        else {
            return random;
        };
        let ds = (i16::from(*sector) - i16::from(s0)).rem_euclid(i16::from(SECTORS));
        let ps = match ds {
            0 => 1.0 - 2.0 * SECTOR_SPREAD,
            1 => SECTOR_SPREAD,
            d if d == i16::from(SECTORS) - 1 => SECTOR_SPREAD,
            _ => 0.0,
        };
        let pb = band_probability(*band, b0);
        (1.0 - MISS - FALSE_READING) * ps * pb + random
    }

    /// The reading of the target's cell centre from the robot's.
    fn true_reading(&self, robot: u32, target: u32) -> Reading {
        self.cells.reading(robot, target)
    }

    /// Samples a reading.
    pub fn sample_reading<R: Rng + ?Sized>(&self, robot: u32, target: u32, rng: &mut R) -> Reading {
        let u = rng.random::<f64>();
        let random = |rng: &mut R| Reading::Seen {
            sector: rng.random_range(0..SECTORS),
            band: rng.random_range(0..=BANDS.len() as u8),
        };
        if !self.cells.visible(robot, target) {
            return if u < FALSE_READING {
                random(rng)
            } else {
                Reading::Unseen
            };
        }
        if u < MISS {
            return Reading::Unseen;
        }
        if u < MISS + FALSE_READING {
            return random(rng);
        }
        let Reading::Seen { sector, band } = self.true_reading(robot, target) else {
            return Reading::Unseen;
        };
        let v = rng.random::<f64>();
        let sector = if v < SECTOR_SPREAD {
            (sector + 1) % SECTORS
        } else if v < 2.0 * SECTOR_SPREAD {
            (sector + SECTORS - 1) % SECTORS
        } else {
            sector
        };
        let w = rng.random::<f64>();
        let mut acc = 0.0;
        let band = (0..=BANDS.len() as u8)
            .find(|&b| {
                acc += band_probability(b, band);
                w < acc
            })
            .unwrap_or(band);
        Reading::Seen { sector, band }
    }

    /// An upper bound of a state's value: the robot and the target close in by at most two
    /// moves per step (one each), and a step lasts at least a second, so the chase lasts at
    /// least `ceil((d - 1) / 2)` steps for `d` moves between them.
    pub fn upper_value(&self, state: &ChaseState) -> f64 {
        if state.caught {
            return 0.0;
        }
        let d = f64::from(self.cells.distance(state.robot, state.target));
        let steps = ((d - 1.0) / 2.0).ceil().max(0.0);
        -(1.0 - DISCOUNT.powf(steps)) / (1.0 - DISCOUNT) * self.duration(0)
    }
}

/// Probability of band `band` when the target's true band is `truth`: [`BAND_SPREAD`] for
/// each band beside it, the rest on it.
fn band_probability(band: u8, truth: u8) -> f64 {
    let last = BANDS.len() as u8;
    let neighbours = f64::from(u8::from(truth > 0) + u8::from(truth < last));
    match band.abs_diff(truth) {
        0 => 1.0 - neighbours * BAND_SPREAD,
        1 => BAND_SPREAD,
        _ => 0.0,
    }
}

impl GenerativeModel for ChaseModel {
    type State = ChaseState;
    type Action = usize;
    type Observation = Reading;

    fn discount(&self) -> f64 {
        DISCOUNT
    }

    fn actions(&self) -> Vec<usize> {
        (0..MOVES.len()).collect()
    }

    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> ChaseState {
        ChaseState {
            robot: 0,
            target: rng.random_range(0..self.cells.len() as u32),
            caught: false,
        }
    }

    fn step<R: Rng + ?Sized>(
        &self,
        state: &ChaseState,
        action: &usize,
        rng: &mut R,
    ) -> Step<ChaseState, Reading> {
        if state.caught {
            return Step {
                next: *state,
                observation: Reading::Unseen,
                reward: 0.0,
            };
        }
        let duration = self.duration(*action);
        let robot = self
            .cells
            .neighbour(state.robot, *action)
            .unwrap_or(state.robot);
        let target = self.sample_target(state.robot, state.target, duration, rng);
        let caught = self.is_caught(robot, target) || self.is_caught(robot, state.target);
        Step {
            next: ChaseState {
                robot,
                target,
                caught,
            },
            observation: self.sample_reading(robot, target, rng),
            reward: -duration,
        }
    }

    fn is_terminal(&self, state: &ChaseState) -> bool {
        state.caught
    }
}

/// The default policy and upper bound of the chase: the greedy rule that goes for the
/// nearest cell a particle's target holds (so a spread belief is swept from near to far,
/// and a concentrated one is chased), valued where a rollout is cut by the distance left
/// to the target, and [`ChaseModel::upper_value`].
#[derive(Debug, Default)]
pub struct ChaseBounds;

impl DefaultPolicy<ChaseModel> for ChaseBounds {
    fn action(&self, model: &ChaseModel, particles: &[Particle<ChaseState>]) -> usize {
        let cells = model.cells();
        let robot = particles.first().map_or(0, |p| p.state.robot);
        let goal = nearest_cell(particles.iter().map(|p| p.state.target as usize), |c| {
            u32::from(cells.distance(robot, c as u32))
        });
        goal.and_then(|g| {
            step_towards(
                cells.open_moves(robot).map(|(k, c)| (k, c as usize)),
                g,
                |a, b| u32::from(cells.distance(a as u32, b as u32)),
            )
        })
        .unwrap_or(0)
    }

    /// The value of a chase that ends after [`TAIL_STEPS_PER_MOVE`] steps of a diagonal
    /// move's duration per move between the robot and the target: an estimate, not a
    /// bound, that credits a rollout for ending nearer to its scenario's target (a constant
    /// tail, the chase that never ends, left the search blind to everything beyond its
    /// horizon; `docs/results.md`, issue 30).
    fn tail_value(&self, model: &ChaseModel, state: &ChaseState) -> f64 {
        if state.caught {
            return 0.0;
        }
        let moves = f64::from(model.cells().distance(state.robot, state.target));
        let steps = moves * TAIL_STEPS_PER_MOVE;
        -(1.0 - DISCOUNT.powf(steps)) / (1.0 - DISCOUNT) * model.duration(1)
    }
}

impl UpperBound<ChaseModel> for ChaseBounds {
    fn value(&self, model: &ChaseModel, state: &ChaseState) -> f64 {
        model.upper_value(state)
    }
}

/// The belief's transition between two observations: the robot went from one cell to
/// another in a given time; the target moved by the model meanwhile. Its observation is the
/// reading, `None` for a dropped scan (which weighs every particle alike).
struct Transit<'a> {
    model: &'a ChaseModel,
    robot: u32,
    duration: f64,
}

impl GenerativeModel for Transit<'_> {
    type State = ChaseState;
    type Action = ();
    type Observation = Option<Reading>;

    fn discount(&self) -> f64 {
        DISCOUNT
    }

    fn actions(&self) -> Vec<()> {
        vec![()]
    }

    fn sample_initial<R: Rng + ?Sized>(&self, rng: &mut R) -> ChaseState {
        ChaseState {
            robot: self.robot,
            ..self.model.sample_initial(rng)
        }
    }

    fn step<R: Rng + ?Sized>(
        &self,
        state: &ChaseState,
        _: &(),
        rng: &mut R,
    ) -> Step<ChaseState, Option<Reading>> {
        let target = self
            .model
            .sample_target(state.robot, state.target, self.duration, rng);
        Step {
            next: ChaseState {
                robot: self.robot,
                target,
                caught: false,
            },
            observation: Some(self.model.sample_reading(self.robot, target, rng)),
            reward: 0.0,
        }
    }
}

impl ObservationLikelihood for Transit<'_> {
    fn observation_likelihood(
        &self,
        _: &(),
        next: &ChaseState,
        observation: &Option<Reading>,
    ) -> f64 {
        observation.map_or(1.0, |r| {
            self.model.reading_likelihood(next.robot, next.target, &r)
        })
    }
}

/// The particle belief over the target's cell, with the robot's cell and the time of the
/// last observation.
#[derive(Debug, Clone)]
pub struct Belief {
    particles: ParticleBelief<ChaseState>,
    time: Option<f64>,
    rng: ChaCha8Rng,
    config: FilterConfig,
}

impl Belief {
    /// The belief before the first observation: the target on any cell alike. Its random
    /// numbers come from the episode's `seed`.
    pub fn new(model: &ChaseModel, seed: u64) -> Belief {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(BELIEF_STREAM);
        let particles = ParticleBelief::initial(model, PARTICLES, &mut rng);
        Belief {
            particles,
            time: None,
            rng,
            config: FilterConfig {
                num_particles: PARTICLES,
                ..FilterConfig::default()
            },
        }
    }

    /// The particles (all on the robot's cell of the last observation).
    pub fn particles(&self) -> &ParticleBelief<ChaseState> {
        &self.particles
    }

    /// The belief after `observation` at `time`: the target moved meanwhile as the model
    /// says, the robot is on the observation's cell, and the reading weighs the particles (a
    /// dropped scan weighs none). Fails only if no particle explains the reading, which the
    /// filter's fresh draws from the whole map make all but impossible.
    pub fn update(
        &mut self,
        model: &ChaseModel,
        observation: &Observation,
        time: f64,
    ) -> Result<(), DepletionError> {
        let duration = self.time.map_or(0.0, |t| (time - t).max(0.0));
        self.time = Some(time);
        let transit = Transit {
            model,
            robot: observation.robot,
            duration,
        };
        self.particles = self.particles.update(
            &transit,
            &(),
            &observation.reading,
            &self.config,
            &mut self.rng,
        )?;
        Ok(())
    }

    /// How many distinct cells the particles occupy (a measure of the belief's spread).
    pub fn support(&self) -> usize {
        let mut cells: Vec<u32> = self
            .particles
            .particles()
            .iter()
            .map(|p| p.target)
            .collect();
        cells.sort_unstable();
        cells.dedup();
        cells.len()
    }

    /// The cell holding the most particles (the greedy chase's goal).
    pub fn most_likely(&self, cells: &CellMap) -> Option<u32> {
        most_likely_target(cells, &self.particles)
    }
}

/// The greedy chase's move from `particles` (a belief's, all on the robot's cell): towards
/// the cell that holds the most of them (`planning::skills::chase`); `None` without
/// particles or moves.
pub fn greedy_move(cells: &CellMap, particles: &ParticleBelief<ChaseState>) -> Option<usize> {
    let robot = particles.particles().first()?.robot;
    let goal = most_likely_target(cells, particles)?;
    step_towards(
        cells.open_moves(robot).map(|(k, c)| (k, c as usize)),
        goal as usize,
        |a, b| u32::from(cells.distance(a as u32, b as u32)),
    )
}

/// The cell holding the most of `particles`' targets, ties to the lowest.
fn most_likely_target(cells: &CellMap, particles: &ParticleBelief<ChaseState>) -> Option<u32> {
    let mut counts = Vec::new();
    most_likely_cell(
        particles.particles().iter().map(|p| p.target as usize),
        cells.len(),
        &mut counts,
    )
    .map(|c| c as u32)
}

/// DESPOT on the chase model with a fixed number of trials (deterministic per seed),
/// regularized at the root towards the greedy chase: the tree's best move is taken only
/// when its lower bound beats the greedy chase's move's by more than [`GREEDY_MARGIN`],
/// else the greedy chase's move (AR-DESPOT's regularization, Ye et al. 2017, applied to the
/// root's choice with the greedy chase as the policy it falls back on; `docs/results.md`,
/// issue 30).
#[derive(Debug)]
pub struct ChasePlanner {
    despot: Despot<ChaseModel, ChaseBounds, ChaseBounds>,
}

impl ChasePlanner {
    /// The planner for `model`, seeded by the episode's `seed`, with `trials` per plan.
    pub fn new(model: &ChaseModel, seed: u64, trials: usize) -> ChasePlanner {
        let config = DespotConfig {
            scenarios: SCENARIOS,
            max_depth: DEPTH,
            budget: SearchBudget::Trials(trials),
            seed,
            rollout_depth: ROLLOUT_DEPTH,
            rollout_particles: ROLLOUT_PARTICLES,
            ..DespotConfig::default()
        };
        ChasePlanner {
            despot: Despot::new(model, config, ChaseBounds, ChaseBounds),
        }
    }

    /// The move (`0..8`, counter-clockwise from east) to take from `belief` (the particles
    /// of a [`Belief`]).
    pub fn plan(&mut self, model: &ChaseModel, belief: &ParticleBelief<ChaseState>) -> usize {
        let outcome = self.despot.plan(model, belief);
        let lower = |k: usize| outcome.action_bounds[k].0;
        match greedy_move(model.cells(), belief) {
            Some(g) if lower(outcome.action_index) <= lower(g) + GREEDY_MARGIN => g,
            _ => outcome.action,
        }
    }
}

/// What one scan says: the robot's cell, the reading (`None` when the scan was dropped) and
/// whether the target is within the catch distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// The robot's cell (from its pose estimate).
    pub robot: u32,
    /// The reading, `None` when no beam returned anything usable.
    pub reading: Option<Reading>,
    /// Whether a target-like candidate's centre is within the catch distance (less
    /// [`CAUGHT_MARGIN`]).
    pub caught: bool,
}

/// The tracking skill reduced to the chase's observation.
#[derive(Debug, Clone)]
pub struct Sensing {
    tracker: Tracker,
    cells: Rc<CellMap>,
    catch_distance: f64,
}

impl Sensing {
    /// Sensing on `map` for a robot with the exported parameters.
    pub fn new(map: &KnownMap, cells: Rc<CellMap>, params: &ModelParams) -> Sensing {
        let walls = segments(&map.walls);
        let noise = SensorNoise {
            range_sigma: params.laser.noise_sigma,
            position_sigma: params.localization.position_sigma,
            heading_sigma: params.localization.heading_sigma,
        };
        Sensing {
            tracker: Tracker::new(
                WallMap::new(&walls, map.wall_thickness),
                TrackerParams::from_noise(&noise),
            ),
            cells,
            catch_distance: params.target.catch_distance,
        }
    }

    /// The observation of `scan` taken at `pose` (the pose estimate), or `None` when the
    /// pose lies on no cell.
    pub fn observe(&mut self, scan: &LaserScan, pose: &Isometry2<f64>) -> Option<Observation> {
        let here = Point2::from(pose.translation.vector);
        let robot = self.cells.cell_of(&here)?;
        if !scan.ranges.iter().any(|r| r.is_finite()) {
            return Some(Observation {
                robot,
                reading: None,
                caught: false,
            });
        }
        let heading = pose.rotation.angle();
        let nearest = self
            .tracker
            .update(scan, pose)
            .iter()
            .filter(|c| c.width <= MAX_TARGET_WIDTH)
            .min_by(|a, b| a.range.total_cmp(&b.range))
            .copied();
        let (reading, caught) = match nearest {
            None => (Reading::Unseen, false),
            Some(c) => {
                let centre = c.range + TARGET_DEPTH;
                let a = c.bearing + heading;
                let target = here + Vector2::new(a.cos(), a.sin()) * centre;
                let reading = Reading::of(target - self.cells.centre(robot));
                (reading, centre <= self.catch_distance - CAUGHT_MARGIN)
            }
        };
        Some(Observation {
            robot,
            reading: Some(reading),
            caught,
        })
    }
}

/// The decision of the move `direction` planned on `observation` (its cell and reading).
pub fn move_chosen(direction: usize, observation: &Observation) -> Decision {
    Decision::Move {
        args: serde_json::json!({
            "direction": direction,
            "from": observation.robot,
            "reading": format!("{:?}", observation.reading),
        }),
    }
}

/// The path the robot follows for move `k` from `cell`: from the cell's centre to the next
/// cell's and on to the one after it in the same direction when that move is open, so that
/// the robot is still under way when it enters the next cell and replans. The robot pursues
/// it from wherever it is in the cell, and keeps near the segments between centres, whose
/// clearance the cell map checked. A closed move leads to the cell's own centre.
pub fn move_path(cells: &CellMap, cell: u32, k: usize) -> Vec<Point2<f64>> {
    let mut path = vec![cells.centre(cell)];
    if let Some(next) = cells.neighbour(cell, k) {
        path.push(cells.centre(next));
        if let Some(after) = cells.neighbour(next, k) {
            path.push(cells.centre(after));
        }
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_map_asked_for_again_is_a_copy_of_one_built_anew() {
        let world = sim::World::builtin("t4").expect("world t4");
        let map = world.known_map(|_| false);
        let first = CellMap::new(&map, 0.2, 8.0);
        let again = CellMap::new(&map, 0.2, 8.0);
        assert_eq!(again, CellMap::build(&map, 0.2, 8.0));
        assert_eq!(again, first);
        let wider = CellMap::new(&map, 0.3, 8.0);
        assert!(wider.len() < first.len());
        assert_eq!(wider, CellMap::build(&map, 0.3, 8.0));
    }
}
