//! Evasion of a nearby obstacle that may move: keep driving, away from it and off to one
//! side, along a direction in which a robot-wide corridor is free (walls and every other
//! return included), forward or backward, whichever needs the smaller turn. Unlike turning
//! in place, the robot never stands still while something approaches, and the sidestep
//! takes it off the path of an obstacle coming straight at it instead of being pushed
//! back along that path.
//!
//! The manoeuvre has no state: [`evade`] is called every control step with the
//! obstacle's current bearing (for example from [`super::hazard::HazardDetector`]).

use std::f64::consts::{FRAC_PI_2, PI};

use super::angles::wrap_angle;
use super::command::VelocityCommand;
use super::free_direction::Corridor;
use super::scan::LaserScan;

/// Tuning of the evasion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvasionParams {
    /// The corridor that must be free along the escape direction.
    pub corridor: Corridor,
    /// Preferred angle between the escape direction and the direction straight away from
    /// the obstacle, rad (either side).
    pub sidestep: f64,
    /// Weight of the turn an escape direction needs (its angle from the heading or from
    /// its reverse) against its deviation from the preferred directions.
    pub turn_weight: f64,
    /// Speed along the escape direction, m/s.
    pub speed: f64,
    /// Turn rate per radian of heading error, 1/s.
    pub turn_gain: f64,
    /// Largest turn rate, rad/s.
    pub max_turn_rate: f64,
}

/// The escape direction in the robot frame (rad) from an obstacle at `obstacle_bearing`:
/// among the scan's beam directions that point away from the obstacle (more than a right
/// angle from it) and have a free corridor, the one closest to straight away turned by
/// the sidestep to either side, plus the weighted turn it needs; `None` when no direction
/// away is free.
pub fn escape_direction(
    obstacle_bearing: f64,
    scan: &LaserScan,
    params: &EvasionParams,
) -> Option<f64> {
    let away = wrap_angle(obstacle_bearing + PI);
    let sides = [
        wrap_angle(away + params.sidestep),
        wrap_angle(away - params.sidestep),
    ];
    let cost = |d: f64| {
        let deviation = sides
            .iter()
            .map(|s| wrap_angle(d - s).abs())
            .fold(f64::INFINITY, f64::min);
        let turn = d.abs().min(PI - d.abs());
        deviation + params.turn_weight * turn
    };
    let near = params.corridor.near_beams(scan);
    (0..scan.ranges.len())
        .map(|i| scan.bearing(i))
        .filter(|&d| wrap_angle(d - obstacle_bearing).abs() > FRAC_PI_2)
        .filter(|&d| params.corridor.is_free_of(&near, d))
        .min_by(|a, b| cost(*a).total_cmp(&cost(*b)))
}

