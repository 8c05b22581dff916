//! Laser obstacle detection on a known map: the nearest object the map does not explain (a
//! person, a moving obstacle), from any side, when it comes within a trigger distance, and
//! blindness when the scan holds too few usable beams to tell. Returns the known walls
//! explain are ignored, so a robot passing a door jamb or running along a wall is not
//! alarmed: walls are the path planner's business, things that move are this detector's.
//!
//! The comparison with the map is the [`Tracker`]'s. The detector has hysteresis: once
//! triggered it holds until the object is farther than a release distance, so a reaction
//! is not dropped and restarted while the object hovers around the trigger distance.
//!
//! ```
//! use nalgebra::{Isometry2, Vector2};
//! use planning::skills::hazard::{HazardDetector, HazardParams};
//! use planning::skills::scan::LaserScan;
//! use planning::skills::tracking::{Tracker, TrackerParams};
//! use planning::solvers::raycast::WallMap;
//!
//! let tracker = Tracker::new(WallMap::new(&[], 0.1), TrackerParams::default());
//! let mut detector = HazardDetector::new(tracker, HazardParams::default());
//! let blind = LaserScan {
//!     angle_min: -3.14,
//!     angle_increment: 0.0174,
//!     range_min: 0.1,
//!     range_max: 8.0,
//!     ranges: vec![f64::NAN; 360],
//! };
//! assert!(detector.detect(&blind, &Isometry2::new(Vector2::zeros(), 0.0)).is_some());
//! ```

use nalgebra::{Isometry2, Point2};

use super::scan::LaserScan;
use super::tracking::Tracker;

/// Tuning of the detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HazardParams {
    /// An unexplained object whose nearest return is nearer than this triggers, m.
    pub trigger_distance: f64,
    /// A triggered detection holds until the nearest unexplained object is farther than
    /// this, m (at least `trigger_distance`).
    pub release_distance: f64,
    /// A scan with fewer usable beams than this fraction of its beams is blind.
    pub min_usable_fraction: f64,
}

impl Default for HazardParams {
    /// Trigger at 0.8 m, release at 1.1 m, blind below half the beams.
    fn default() -> Self {
        Self {
            trigger_distance: 0.8,
            release_distance: 1.1,
            min_usable_fraction: 0.5,
        }
    }
}

/// What the detector found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Hazard {
    /// The scan is unusable (a laser dropout): nothing can be told about the surroundings.
    Blind,
    /// An object the map does not explain is near.
    Obstacle {
        /// Its direction in the robot frame, rad, in (-pi, pi].
        bearing: f64,
        /// Range of its nearest return from the scanner, m.
        range: f64,
        /// Where it is, world frame (the mean of its returns).
        position: Point2<f64>,
    },
}

/// Detects near unexplained objects and blindness; see the module docs.
#[derive(Debug, Clone)]
pub struct HazardDetector {
    tracker: Tracker,
    params: HazardParams,
    engaged: bool,
}

