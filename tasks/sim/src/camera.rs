//! The camera and its detector: a field-of-view cone with a range, occlusion by walls (a
//! line-of-sight ray cast), seeded distance-dependent detection and recognition, the
//! look-alike confusion of the target and its decoy, bearing and distance noise, and rare
//! spurious detections.

use nalgebra::{Point2, Vector2};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::params::CameraParams;
use crate::physics::{Physics, RayTargets};
use crate::types::{Detection, Detections, Pose2, normalize_angle};

/// Whether `object` lies within the camera's cone and range from `pose` and no wall is in
/// between; returns its distance and bearing (robot frame) when it does.
pub(crate) fn visible(
    physics: &Physics,
    pose: &Pose2,
    p: &CameraParams,
    object: &Point2<f64>,
) -> Option<(f64, f64)> {
    let d: Vector2<f64> = object - pose.position;
    let distance = d.norm();
    if distance > p.range {
        return None;
    }
    let bearing = normalize_angle(d.y.atan2(d.x) - pose.heading);
    if bearing.abs() > p.field_of_view / 2.0 {
        return None;
    }
    if distance > 1e-9
        && physics
            .cast(pose.position, d / distance, distance, RayTargets::Walls)
            .is_some()
    {
        return None;
    }
    Some((distance, bearing))
}

/// Runs the detector on one frame. `objects` are `(kind, position)` pairs in a fixed order;
/// the generator draws the same numbers per object whatever is visible. The label of a
/// look-alike kind is confused with the other kind only when both kinds are among `objects`,
/// from the same label draw, so worlds without the pair label as they always did.
pub(crate) fn detect(
    physics: &Physics,
    pose: &Pose2,
    p: &CameraParams,
    objects: &[(&str, Point2<f64>)],
    rng: &mut ChaCha8Rng,
    dropout_fault: bool,
    stamp: f64,
) -> Detections {
    let pair_present = p
        .look_alike
        .iter()
        .all(|k| objects.iter().any(|(kind, _)| kind == k));
    let mut items = Vec::new();
    for (kind, position) in objects {
        let u_detect: f64 = rng.random();
        let u_label: f64 = rng.random();
        let n_bearing: f64 = rng.sample(StandardNormal);
        let n_distance: f64 = rng.sample(StandardNormal);
        let Some((distance, bearing)) = visible(physics, pose, p, position) else {
            continue;
        };
        if u_detect >= p.detection_probability(distance) {
            continue;
        }
        let look_alike = p.look_alike_of(kind).filter(|_| pair_present);
        let label = match look_alike {
            Some(other) => {
                let l = p.look_alike_labels(distance);
                if u_label < l.other {
                    other.to_owned()
                } else if u_label < l.other + l.own {
                    (*kind).to_owned()
                } else {
                    p.unknown_label.clone()
                }
            }
            None if u_label < p.recognition_probability(distance) => (*kind).to_owned(),
            None => p.unknown_label.clone(),
        };
        items.push(Detection {
            label,
            bearing: normalize_angle(bearing + p.bearing_sigma_at(distance) * n_bearing),
            distance: (distance * (1.0 + p.distance_sigma_fraction * n_distance)).max(0.0),
        });
    }
    let u_false: f64 = rng.random();
    let u_bearing: f64 = rng.random();
    let u_distance: f64 = rng.random();
    if u_false < p.false_positive_rate {
        items.push(Detection {
            label: p.false_positive_label.clone(),
            bearing: (u_bearing - 0.5) * p.field_of_view,
            distance: u_distance * p.range,
        });
    }
    if dropout_fault {
        items.clear();
    }
    Detections {
        stamp,
        valid: !dropout_fault,
        items,
    }
}