/// The evasion command for one control step: drive along the [`escape_direction`],
/// forward when it lies ahead of the robot's side axis, backward otherwise, turning toward
/// it and slowing by the cosine of the heading error; stand still when no direction away
/// is free.
pub fn evade(obstacle_bearing: f64, scan: &LaserScan, params: &EvasionParams) -> VelocityCommand {
    let Some(direction) = escape_direction(obstacle_bearing, scan, params) else {
        return VelocityCommand::STOP;
    };
    let (error, sign) = if direction.abs() <= FRAC_PI_2 {
        (direction, 1.0)
    } else {
        (wrap_angle(direction - PI), -1.0)
    };
    let angular = (params.turn_gain * error).clamp(-params.max_turn_rate, params.max_turn_rate);
    VelocityCommand::new(sign * params.speed * error.cos().max(0.0), angular)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;
    use crate::solvers::raycast::{WallMap, ray_circle};
    use nalgebra::{Isometry2, Point2, Vector2};
    use std::f64::consts::TAU;

    fn params() -> EvasionParams {
        EvasionParams {
            corridor: Corridor {
                length: 0.8,
                half_width: 0.3,
            },
            sidestep: 0.8,
            turn_weight: 0.5,
            speed: 0.45,
            turn_gain: 2.5,
            max_turn_rate: 1.5,
        }
    }

    /// A 3 m wide corridor along x (walls at y = 0 and 3).
    fn walls() -> WallMap {
        WallMap::new(
            &[
                Segment::new(Point2::new(-20.0, 0.0), Point2::new(20.0, 0.0)),
                Segment::new(Point2::new(-20.0, 3.0), Point2::new(20.0, 3.0)),
            ],
            0.1,
        )
    }

    fn scan(pose: &Isometry2<f64>, disc: &Point2<f64>) -> LaserScan {
        let map = walls();
        let origin = Point2::from(pose.translation.vector);
        let ranges = (0..360)
            .map(|i| {
                let a = pose.rotation.angle() - PI + TAU / 360.0 * i as f64;
                let dir = Vector2::new(a.cos(), a.sin());
                ray_circle(&origin, &dir, disc, 0.25)
                    .into_iter()
                    .chain(map.cast(&origin, a, 8.0))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        LaserScan {
            angle_min: -PI,
            angle_increment: TAU / 360.0,
            range_min: 0.12,
            range_max: 8.0,
            ranges,
        }
    }

    fn bearing(pose: &Isometry2<f64>, q: &Point2<f64>) -> f64 {
        let local = pose.inverse_transform_point(q);
        local.y.atan2(local.x)
    }

    #[test]
    fn a_head_on_walker_is_passed_by_stepping_aside_without_stopping() {
        // The robot drives east along the lower lane (y = 0.6) and a walker comes at it
        // along the same lane at 0.25 m/s; the robot evades whenever the walker is within
        // 1 m of its centre.
        let mut pose = Isometry2::new(Vector2::new(0.0, 0.6), 0.0);
        let mut walker = Point2::new(3.0, 0.6);
        let map = walls();
        let dt = 0.1;
        let mut least = f64::INFINITY;
        let mut stopped = 0;
        for _ in 0..300 {
            walker.x -= 0.25 * dt;
            let here = Point2::from(pose.translation.vector);
            let gap = nalgebra::distance(&here, &walker) - 0.45;
            least = least.min(gap);
            let s = scan(&pose, &walker);
            let cmd = if gap + 0.2 < 1.0 {
                let c = evade(bearing(&pose, &walker), &s, &params());
                if c.linear == 0.0 {
                    stopped += 1;
                }
                c
            } else {
                // Otherwise head east.
                VelocityCommand::new(0.3, (-2.0 * pose.rotation.angle()).clamp(-1.5, 1.5))
            };
            let yaw = pose.rotation.angle() + cmd.angular * dt;
            let p = pose.translation.vector + Vector2::new(yaw.cos(), yaw.sin()) * cmd.linear * dt;
            pose = Isometry2::new(p, yaw);
            assert!(
                map.distance_to(&Point2::from(p)) > 0.2,
                "hit the wall at {p}"
            );
        }
        assert!(least > 0.15, "came within {least} m of the walker");
        assert!(
            pose.translation.vector.x > 3.0,
            "did not get past the walker: {pose}"
        );
        assert!(stopped <= 3, "stood still for {stopped} steps");
    }

    #[test]
    fn backs_away_rather_than_turning_and_stops_when_boxed_in() {
        // An obstacle straight ahead 0.5 m away in the open middle of the corridor: the
        // escape is backward (no turn in place), off to one side.
        let pose = Isometry2::new(Vector2::new(0.0, 1.5), 0.0);
        let s = scan(&pose, &Point2::new(0.75, 1.5));
        let d = escape_direction(0.0, &s, &params()).unwrap();
        assert!(
            d.abs() > FRAC_PI_2 && (wrap_angle(d - PI).abs() - 0.8).abs() < 0.2,
            "{d}"
        );
        let c = evade(0.0, &s, &params());
        assert!(c.linear < -0.3, "{c:?}");
        // Boxed in by a ring of returns 0.4 m away: nothing is free, stand still.
        let ring = LaserScan {
            ranges: vec![0.4; 360],
            ..s
        };
        assert_eq!(escape_direction(0.0, &ring, &params()), None);
        assert_eq!(evade(0.0, &ring, &params()), VelocityCommand::STOP);
    }
}
