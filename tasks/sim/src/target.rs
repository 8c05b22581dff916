//! The evasive moving target: it flees from the robot when it sees it and wanders
//! otherwise, following the policy documented (and exported) in [`crate::TargetParams`].

use nalgebra::{Point2, Vector2};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::obstacles::free_distance;
use crate::params::TargetParams;
use crate::physics::{Physics, RayTargets};

/// The target's motion state.
pub(crate) struct Target {
    rng: ChaCha8Rng,
    position: Point2<f64>,
    radius: f64,
    heading: f64,
    fleeing: bool,
}

impl Target {
    pub(crate) fn new(position: Point2<f64>, radius: f64, mut rng: ChaCha8Rng) -> Self {
        let heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        Self {
            rng,
            position,
            radius,
            heading,
            fleeing: false,
        }
    }

    pub(crate) fn position(&self) -> Point2<f64> {
        self.position
    }

    /// Whether the target fled during the last step.
    pub(crate) fn fleeing(&self) -> bool {
        self.fleeing
    }

    /// Computes where the target goes during the next step, given the robot's position.
    pub(crate) fn advance(
        &mut self,
        physics: &Physics,
        robot: Point2<f64>,
        p: &TargetParams,
        dt: f64,
    ) -> Point2<f64> {
        let turn: f64 = self.rng.sample(StandardNormal);
        let to_robot = robot - self.position;
        let dist = to_robot.norm();
        let sees = dist < p.sight_range
            && dist > 1e-9
            && physics
                .cast(self.position, to_robot / dist, dist, RayTargets::Walls)
                .is_none();
        self.fleeing = sees;
        let lookahead = p.clearance.max(self.radius) + p.flee_speed * dt;
        let candidate = |k: usize| {
            let a = k as f64 * std::f64::consts::TAU / p.headings as f64;
            (a, Vector2::new(a.cos(), a.sin()))
        };
        let (speed, heading) = if sees {
            let away = -to_robot / dist;
            let best = (0..p.headings)
                .map(candidate)
                .filter(|(_, d)| {
                    free_distance(physics, self.position, *d, self.radius, lookahead, None)
                        >= lookahead
                })
                .map(|(a, d)| (a, d.dot(&away)))
                .fold(None, |best: Option<(f64, f64)>, (a, s)| match best {
                    Some((_, bs)) if bs >= s => best,
                    _ => Some((a, s)),
                });
            match best {
                Some((a, _)) => (p.flee_speed, a),
                None => (0.0, self.heading),
            }
        } else {
            let mut heading = self.heading + p.wander_turn_sigma * dt.sqrt() * turn;
            let ahead = Vector2::new(heading.cos(), heading.sin());
            if free_distance(physics, self.position, ahead, self.radius, lookahead, None)
                < lookahead
            {
                let freest = (0..p.headings)
                    .map(candidate)
                    .map(|(a, d)| {
                        (
                            a,
                            free_distance(physics, self.position, d, self.radius, 3.0, None),
                        )
                    })
                    .fold(
                        (heading, -1.0),
                        |best, c| if c.1 > best.1 { c } else { best },
                    );
                heading = freest.0;
            }
            (p.wander_speed, heading)
        };
        self.heading = heading;
        let dir = Vector2::new(heading.cos(), heading.sin());
        if speed > 0.0
            && free_distance(physics, self.position, dir, self.radius, lookahead, None)
                >= self.radius + speed * dt
        {
            self.position += dir * speed * dt;
        }
        self.position
    }
}
