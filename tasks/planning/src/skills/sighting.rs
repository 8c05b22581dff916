//! Recognizing a static target from noisy camera detections: every detection carrying the
//! target's label is put in the world frame and associated with the nearest tentative
//! sighting within a gate (or starts a new one); a sighting is confirmed once enough
//! detections agree in quick succession, so a lone spurious detection never counts, and its position is the
//! inverse-variance weighted mean of its detections (the near ones, whose distance noise is
//! smaller, dominate). A sighting not seen again for a while is forgotten.
//!
//! ```
//! use nalgebra::{Isometry2, Vector2};
//! use planning::skills::approach::Detection;
//! use planning::skills::sighting::{SightingParams, TargetSighting};
//!
//! let mut sighting = TargetSighting::new(SightingParams::default());
//! let pose = Isometry2::new(Vector2::zeros(), 0.0);
//! let seen = Detection { bearing: 0.0, distance: 2.0 };
//! for k in 0..3 {
//!     sighting.update(0.1 * k as f64, &pose, &[seen]);
//! }
//! let target = sighting.confirmed().unwrap();
//! assert!((target.x - 2.0).abs() < 1e-9);
//! ```

use nalgebra::{Isometry2, Point2, Vector2};

use super::approach::Detection;

/// Tuning of the recognition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SightingParams {
    /// Detections that must agree before a sighting is confirmed.
    pub confirmations: usize,
    /// A detection joins a sighting within this distance of its estimate, m, plus
    /// `gate_per_metre` per metre of the detection's distance.
    pub gate: f64,
    /// Growth of the gate with the detection's distance, m per m.
    pub gate_per_metre: f64,
    /// Standard deviation of a detection's distance as a fraction of it (the camera's
    /// distance noise), weighting the detections.
    pub distance_sigma_fraction: f64,
    /// Least standard deviation of a detection's position, m (pose and bearing noise).
    pub min_sigma: f64,
    /// A tentative sighting (not yet confirmed) not detected again within this time is
    /// dropped, s: spurious detections, rare and scattered, do not pile up into one.
    pub confirm_window: f64,
    /// A confirmed sighting not detected for this long is forgotten, s.
    pub forget_after: f64,
}

impl Default for SightingParams {
    /// Three agreeing detections within 0.3 m plus 0.2 m per metre, each within a second of
    /// the last; 10 % distance noise, 5 cm least; forgotten after 10 s unseen.
    fn default() -> Self {
        Self {
            confirmations: 3,
            gate: 0.3,
            gate_per_metre: 0.2,
            distance_sigma_fraction: 0.1,
            min_sigma: 0.05,
            confirm_window: 1.0,
            forget_after: 10.0,
        }
    }
}

/// One tentative or confirmed sighting.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Track {
    weighted: Vector2<f64>,
    weight: f64,
    count: usize,
    last_seen: f64,
}

impl Track {
    fn estimate(&self) -> Point2<f64> {
        Point2::from(self.weighted / self.weight)
    }
}

/// The sightings of one target kind; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetSighting {
    params: SightingParams,
    tracks: Vec<Track>,
}

impl TargetSighting {
    /// No sighting yet.
    pub fn new(params: SightingParams) -> Self {
        Self {
            params,
            tracks: Vec::new(),
        }
    }

    /// Takes the target detections of one camera frame taken at time `now` (s) from `pose`
    /// (world frame), forgetting sightings unseen for too long first.
    pub fn update(&mut self, now: f64, pose: &Isometry2<f64>, detections: &[Detection]) {
        let p = self.params;
        self.tracks.retain(|t| {
            let keep = if t.count >= p.confirmations {
                p.forget_after
            } else {
                p.confirm_window
            };
            now - t.last_seen <= keep
        });
        for d in detections {
            if !(d.distance.is_finite() && d.bearing.is_finite() && d.distance >= 0.0) {
                continue;
            }
            let at = pose * Point2::new(d.distance * d.bearing.cos(), d.distance * d.bearing.sin());
            let sigma = (p.distance_sigma_fraction * d.distance).max(p.min_sigma);
            let weight = 1.0 / (sigma * sigma);
            let gate = p.gate + p.gate_per_metre * d.distance;
            let nearest = self
                .tracks
                .iter_mut()
                .map(|t| (nalgebra::distance(&t.estimate(), &at), t))
                .filter(|(distance, _)| *distance <= gate)
                .min_by(|a, b| a.0.total_cmp(&b.0));
            match nearest {
                Some((_, track)) => {
                    track.weighted += at.coords * weight;
                    track.weight += weight;
                    track.count += 1;
                    track.last_seen = now;
                }
                None => self.tracks.push(Track {
                    weighted: at.coords * weight,
                    weight,
                    count: 1,
                    last_seen: now,
                }),
            }
        }
    }

