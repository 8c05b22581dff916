//! The 2D laser scanner: one ray cast per beam from the robot's centre, Gaussian range
//! noise, random dropouts (NaN) and whole-scan dropout faults.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::params::LaserParams;
use crate::physics::Physics;
use crate::types::{LaserScan, Pose2};

/// The beam layout of a scan with these parameters: `(angle_min, angle_increment)`. A full
/// circle spreads the beams without repeating the first one; a partial field of view has
/// beams at both edges.
pub fn beam_layout(p: &LaserParams) -> (f64, f64) {
    let full = p.field_of_view >= std::f64::consts::TAU - 1e-9;
    let n = p.beams as f64;
    if full {
        (-std::f64::consts::PI, p.field_of_view / n)
    } else if p.beams == 1 {
        (0.0, 0.0)
    } else {
        (-p.field_of_view / 2.0, p.field_of_view / (n - 1.0))
    }
}

/// `x` rounded to the nearest `f32`, the precision of `sensor_msgs/LaserScan`'s fields.
fn single(x: f64) -> f64 {
    f64::from(x as f32)
}

/// Takes one scan from `pose`, its ranges and beam geometry in the precision of
/// `sensor_msgs/LaserScan` (`f32`), as a laser driver reports them: every implementation
/// reads the same numbers, from the simulator's interface or from the ROS message
/// ([`crate::bridge::convert::scan`] gives them back exactly). The generator draws the same numbers whatever the geometry
/// and faults, so the laser's stream stays aligned across episodes.
pub(crate) fn sample(
    physics: &Physics,
    pose: &Pose2,
    p: &LaserParams,
    rng: &mut ChaCha8Rng,
    dropout_fault: bool,
    stamp: f64,
) -> LaserScan {
    let (angle_min, angle_increment) = beam_layout(p);
    let mut ranges = Vec::with_capacity(p.beams);
    let first = pose.heading + angle_min;
    physics.laser_scan(
        pose.position,
        first,
        angle_increment,
        p.beams,
        p.range_max,
        |hit| {
            let noise: f64 = rng.sample(StandardNormal);
            let dropped = rng.random_bool(p.dropout_probability);
            let r = if dropout_fault || dropped {
                f64::NAN
            } else {
                match hit {
                    Some(d) => (d + p.noise_sigma * noise).clamp(p.range_min, p.range_max),
                    None => f64::INFINITY,
                }
            };
            ranges.push(r);
        },
    );
    LaserScan {
        stamp,
        angle_min: single(angle_min),
        angle_increment: single(angle_increment),
        range_min: single(p.range_min),
        range_max: single(p.range_max),
        ranges: ranges.into_iter().map(single).collect(),
    }
}
