//! Kinematic moving obstacles: patrols along waypoints and discs bouncing off walls. They
//! ignore the robot (they never chase it) and are slower than it.

use nalgebra::{Point2, Vector2};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::physics::{Physics, RayTargets};
use crate::world::{ObstacleMotion, ObstacleSpec};

/// The motion state of one obstacle.
pub(crate) struct Obstacle {
    spec: ObstacleSpec,
    rng: ChaCha8Rng,
    /// Actual speed: the spec's speed scaled by a seeded factor in `[0.8, 1.0]`.
    speed: f64,
    position: Point2<f64>,
    heading: f64,
    next_waypoint: usize,
}

/// Free distance ahead of a disc of `radius` at `p` moving along `dir`: the shortest of
/// three parallel rays (centre and both flanks).
pub(crate) fn free_distance(
    physics: &Physics,
    p: Point2<f64>,
    dir: Vector2<f64>,
    radius: f64,
    max: f64,
    mover: Option<usize>,
) -> f64 {
    let side = Vector2::new(-dir.y, dir.x) * (radius * 0.9);
    [Vector2::zeros(), side, -side]
        .iter()
        .map(|o| {
            physics
                .cast(p + o, dir, max, RayTargets::ForMover(mover))
                .unwrap_or(max)
        })
        .fold(max, f64::min)
}

/// Position, heading and next waypoint of a patrol that has walked the fraction `phase` of
/// its closed loop from the first waypoint.
fn patrol_at(points: &[Point2<f64>], phase: f64) -> (Point2<f64>, f64, usize) {
    let legs = || (0..points.len()).map(|i| (points[i], points[(i + 1) % points.len()]));
    let length: f64 = legs().map(|(a, b)| (b - a).norm()).sum();
    let mut left = phase * length;
    for (i, (a, b)) in legs().enumerate() {
        let d = b - a;
        let leg = d.norm();
        if left < leg {
            let p = a + d * (left / leg);
            return (p, d.y.atan2(d.x), (i + 1) % points.len());
        }
        left -= leg;
    }
    (points[0], 0.0, 1)
}

impl Obstacle {
    pub(crate) fn new(spec: ObstacleSpec, mut rng: ChaCha8Rng) -> Self {
        let speed = spec.speed * rng.random_range(0.8..=1.0);
        let (position, heading, next_waypoint) = match &spec.motion {
            ObstacleMotion::Patrol(points) if spec.phase == 0.0 => (points[0], 0.0, 1),
            ObstacleMotion::Patrol(points) => patrol_at(points, spec.phase),
            ObstacleMotion::Bounce { start, heading } => (*start, *heading, 0),
        };
        Self {
            spec,
            rng,
            speed,
            position,
            heading,
            next_waypoint,
        }
    }

    pub(crate) fn position(&self) -> Point2<f64> {
        self.position
    }

    pub(crate) fn radius(&self) -> f64 {
        self.spec.radius
    }

    /// Computes where obstacle `index` goes during the next step of `dt` seconds.
    pub(crate) fn advance(&mut self, physics: &Physics, index: usize, dt: f64) -> Point2<f64> {
        let step = self.speed * dt;
        let turn: f64 = self.rng.sample(StandardNormal);
        match &self.spec.motion {
            ObstacleMotion::Patrol(points) => {
                let mut left = step;
                while left > 0.0 {
                    let goal = points[self.next_waypoint];
                    let d = goal - self.position;
                    let dist = d.norm();
                    if dist <= left {
                        self.position = goal;
                        left -= dist;
                        self.next_waypoint = (self.next_waypoint + 1) % points.len();
                    } else {
                        self.position += d / dist * left;
                        self.heading = d.y.atan2(d.x);
                        left = 0.0;
                    }
                }
            }
            ObstacleMotion::Bounce { .. } => {
                let r = self.spec.radius;
                let reach = step + 0.05;
                let dir = Vector2::new(self.heading.cos(), self.heading.sin());
                let hit = physics.cast_with_normal(
                    self.position,
                    dir,
                    r + reach,
                    RayTargets::ForMover(Some(index)),
                );
                let blocked = free_distance(physics, self.position, dir, r, r + reach, Some(index))
                    < r + reach;
                if blocked {
                    let reflected = match hit {
                        Some((_, n)) => dir - 2.0 * dir.dot(&n) * n,
                        None => -dir,
                    };
                    self.heading = reflected.y.atan2(reflected.x) + 0.3 * turn;
                    let mut tries = 0;
                    while tries < 8 {
                        let d = Vector2::new(self.heading.cos(), self.heading.sin());
                        if free_distance(physics, self.position, d, r, r + reach, Some(index))
                            >= r + reach
                        {
                            break;
                        }
                        self.heading += std::f64::consts::FRAC_PI_4;
                        tries += 1;
                    }
                    if tries == 8 {
                        return self.position;
                    }
                }
                self.position += Vector2::new(self.heading.cos(), self.heading.sin()) * step;
            }
        }
        self.position
    }
}