impl HazardDetector {
    /// A detector comparing scans with the tracker's map.
    pub fn new(tracker: Tracker, params: HazardParams) -> Self {
        Self {
            tracker,
            params,
            engaged: false,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &HazardParams {
        &self.params
    }

    /// The hazard in `scan` taken from `pose` (world frame), if any: blindness first, else
    /// the nearest unexplained object when it is within the trigger distance (within the
    /// release distance while a detection holds).
    pub fn detect(&mut self, scan: &LaserScan, pose: &Isometry2<f64>) -> Option<Hazard> {
        let usable = scan.beams().count() as f64;
        if usable < self.params.min_usable_fraction * scan.ranges.len() as f64 {
            self.engaged = false;
            return Some(Hazard::Blind);
        }
        let limit = if self.engaged {
            self.params
                .release_distance
                .max(self.params.trigger_distance)
        } else {
            self.params.trigger_distance
        };
        let nearest = self
            .tracker
            .update(scan, pose)
            .iter()
            .filter(|c| c.range < limit)
            .min_by(|a, b| a.range.total_cmp(&b.range))
            .map(|c| Hazard::Obstacle {
                bearing: c.bearing,
                range: c.range,
                position: c.position,
            });
        self.engaged = nearest.is_some();
        nearest
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::tracking::TrackerParams;
    use crate::solvers::geometry::Segment;
    use crate::solvers::raycast::{WallMap, ray_circle};
    use nalgebra::Vector2;
    use std::f64::consts::{PI, TAU};

    /// A 2 m wide corridor along x, walls at y = 0 and y = 2.
    fn walls() -> WallMap {
        WallMap::new(
            &[
                Segment::new(Point2::new(-10.0, 0.0), Point2::new(10.0, 0.0)),
                Segment::new(Point2::new(-10.0, 2.0), Point2::new(10.0, 2.0)),
            ],
            0.1,
        )
    }

    /// A noiseless 360-beam scan from `pose` of the corridor and discs of radius 0.25.
    fn scan(pose: &Isometry2<f64>, discs: &[Point2<f64>]) -> LaserScan {
        let map = walls();
        let origin = Point2::from(pose.translation.vector);
        let ranges = (0..360)
            .map(|i| {
                let a = pose.rotation.angle() - PI + TAU / 360.0 * i as f64;
                let dir = Vector2::new(a.cos(), a.sin());
                discs
                    .iter()
                    .filter_map(|c| ray_circle(&origin, &dir, c, 0.25))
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

    fn detector() -> HazardDetector {
        HazardDetector::new(
            Tracker::new(walls(), TrackerParams::default()),
            HazardParams::default(),
        )
    }

    #[test]
    fn walls_never_trigger_objects_do_from_any_side_with_hysteresis() {
        let mut d = detector();
        // Close to a wall (0.3 m from its surface): no hazard.
        let pose = Isometry2::new(Vector2::new(0.0, 0.35), 0.0);
        assert_eq!(d.detect(&scan(&pose, &[]), &pose), None);
        // A disc behind the robot, 0.7 m from the scanner to its surface: a hazard behind.
        let pose = Isometry2::new(Vector2::new(0.0, 1.0), 0.0);
        let disc = Point2::new(-0.95, 1.0);
        let Some(Hazard::Obstacle {
            bearing,
            range,
            position,
        }) = d.detect(&scan(&pose, &[disc]), &pose)
        else {
            panic!("the disc behind should trigger")
        };
        assert!((bearing.abs() - PI).abs() < 0.05, "{bearing}");
        assert!((range - 0.7).abs() < 0.02, "{range}");
        assert!(nalgebra::distance(&position, &disc) < 0.25);
        // Moving away to 1.0 m: still held (release at 1.1 m); at 1.2 m released, and at
        // 1.0 m again not triggered (trigger at 0.8 m).
        let held = Point2::new(-1.25, 1.0);
        assert!(d.detect(&scan(&pose, &[held]), &pose).is_some());
        let gone = Point2::new(-1.45, 1.0);
        assert_eq!(d.detect(&scan(&pose, &[gone]), &pose), None);
        assert_eq!(d.detect(&scan(&pose, &[held]), &pose), None);
        // Two discs: the nearer one, on the left.
        let left = Point2::new(0.0, 1.7);
        let Some(Hazard::Obstacle { bearing, .. }) = d.detect(&scan(&pose, &[left, disc]), &pose)
        else {
            panic!("should trigger")
        };
        assert!((bearing - PI / 2.0).abs() < 0.05, "{bearing}");
    }

    #[test]
    fn a_dropout_burst_is_blindness() {
        let mut d = detector();
        let pose = Isometry2::new(Vector2::new(0.0, 1.0), 0.0);
        let mut s = scan(&pose, &[]);
        // Every other beam dropped: still usable; three in four: blind.
        for i in (0..360).step_by(2) {
            s.ranges[i] = f64::NAN;
        }
        assert_eq!(d.detect(&s, &pose), None);
        for i in (1..360).step_by(4) {
            s.ranges[i] = f64::NAN;
        }
        assert_eq!(d.detect(&s, &pose), Some(Hazard::Blind));
    }
}
