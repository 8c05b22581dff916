//! The avoidance manoeuvre, a small state machine: when the frontal sector is blocked, turn
//! in place toward the nearest free direction, then drive straight along it for an escape
//! distance, choosing again whenever the front is blocked.

use std::f64::consts::PI;

use nalgebra::{Isometry2, Point2};

use super::angles::{heading, wrap_angle};
use super::command::VelocityCommand;
use super::free_direction::Corridor;
use super::obstacle::ObstacleDetector;
use super::scan::LaserScan;

/// Tuning of the manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AvoidanceParams {
    /// What counts as an obstacle ahead.
    pub detector: ObstacleDetector,
    /// What counts as a free direction.
    pub corridor: Corridor,
    /// Largest turn rate, rad/s.
    pub turn_speed: f64,
    /// Turn rate per radian of heading error, 1/s.
    pub turn_gain: f64,
    /// Forward speed while escaping, m/s.
    pub escape_speed: f64,
    /// Distance to drive along the chosen direction before handing back, m.
    pub escape_distance: f64,
    /// Heading error (rad) under which the turn is done.
    pub heading_tolerance: f64,
}

/// Where the manoeuvre is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AvoidancePhase {
    /// Nothing to avoid.
    Idle,
    /// Turning in place toward a world-frame heading.
    Turning {
        /// The heading to reach, rad.
        heading: f64,
    },
    /// Driving along a world-frame heading, started at `from`.
    Escaping {
        /// The heading to keep, rad.
        heading: f64,
        /// Where the escape started.
        from: Point2<f64>,
    },
}

/// What the manoeuvre asks for in one control step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AvoidanceStatus {
    /// Nothing to avoid: the caller's own behaviour may drive.
    Clear,
    /// Avoiding: drive with this command.
    Avoiding(VelocityCommand),
}

/// The avoidance state machine.
#[derive(Debug, Clone, PartialEq)]
pub struct Avoidance {
    params: AvoidanceParams,
    phase: AvoidancePhase,
}

impl Avoidance {
    /// An idle manoeuvre with these parameters.
    pub fn new(params: AvoidanceParams) -> Self {
        Self {
            params,
            phase: AvoidancePhase::Idle,
        }
    }

    /// The current phase.
    pub fn phase(&self) -> AvoidancePhase {
        self.phase
    }

    /// One control step for a robot at `pose` (odometry frame) that sees `scan`.
    ///
    /// A blocked front while idle or escaping starts a turn toward the free corridor that
    /// needs the smallest turn (or, with none, a quarter turn away from the obstacle); a
    /// turn in progress is kept until its heading is reached, then the robot escapes along
    /// it. Driving forward happens only with the front clear or along a corridor just
    /// found free.
    pub fn step(&mut self, pose: &Isometry2<f64>, scan: &LaserScan) -> AvoidanceStatus {
        let yaw = heading(pose);
        let position = Point2::from(pose.translation.vector);
        if let Some(obstacle) = self.params.detector.detect(scan)
            && !matches!(self.phase, AvoidancePhase::Turning { .. })
        {
            let away = if obstacle.bearing > 0.0 {
                -PI / 2.0
            } else {
                PI / 2.0
            };
            let turn = self.params.corridor.select(scan, 0.0).unwrap_or(away);
            self.phase = AvoidancePhase::Turning {
                heading: wrap_angle(yaw + turn),
            };
        }
        if let AvoidancePhase::Turning { heading } = self.phase
            && wrap_angle(heading - yaw).abs() <= self.params.heading_tolerance
        {
            self.phase = AvoidancePhase::Escaping {
                heading,
                from: position,
            };
        }
        match self.phase {
            AvoidancePhase::Idle => AvoidanceStatus::Clear,
            AvoidancePhase::Turning { heading } => {
                AvoidanceStatus::Avoiding(self.turn(wrap_angle(heading - yaw), 0.0))
            }
            AvoidancePhase::Escaping { heading, from } => {
                if (position - from).norm() >= self.params.escape_distance {
                    self.phase = AvoidancePhase::Idle;
                    return AvoidanceStatus::Clear;
                }
                let error = wrap_angle(heading - yaw);
                AvoidanceStatus::Avoiding(self.turn(error, self.params.escape_speed))
            }
        }
    }

