//! A seeded search wander that covers the floor: the known free space is divided into
//! coarse cells, the cells the camera has looked at (their centre within a sight range,
//! inside its field of view, not behind a known wall) are marked seen, and the wander's goals are drawn at
//! random among the cells not yet seen: of a few random draws, the one nearest along the
//! grid (so the robot sweeps a room before crossing the floor, in a different order for
//! every seed). A goal is given up when it has been seen, reached, or pursued too long;
//! once everything has been seen the marks are cleared and the search starts over.
//!
//! The wander chooses goals only; the robot drives to them through doors with a path
//! planner and follower (for example [`super::goal_seeking::GoalSeeker`]).
//!
//! ```
//! use nalgebra::{Isometry2, Point2, Vector2};
//! use planning::skills::coverage::{Coverage, CoverageParams};
//! use planning::solvers::grid::OccupancyGrid;
//! use planning::solvers::raycast::WallMap;
//!
//! let floor = OccupancyGrid::free(Point2::origin(), Point2::new(10.0, 10.0), 0.1).unwrap();
//! let mut coverage = Coverage::new(&floor, WallMap::new(&[], 0.1), CoverageParams::default(), 7).unwrap();
//! let pose = Isometry2::new(Vector2::new(1.0, 1.0), 0.0);
//! coverage.observe(&pose);
//! let goal = coverage.goal(&floor, &pose, 0.0).unwrap();
//! assert!(coverage.seen_fraction() > 0.0 && coverage.seen_fraction() < 1.0);
//! assert!(floor.cell_of(&goal).is_some_and(|c| floor.is_free(c)));
//! ```

use nalgebra::{Isometry2, Point2, Vector2};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::angles::{heading, wrap_angle};
use crate::solvers::distances::{distances_to, reachable};
use crate::solvers::grid::{Cell, GridError, OccupancyGrid};
use crate::solvers::path_planner::snap_to_free;
use crate::solvers::raycast::WallMap;

/// Tuning of the search wander.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoverageParams {
    /// Side of a coverage cell, m.
    pub cell_size: f64,
    /// The camera counts a cell as seen up to this distance, m (where it recognizes the
    /// target reliably, not its full range).
    pub sight_range: f64,
    /// The camera's horizontal field of view, rad.
    pub field_of_view: f64,
    /// Random unseen cells drawn per new goal; the nearest along the grid is taken.
    pub candidates: usize,
    /// A goal counts as reached this close, m.
    pub arrive_distance: f64,
    /// A goal pursued this long is given up, s.
    pub goal_timeout: f64,
    /// Rings of planning-grid cells the robot's position is snapped over.
    pub snap_rings: usize,
}

impl Default for CoverageParams {
    /// 0.5 m cells seen up to 3.5 m across a 90-degree view; 6 draws per goal,
    /// reached at 0.5 m, given up after 60 s; 6 snap rings.
    fn default() -> Self {
        Self {
            cell_size: 0.5,
            sight_range: 3.5,
            field_of_view: std::f64::consts::FRAC_PI_2,
            candidates: 6,
            arrive_distance: 0.5,
            goal_timeout: 60.0,
            snap_rings: 6,
        }
    }
}

/// The search wander's memory and random stream; see the module docs.
#[derive(Debug, Clone)]
pub struct Coverage {
    params: CoverageParams,
    walls: WallMap,
    cells: OccupancyGrid,
    /// Coverage cells whose centre is free on the planning grid (the ones to search).
    open: Vec<bool>,
    seen: Vec<bool>,
    rng: ChaCha8Rng,
    goal: Option<(Point2<f64>, f64)>,
}

impl Coverage {
    /// A wander over the free cells of `planning` (the known map inflated for the robot),
    /// seeing through `walls`, drawing from `seed`.
    pub fn new(
        planning: &OccupancyGrid,
        walls: WallMap,
        params: CoverageParams,
        seed: u64,
    ) -> Result<Self, GridError> {
        let min = planning.origin();
        let r = planning.resolution();
        let max = min + Vector2::new(planning.width() as f64 * r, planning.height() as f64 * r);
        let cells = OccupancyGrid::free(min, max, params.cell_size)?;
        let open: Vec<bool> = (0..cells.len())
            .map(|i| {
                let centre = cells.center_of(cells.cell_at(i));
                planning
                    .cell_of(&centre)
                    .is_some_and(|c| planning.is_free(c))
            })
            .collect();
        Ok(Self {
            params,
            walls,
            seen: vec![false; cells.len()],
            cells,
            open,
            rng: ChaCha8Rng::seed_from_u64(seed),
            goal: None,
        })
    }

