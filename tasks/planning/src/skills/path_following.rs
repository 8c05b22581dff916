//! Path following for a differential-drive robot by pure pursuit: steer along the arc to a
//! point a lookahead distance further along the path, turn in place when that point is far
//! off the heading, slow down near the goal, stop within the goal tolerance.

use nalgebra::{Isometry2, Point2};
use thiserror::Error;

use super::command::{SpeedLimits, VelocityCommand};

/// Tuning of the pure-pursuit follower.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PursuitParams {
    /// Distance along the path from the robot's projection to the pursued point, m.
    pub lookahead: f64,
    /// The goal counts as reached within this distance, m.
    pub goal_tolerance: f64,
    /// Speed limits of the commands.
    pub limits: SpeedLimits,
    /// Beyond this bearing of the pursued point (rad) the robot turns in place.
    pub turn_in_place_angle: f64,
    /// Turn rate per radian of bearing when turning in place, 1/s.
    pub turn_gain: f64,
    /// Within this distance of the goal (m) the forward speed falls linearly.
    pub slowdown_distance: f64,
}

impl Default for PursuitParams {
    fn default() -> Self {
        Self {
            lookahead: 0.5,
            goal_tolerance: 0.15,
            limits: SpeedLimits {
                max_linear: 0.5,
                max_angular: 1.5,
            },
            turn_in_place_angle: 1.0,
            turn_gain: 2.0,
            slowdown_distance: 0.6,
        }
    }
}

/// Why a follower could not be created.
#[derive(Debug, Error, PartialEq)]
pub enum FollowError {
    /// The path has no points.
    #[error("cannot follow an empty path")]
    EmptyPath,
    /// A parameter is out of range.
    #[error("path follower parameter {0} must be positive and finite")]
    BadParameter(&'static str),
}

/// What the follower asks the robot to do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FollowStatus {
    /// Drive with this command.
    Driving(VelocityCommand),
    /// The goal is within tolerance: stop.
    Arrived,
}

/// A pure-pursuit follower of one polyline, remembering how far along the robot got.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFollower {
    path: Vec<Point2<f64>>,
    params: PursuitParams,
    segment: usize,
}

/// The point of segment `a`-`b` closest to `p`, as the fraction `t` in 0..=1 along it.
fn project(a: &Point2<f64>, b: &Point2<f64>, p: &Point2<f64>) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    }
}