    /// The confirmed sighting's position (world frame): of several, the one with the most
    /// detections.
    pub fn confirmed(&self) -> Option<Point2<f64>> {
        self.tracks
            .iter()
            .filter(|t| t.count >= self.params.confirmations)
            .max_by_key(|t| t.count)
            .map(Track::estimate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::TAU;

    fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
        let u: f64 = 1.0 - rng.random::<f64>();
        let v: f64 = rng.random();
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }

    /// A detection of `q` from `pose` with 10 % distance noise and 0.02 rad bearing noise.
    fn detect(pose: &Isometry2<f64>, q: &Point2<f64>, rng: &mut ChaCha8Rng) -> Detection {
        let local = pose.inverse_transform_point(q);
        Detection {
            bearing: local.y.atan2(local.x) + 0.02 * gaussian(rng),
            distance: local.coords.norm() * (1.0 + 0.1 * gaussian(rng)),
        }
    }

    #[test]
    fn spurious_detections_never_confirm_and_near_detections_refine_the_estimate() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut s = TargetSighting::new(SightingParams::default());
        let pose = Isometry2::new(Vector2::zeros(), 0.0);
        // A spurious detection every 1.5 s (15 times the camera's rate), each somewhere
        // else in its view.
        for k in 0..20 {
            let fake = Detection {
                bearing: rng.random_range(-0.78..0.78),
                distance: rng.random_range(0.0..6.0),
            };
            s.update(1.5 * k as f64, &pose, &[fake]);
        }
        assert_eq!(
            s.confirmed(),
            None,
            "spurious detections confirmed a target"
        );
        // A real target 5 m away, seen from afar, then from 1 m as the robot closes in.
        let q = Point2::new(5.0, 1.0);
        for k in 0..3 {
            s.update(30.0 + 0.1 * k as f64, &pose, &[detect(&pose, &q, &mut rng)]);
        }
        let far = s.confirmed().expect("confirmed after three detections");
        let near_pose = Isometry2::new(Vector2::new(4.0, 1.0), 0.0);
        for k in 0..10 {
            s.update(
                11.0 + 0.1 * k as f64,
                &near_pose,
                &[detect(&near_pose, &q, &mut rng)],
            );
        }
        let near = s.confirmed().unwrap();
        assert!(nalgebra::distance(&near, &q) < 0.1, "{near}");
        assert!(nalgebra::distance(&near, &q) < nalgebra::distance(&far, &q) + 0.05);
    }

    #[test]
    fn unseen_sightings_are_forgotten() {
        let mut s = TargetSighting::new(SightingParams::default());
        let pose = Isometry2::new(Vector2::zeros(), 0.0);
        let d = Detection {
            bearing: 0.2,
            distance: 1.0,
        };
        for k in 0..3 {
            s.update(k as f64, &pose, &[d]);
        }
        assert!(s.confirmed().is_some());
        s.update(12.0, &pose, &[]);
        assert!(s.confirmed().is_some(), "seen 10 s ago: kept");
        s.update(12.1, &pose, &[]);
        assert_eq!(s.confirmed(), None);
        // A broken detection is ignored.
        let nan = Detection {
            bearing: f64::NAN,
            distance: 1.0,
        };
        s.update(13.0, &pose, &[nan, nan, nan]);
        assert_eq!(s.confirmed(), None);
    }
}