    /// Marks what the camera sees from `pose` (world frame): every cell whose centre lies
    /// within the sight range, inside the field of view, with no known wall before it.
    pub fn observe(&mut self, pose: &Isometry2<f64>) {
        let origin = Point2::from(pose.translation.vector);
        let p = self.params;
        let yaw = heading(pose);
        let span = |centre: f64, start: f64, count: usize| {
            let index = |v: f64| ((v - start) / p.cell_size).floor().max(0.0) as usize;
            let last = count.saturating_sub(1);
            (
                index(centre - p.sight_range).min(last),
                index(centre + p.sight_range).min(last),
            )
        };
        let corner = self.cells.origin();
        let (x0, x1) = span(origin.x, corner.x, self.cells.width());
        let (y0, y1) = span(origin.y, corner.y, self.cells.height());
        for y in y0..=y1 {
            for x in x0..=x1 {
                let cell = Cell::new(x, y);
                let to = self.cells.center_of(cell) - origin;
                let distance = to.norm();
                let angle = to.y.atan2(to.x);
                let visible = distance <= p.sight_range
                    && (distance < p.cell_size / 2.0
                        || wrap_angle(angle - yaw).abs() <= p.field_of_view / 2.0)
                    && self.walls.cast(&origin, angle, distance).is_none();
                if visible {
                    let index = self.cells.index(cell);
                    self.seen[index] = true;
                }
            }
        }
    }

    /// The share of the searchable cells seen so far.
    pub fn seen_fraction(&self) -> f64 {
        let open = self.open.iter().filter(|&&o| o).count();
        let seen = self
            .open
            .iter()
            .zip(&self.seen)
            .filter(|&(&o, &s)| o && s)
            .count();
        if open == 0 {
            1.0
        } else {
            seen as f64 / open as f64
        }
    }

    /// Gives the current goal up (for example when no path leads there): its cell counts as
    /// seen, and the next call of [`Coverage::goal`] draws another.
    pub fn abandon_goal(&mut self) {
        if let Some((goal, _)) = self.goal.take() {
            self.mark(&goal);
        }
    }

    /// The goal to drive to from `pose` at time `now` (s): the current one while it is
    /// unseen, not reached and not pursued for too long, else a new draw; `None` when no
    /// searchable cell can be reached on `planning`.
    pub fn goal(
        &mut self,
        planning: &OccupancyGrid,
        pose: &Isometry2<f64>,
        now: f64,
    ) -> Option<Point2<f64>> {
        let here = Point2::from(pose.translation.vector);
        if let Some((goal, since)) = self.goal {
            let seen = self
                .cells
                .cell_of(&goal)
                .is_some_and(|c| self.seen[self.cells.index(c)]);
            let reached = nalgebra::distance(&goal, &here) <= self.params.arrive_distance;
            if !seen && !reached && now - since < self.params.goal_timeout {
                return Some(goal);
            }
            self.abandon_goal();
        }
        let start = snap_to_free(planning, &here, self.params.snap_rings)?;
        // The cells of `planning` that a grid path from `start` reaches: those whose
        // distance along the grid is finite.
        let reached = reachable(planning, start);
        let planning_cell =
            |c: &Coverage, i: usize| planning.cell_of(&c.cells.center_of(c.cells.cell_at(i)));
        let reachable = |c: &Coverage, i: usize| {
            planning_cell(c, i).is_some_and(|p| reached[planning.index(p)])
        };
        let mut unseen: Vec<usize> = self.unseen(&reachable);
        if unseen.is_empty() {
            self.seen.fill(false);
            unseen = self.unseen(&reachable);
        }
        if unseen.is_empty() {
            return None;
        }
        let draws: Vec<usize> = (0..self.params.candidates.max(1))
            .map(|_| unseen[self.rng.random_range(0..unseen.len())])
            .collect();
        // Every draw is reachable, so each has its cell of `planning`.
        let targets: Vec<Cell> = draws
            .iter()
            .map(|&i| planning_cell(self, i))
            .collect::<Option<_>>()?;
        let distances = distances_to(planning, start, &targets);
        let best = draws
            .into_iter()
            .zip(distances)
            .min_by(|a, b| a.1.total_cmp(&b.1))?
            .0;
        let goal = self.cells.center_of(self.cells.cell_at(best));
        self.goal = Some((goal, now));
        Some(goal)
    }