    /// A command correcting heading `error` while driving at `speed`.
    fn turn(&self, error: f64, speed: f64) -> VelocityCommand {
        let rate =
            (self.params.turn_gain * error).clamp(-self.params.turn_speed, self.params.turn_speed);
        VelocityCommand::new(speed, rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn params() -> AvoidanceParams {
        AvoidanceParams {
            detector: ObstacleDetector {
                half_width: 0.5,
                trigger_distance: 0.8,
            },
            corridor: Corridor {
                length: 1.5,
                half_width: 0.3,
            },
            turn_speed: 1.0,
            turn_gain: 2.0,
            escape_speed: 0.3,
            escape_distance: 0.5,
            heading_tolerance: 0.1,
        }
    }

    /// A 180-beam scan over the full circle of a robot at `pose` among wall segments.
    fn scan_of(pose: &Isometry2<f64>, walls: &[(Point2<f64>, Point2<f64>)]) -> LaserScan {
        let n = 180;
        let inc = 2.0 * PI / n as f64;
        let ranges = (0..n)
            .map(|i| {
                let dir = pose.rotation
                    * Vector2::new((-PI + inc * i as f64).cos(), (-PI + inc * i as f64).sin());
                let o = Point2::from(pose.translation.vector);
                walls
                    .iter()
                    .filter_map(|(a, b)| {
                        let e = b - a;
                        let denom = dir.x * e.y - dir.y * e.x;
                        if denom.abs() < 1e-12 {
                            return None;
                        }
                        let w = a - o;
                        let t = (w.x * e.y - w.y * e.x) / denom;
                        let s = (w.x * dir.y - w.y * dir.x) / denom;
                        (t > 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        LaserScan {
            angle_min: -PI,
            angle_increment: inc,
            range_min: 0.05,
            range_max: 6.0,
            ranges,
        }
    }

    #[test]
    fn turns_away_from_a_wall_then_escapes_and_hands_back() {
        // A wall across the path 0.6 m ahead, open to the left beyond y = 1.
        let walls = [(Point2::new(0.6, -3.0), Point2::new(0.6, 1.0))];
        let mut a = Avoidance::new(params());
        let mut pose = Isometry2::new(Vector2::zeros(), 0.0);
        assert!(matches!(
            a.step(&pose, &scan_of(&pose, &walls)),
            AvoidanceStatus::Avoiding(VelocityCommand { linear: 0.0, .. })
        ));
        let AvoidancePhase::Turning { heading: target } = a.phase() else {
            panic!("should be turning, is {:?}", a.phase())
        };
        assert!(target > 0.5, "turns left toward the opening: {target}");
        let dt = 0.1;
        let mut handed_back = false;
        for _ in 0..200 {
            let scan = scan_of(&pose, &walls);
            match a.step(&pose, &scan) {
                AvoidanceStatus::Clear => {
                    handed_back = true;
                    break;
                }
                AvoidanceStatus::Avoiding(c) => {
                    assert!(c.angular.abs() <= 1.0 && c.linear <= 0.3);
                    let yaw = heading(&pose) + c.angular * dt;
                    let p = pose.translation.vector
                        + Vector2::new(yaw.cos(), yaw.sin()) * c.linear * dt;
                    pose = Isometry2::new(p, yaw);
                }
            }
            assert!(pose.translation.vector.x < 0.6 - 0.2, "ran into the wall");
        }
        assert!(handed_back);
        assert_eq!(a.phase(), AvoidancePhase::Idle);
        assert!(pose.translation.vector.y > 0.3);
    }

    #[test]
    fn clear_front_needs_no_manoeuvre_and_dead_end_turns_away() {
        let mut a = Avoidance::new(params());
        let pose = Isometry2::new(Vector2::zeros(), 0.0);
        let far = [(Point2::new(3.0, -3.0), Point2::new(3.0, 3.0))];
        assert_eq!(a.step(&pose, &scan_of(&pose, &far)), AvoidanceStatus::Clear);
        // Boxed in on all sides at 0.5 m: no free corridor, so a quarter turn in place.
        let boxed = [
            (Point2::new(0.5, -0.5), Point2::new(0.5, 0.5)),
            (Point2::new(-0.5, 0.5), Point2::new(0.5, 0.5)),
            (Point2::new(-0.5, -0.5), Point2::new(-0.5, 0.5)),
            (Point2::new(-0.5, -0.5), Point2::new(0.5, -0.5)),
        ];
        let AvoidanceStatus::Avoiding(c) = a.step(&pose, &scan_of(&pose, &boxed)) else {
            panic!("should avoid")
        };
        assert_eq!(c.linear, 0.0);
        assert_eq!(c.angular.abs(), 1.0);
        let AvoidancePhase::Turning { heading: target } = a.phase() else {
            panic!("should be turning, is {:?}", a.phase())
        };
        assert!((target.abs() - PI / 2.0).abs() < 1e-9);
    }
}
