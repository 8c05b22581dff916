//! Going to a goal that may change: plan a grid path from the robot to the goal and follow
//! it by pure pursuit, planning again when the goal moves by more than a distance (a goal
//! estimate being refined, a new goal chosen) or after [`GoalSeeker::reset`] (the robot
//! was driven elsewhere meanwhile, for example by an avoidance manoeuvre).
//!
//! ```
//! use nalgebra::{Isometry2, Point2, Vector2};
//! use planning::skills::goal_seeking::{GoalSeeker, SeekParams, SeekStatus};
//! use planning::solvers::grid::OccupancyGrid;
//!
//! let grid = OccupancyGrid::free(Point2::origin(), Point2::new(5.0, 5.0), 0.1).unwrap();
//! let mut seeker = GoalSeeker::new(SeekParams::default());
//! let pose = Isometry2::new(Vector2::new(1.0, 1.0), 0.0);
//! let status = seeker.step(&grid, &pose, Point2::new(4.0, 1.0));
//! assert!(matches!(status, SeekStatus::Driving(c) if c.linear > 0.0));
//! ```

use nalgebra::{Isometry2, Point2};

use super::command::VelocityCommand;
use super::path_following::{FollowStatus, PathFollower, PursuitParams};
use crate::solvers::grid::OccupancyGrid;
use crate::solvers::path_planner::plan_path;

/// Tuning of the goal seeker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeekParams {
    /// The path follower's parameters (its goal tolerance says when the goal is reached).
    pub pursuit: PursuitParams,
    /// How many rings of cells the robot's or the goal's position is snapped over to a free
    /// cell of the grid.
    pub snap_rings: usize,
    /// A goal that moved farther than this from the one the path was planned to (m) is
    /// planned for again.
    pub replan_distance: f64,
}

impl Default for SeekParams {
    /// The default pursuit, 6 snap rings, replanning when the goal moves 0.25 m.
    fn default() -> Self {
        Self {
            pursuit: PursuitParams::default(),
            snap_rings: 6,
            replan_distance: 0.25,
        }
    }
}

/// What the seeker asks for in one control step.
#[derive(Debug, Clone, PartialEq)]
pub enum SeekStatus {
    /// Drive with this command.
    Driving(VelocityCommand),
    /// The goal is within the pursuit's goal tolerance: stop.
    Arrived,
    /// No path leads to the goal, with the planner's reason.
    Unreachable(String),
}

/// Plans and follows paths to a possibly changing goal; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalSeeker {
    params: SeekParams,
    plan: Option<(Point2<f64>, PathFollower)>,
}

impl GoalSeeker {
    /// A seeker with no path yet.
    pub fn new(params: SeekParams) -> Self {
        Self { params, plan: None }
    }

    /// The goal the current path leads to, if there is one.
    pub fn planned_goal(&self) -> Option<Point2<f64>> {
        self.plan.as_ref().map(|(goal, _)| *goal)
    }

    /// Forgets the current path: the next step plans from wherever the robot is then.
    pub fn reset(&mut self) {
        self.plan = None;
    }