    /// The searchable, unseen cells that `reachable` holds.
    fn unseen(&self, reachable: &impl Fn(&Coverage, usize) -> bool) -> Vec<usize> {
        (0..self.cells.len())
            .filter(|&i| self.open[i] && !self.seen[i] && reachable(self, i))
            .collect()
    }

    fn mark(&mut self, p: &Point2<f64>) {
        if let Some(cell) = self.cells.cell_of(p) {
            let index = self.cells.index(cell);
            self.seen[index] = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;

    /// Two 5 m x 5 m rooms side by side, joined by a 1.2 m door in the wall at x = 5.
    fn floor() -> (OccupancyGrid, WallMap) {
        let walls = [
            Segment::new(Point2::new(0.0, 0.0), Point2::new(10.0, 0.0)),
            Segment::new(Point2::new(10.0, 0.0), Point2::new(10.0, 5.0)),
            Segment::new(Point2::new(10.0, 5.0), Point2::new(0.0, 5.0)),
            Segment::new(Point2::new(0.0, 5.0), Point2::new(0.0, 0.0)),
            Segment::new(Point2::new(5.0, 0.0), Point2::new(5.0, 1.9)),
            Segment::new(Point2::new(5.0, 3.1), Point2::new(5.0, 5.0)),
        ];
        let grid = OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(10.0, 5.0),
            0.05,
            &walls,
            &[],
            0.35,
        )
        .unwrap();
        (grid, WallMap::new(&walls, 0.1))
    }

    /// Moves the robot to each goal in turn in four hops, looking ahead from each, and
    /// returns the goals and the largest share seen (the marks are cleared once all is
    /// seen).
    fn sweep(seed: u64, goals: usize) -> (Vec<Point2<f64>>, f64) {
        let (grid, walls) = floor();
        let mut c = Coverage::new(&grid, walls, CoverageParams::default(), seed).unwrap();
        let mut pose = Isometry2::new(Vector2::new(1.0, 1.0), 0.0);
        let mut drawn = Vec::new();
        let mut most: f64 = 0.0;
        for k in 0..goals {
            c.observe(&pose);
            let goal = c.goal(&grid, &pose, k as f64).unwrap();
            assert!(grid.cell_of(&goal).is_some_and(|cell| grid.is_free(cell)));
            let here = Point2::from(pose.translation.vector);
            let d = goal - here;
            for hop in 1..=4 {
                pose = Isometry2::new(here.coords + d * (hop as f64 / 4.0), d.y.atan2(d.x));
                c.observe(&pose);
                most = most.max(c.seen_fraction());
            }
            drawn.push(goal);
        }
        (drawn, most)
    }

    #[test]
    fn goals_cover_both_rooms_in_a_seeded_order() {
        let (goals, seen) = sweep(1, 25);
        assert_eq!(goals, sweep(1, 25).0);
        assert_ne!(goals, sweep(2, 25).0);
        assert!(goals.iter().any(|g| g.x > 5.0) && goals.iter().any(|g| g.x < 5.0));
        assert!(seen > 0.95, "saw {seen}");
        // The first goals stay in the start room: the nearest of the draws wins.
        assert!(goals[..3].iter().all(|g| g.x < 5.0), "{goals:?}");
    }

    #[test]
    fn walls_hide_what_is_behind_them_and_goals_are_kept_until_done() {
        let (grid, walls) = floor();
        let mut c = Coverage::new(&grid, walls, CoverageParams::default(), 3).unwrap();
        // Looking at the dividing wall from 1.5 m: nothing behind it is seen.
        let pose = Isometry2::new(Vector2::new(3.5, 0.8), 0.0);
        c.observe(&pose);
        let behind = c.cells.cell_of(&Point2::new(6.0, 0.8)).unwrap();
        assert!(!c.seen[c.cells.index(behind)]);
        let front = c.cells.cell_of(&Point2::new(4.5, 0.8)).unwrap();
        assert!(c.seen[c.cells.index(front)]);
        // The goal stays while unseen, unreached and young; it is replaced on timeout or
        // when abandoned.
        let goal = c.goal(&grid, &pose, 0.0).unwrap();
        assert_eq!(c.goal(&grid, &pose, 30.0), Some(goal));
        assert_ne!(c.goal(&grid, &pose, 61.0), Some(goal));
        let next = c.goal(&grid, &pose, 61.0).unwrap();
        c.abandon_goal();
        assert_ne!(c.goal(&grid, &pose, 62.0), Some(next));
    }
}