impl PathFollower {
    /// A follower of `path` (world frame); a single point means "go there".
    pub fn new(path: Vec<Point2<f64>>, params: PursuitParams) -> Result<Self, FollowError> {
        if path.is_empty() {
            return Err(FollowError::EmptyPath);
        }
        let checks = [
            ("lookahead", params.lookahead),
            ("goal_tolerance", params.goal_tolerance),
            ("limits.max_linear", params.limits.max_linear),
            ("limits.max_angular", params.limits.max_angular),
            ("turn_in_place_angle", params.turn_in_place_angle),
            ("turn_gain", params.turn_gain),
            ("slowdown_distance", params.slowdown_distance),
        ];
        if let Some((name, _)) = checks.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(FollowError::BadParameter(name));
        }
        Ok(Self {
            path,
            params,
            segment: 0,
        })
    }

    /// The path being followed.
    pub fn path(&self) -> &[Point2<f64>] {
        &self.path
    }

    /// The command for a robot at `pose` (world frame).
    pub fn step(&mut self, pose: &Isometry2<f64>) -> FollowStatus {
        let position = Point2::from(pose.translation.vector);
        let goal = self.path[self.path.len() - 1];
        let to_goal = (goal - position).norm();
        if to_goal <= self.params.goal_tolerance {
            return FollowStatus::Arrived;
        }
        self.advance(&position);
        let target = self.pursued_point(&position);
        let local = pose.inverse_transform_point(&target);
        let bearing = local.y.atan2(local.x);
        let p = &self.params;
        let cmd = if bearing.abs() > p.turn_in_place_angle {
            p.limits
                .clamp(VelocityCommand::new(0.0, p.turn_gain * bearing))
        } else {
            let speed = p.limits.max_linear * (to_goal / p.slowdown_distance).min(1.0);
            let curvature = 2.0 * local.y / local.coords.norm_squared();
            p.limits
                .clamp_keeping_curvature(VelocityCommand::new(speed, speed * curvature))
        };
        FollowStatus::Driving(cmd)
    }

    /// Moves on to the next segment while the robot is nearer to it than to the current one.
    fn advance(&mut self, p: &Point2<f64>) {
        let distance = |i: usize, path: &[Point2<f64>]| {
            let (a, b) = (path[i], path[i + 1]);
            let t = project(&a, &b, p);
            (a + (b - a) * t - p).norm()
        };
        while self.segment + 2 < self.path.len()
            && distance(self.segment + 1, &self.path) <= distance(self.segment, &self.path)
        {
            self.segment += 1;
        }
    }

    /// The point a lookahead distance along the path from the robot's projection onto the
    /// current segment (the goal when the path ends sooner).
    fn pursued_point(&self, p: &Point2<f64>) -> Point2<f64> {
        if self.path.len() == 1 {
            return self.path[0];
        }
        let (a, b) = (self.path[self.segment], self.path[self.segment + 1]);
        let mut from = a + (b - a) * project(&a, &b, p);
        let mut left = self.params.lookahead;
        for next in &self.path[self.segment + 1..] {
            let leg = (next - from).norm();
            if leg >= left {
                return from + (next - from) * (left / leg);
            }
            left -= leg;
            from = *next;
        }
        from
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn pose(x: f64, y: f64, theta: f64) -> Isometry2<f64> {
        Isometry2::new(Vector2::new(x, y), theta)
    }

    fn straight() -> PathFollower {
        PathFollower::new(
            vec![Point2::new(0.0, 0.0), Point2::new(4.0, 0.0)],
            PursuitParams::default(),
        )
        .unwrap()
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(
            PathFollower::new(vec![], PursuitParams::default()),
            Err(FollowError::EmptyPath)
        );
        let bad = PursuitParams {
            lookahead: 0.0,
            ..PursuitParams::default()
        };
        assert_eq!(
            PathFollower::new(vec![Point2::origin()], bad),
            Err(FollowError::BadParameter("lookahead"))
        );
    }

    #[test]
    fn drives_straight_steers_back_and_turns_in_place() {
        let mut f = straight();
        let FollowStatus::Driving(c) = f.step(&pose(0.0, 0.0, 0.0)) else {
            panic!("should drive")
        };
        assert_eq!(c, VelocityCommand::new(0.5, 0.0));
        let FollowStatus::Driving(c) = f.step(&pose(1.0, 0.3, 0.0)) else {
            panic!("should drive")
        };
        assert!(c.linear > 0.0 && c.angular < 0.0, "{c:?}");
        let FollowStatus::Driving(c) = f.step(&pose(1.0, 0.0, 3.0)) else {
            panic!("should drive")
        };
        assert_eq!(c.linear, 0.0);
        assert!(c.angular.abs() == 1.5, "{c:?}");
        assert_eq!(f.step(&pose(3.9, 0.05, 0.0)), FollowStatus::Arrived);
    }

    #[test]
    fn slows_down_near_the_goal_and_tracks_progress() {
        let mut f = PathFollower::new(
            vec![
                Point2::new(0.0, 0.0),
                Point2::new(2.0, 0.0),
                Point2::new(2.0, 2.0),
            ],
            PursuitParams::default(),
        )
        .unwrap();
        let ahead = f.pursued_point(&Point2::new(1.8, 0.1));
        assert!(
            (ahead - Point2::new(2.0, 0.3)).norm() < 1e-9,
            "lookahead continues onto the next segment: {ahead}"
        );
        let FollowStatus::Driving(c) = f.step(&pose(2.0, 1.7, std::f64::consts::FRAC_PI_2)) else {
            panic!("should drive")
        };
        assert_eq!(f.segment, 1);
        assert!((c.linear - 0.5 * 0.3 / 0.6).abs() < 1e-9, "{c:?}");
        assert!(c.angular.abs() < 1e-9);
    }
}