    /// One control step for a robot at `pose` (world frame) going to `goal` on `grid` (the
    /// known map inflated for the robot).
    pub fn step(
        &mut self,
        grid: &OccupancyGrid,
        pose: &Isometry2<f64>,
        goal: Point2<f64>,
    ) -> SeekStatus {
        let stale = self.plan.as_ref().is_none_or(|(planned, _)| {
            nalgebra::distance(planned, &goal) > self.params.replan_distance
        });
        if stale {
            let here = Point2::from(pose.translation.vector);
            let follower = plan_path(grid, here, goal, self.params.snap_rings)
                .map_err(|e| e.to_string())
                .and_then(|path| {
                    PathFollower::new(path, self.params.pursuit).map_err(|e| e.to_string())
                });
            match follower {
                Ok(follower) => self.plan = Some((goal, follower)),
                Err(reason) => {
                    self.plan = None;
                    return SeekStatus::Unreachable(reason);
                }
            }
        }
        let (_, follower) = self.plan.as_mut().expect("a plan was just made");
        match follower.step(pose) {
            FollowStatus::Driving(cmd) => SeekStatus::Driving(cmd),
            FollowStatus::Arrived => SeekStatus::Arrived,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;
    use nalgebra::Vector2;

    /// The walls of a 10 m x 6 m floor split at x = 5, with a 1.2 m door at y = 2.4 .. 3.6.
    fn walls() -> [Segment; 2] {
        [
            Segment::new(Point2::new(5.0, 0.0), Point2::new(5.0, 2.4)),
            Segment::new(Point2::new(5.0, 3.6), Point2::new(5.0, 6.0)),
        ]
    }

    /// The floor inflated by 0.35 m (a 0.2 m robot, a 0.05 m half wall, a 0.1 m margin).
    fn grid() -> OccupancyGrid {
        OccupancyGrid::from_geometry(
            Point2::origin(),
            Point2::new(10.0, 6.0),
            0.05,
            &walls(),
            &[],
            0.35,
        )
        .unwrap()
    }

    /// Drives a unicycle at 10 Hz from `pose` toward `goal(step)` until arrival; returns the
    /// pose, the steps taken and the plans made.
    fn drive(
        seeker: &mut GoalSeeker,
        grid: &OccupancyGrid,
        mut pose: Isometry2<f64>,
        goal: impl Fn(usize) -> Point2<f64>,
    ) -> (Isometry2<f64>, usize, usize) {
        let mut plans = 0;
        for k in 0..1000 {
            let before = seeker.planned_goal();
            let status = seeker.step(grid, &pose, goal(k));
            if seeker.planned_goal() != before {
                plans += 1;
            }
            match status {
                SeekStatus::Driving(c) => {
                    let yaw = pose.rotation.angle() + c.angular * 0.1;
                    let p = pose.translation.vector
                        + Vector2::new(yaw.cos(), yaw.sin()) * c.linear * 0.1;
                    pose = Isometry2::new(p, yaw);
                    let here = Point2::from(pose.translation.vector);
                    let clearance = walls()
                        .iter()
                        .map(|w| w.distance_to(&here))
                        .fold(f64::INFINITY, f64::min);
                    assert!(clearance > 0.25, "touched a wall at {here}");
                }
                SeekStatus::Arrived => return (pose, k, plans),
                SeekStatus::Unreachable(reason) => panic!("{reason}"),
            }
        }
        panic!("did not arrive")
    }

    #[test]
    fn goes_through_the_door_and_replans_only_when_the_goal_moves() {
        let grid = grid();
        let mut seeker = GoalSeeker::new(SeekParams::default());
        let start = Isometry2::new(Vector2::new(1.0, 1.0), 0.0);
        // A goal estimate that creeps 5 cm per step for 20 steps, then stays.
        let goal = |k: usize| Point2::new(8.0, 1.0 + 0.05 * k.min(20) as f64);
        let (pose, _, plans) = drive(&mut seeker, &grid, start, goal);
        assert!(nalgebra::distance(&Point2::from(pose.translation.vector), &goal(1000)) <= 0.15);
        assert!((2..=5).contains(&plans), "{plans} plans");
    }

    #[test]
    fn reset_plans_from_the_new_pose_and_walls_make_goals_unreachable() {
        let grid = grid();
        let mut seeker = GoalSeeker::new(SeekParams::default());
        let goal = Point2::new(8.0, 5.0);
        let first = seeker.step(&grid, &Isometry2::new(Vector2::new(1.0, 1.0), 0.0), goal);
        assert!(matches!(first, SeekStatus::Driving(_)));
        let planned = seeker.planned_goal();
        // Moved elsewhere (facing away from the door): after a reset the plan starts there.
        seeker.reset();
        assert_eq!(seeker.planned_goal(), None);
        let (_, steps, _) = drive(
            &mut seeker,
            &grid,
            Isometry2::new(Vector2::new(2.0, 5.0), 3.0),
            |_| goal,
        );
        assert!(steps > 50);
        assert_eq!(planned, Some(goal));
        // A goal inside a wall's inflation beyond the snap radius has no path.
        let blocked = seeker.step(
            &grid,
            &Isometry2::new(Vector2::new(1.0, 1.0), 0.0),
            Point2::new(5.0, 1.0),
        );
        assert!(matches!(blocked, SeekStatus::Unreachable(_)), "{blocked:?}");
        assert_eq!(seeker.planned_goal(), None);
    }
}
