//! Where is the target? Finds moving objects in a laser scan as the returns a known map does
//! not explain: the scan is compared with the ranges the map's walls predict from the robot's
//! pose, and the beams that stop clearly short of the walls are grouped into clusters, each
//! reported as a candidate with its bearing, range and extent.
//!
//! Build a [`Tracker`] once from the map ([`WallMap`]) and [`TrackerParams`] (derive them
//! from the sensors' noise with [`TrackerParams::from_noise`]), then call
//! [`Tracker::update`] with every scan and the pose estimate taken at the scan's time. The
//! tracker keeps its buffers between calls, so an update allocates nothing once the buffers
//! have grown to the scan's size.

use nalgebra::{Isometry2, Point2, Vector2};

use super::angles::{heading, wrap_angle};
use super::scan::LaserScan;
use crate::solvers::raycast::WallMap;

/// Noise of the sensors the tracker's tolerances are derived from (standard deviations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorNoise {
    /// Range noise of one laser beam, m.
    pub range_sigma: f64,
    /// Position noise of the pose estimate, per axis, m.
    pub position_sigma: f64,
    /// Heading noise of the pose estimate, rad.
    pub heading_sigma: f64,
}

impl Default for SensorNoise {
    /// The default simulated robot's: 1 cm range noise, 3 cm and 0.02 rad pose noise.
    fn default() -> Self {
        Self {
            range_sigma: 0.01,
            position_sigma: 0.03,
            heading_sigma: 0.02,
        }
    }
}

/// The tracker's tolerances and cluster rules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerParams {
    /// A return is explained by the map when it is within this of the range the map predicts
    /// for a beam within `heading_tolerance` of it, m.
    pub range_tolerance: f64,
    /// Heading uncertainty, rad: a return is compared with the predictions of every beam
    /// within this angle of it, and the wall distance below grows by this much per metre of
    /// range.
    pub heading_tolerance: f64,
    /// A return is unexplained only if its end point lies farther than this (plus the range
    /// times `heading_tolerance`) from every wall surface, m.
    pub wall_tolerance: f64,
    /// Consecutive unexplained returns whose ranges differ by at most this belong to one
    /// object, m.
    pub join_distance: f64,
    /// Up to this many unusable beams (dropouts) inside an object do not split it.
    pub max_gap: usize,
    /// Objects seen by fewer beams than this are taken for noise.
    pub min_beams: usize,
}

impl TrackerParams {
    /// Tolerances from the sensors' noise: 5 range sigmas plus 3 position sigmas for the
    /// range and wall tolerances, 3 heading sigmas for the heading. The cluster rules depend
    /// on the objects, not the noise, and suit a disc of 0.2 m radius seen by one-degree
    /// beams: neighbouring returns join while their ranges differ by at most 0.25 m (the
    /// disc's visible face is 0.2 m deep, so one disc stays one object while a disc in front
    /// of another stands apart), a gap of up to 2 dropped beams is bridged, and an object
    /// needs 2 beams (such a disc subtends 2.9 beams at 8 m).
    pub fn from_noise(noise: &SensorNoise) -> Self {
        let distance = 5.0 * noise.range_sigma + 3.0 * noise.position_sigma;
        Self {
            range_tolerance: distance,
            heading_tolerance: 3.0 * noise.heading_sigma,
            wall_tolerance: distance,
            join_distance: 0.25,
            max_gap: 2,
            min_beams: 2,
        }
    }
}

impl Default for TrackerParams {
    /// [`TrackerParams::from_noise`] of the default [`SensorNoise`].
    fn default() -> Self {
        Self::from_noise(&SensorNoise::default())
    }
}

/// One object the map does not explain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Direction of the middle of the object in the robot frame, rad, in (-pi, pi].
    pub bearing: f64,
    /// Range of its nearest return, m (the near face, not the centre).
    pub range: f64,
    /// Distance between the end points of its first and last beams, m: a rough width, so a
    /// consumer can tell a target from a long stretch of unmapped wall.
    pub width: f64,
    /// Number of beams that saw it.
    pub beams: usize,
    /// Mean of its returns' end points in the world frame, m.
    pub position: Point2<f64>,
}

/// What one beam says.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mark {
    /// A return the map does not explain.
    Object,
    /// A dropout or a reading below the minimum range: says nothing.
    Unknown,
    /// A return the map explains, or no return.
    Background,
}

/// A cluster being grown, in unrolled beam indices.
#[derive(Debug, Clone, Copy)]
struct Open {
    first: usize,
    last: usize,
    beams: usize,
    nearest: f64,
    last_range: f64,
    gap: usize,
    sum: Vector2<f64>,
}

/// Finds candidate moving objects in scans against a known map; see the module docs.
#[derive(Debug, Clone)]
pub struct Tracker {
    map: WallMap,
    params: TrackerParams,
    predicted: Vec<f64>,
    /// The predicted scan's ray directions, which are the last scan's beam directions
    /// (world frame) bit for bit.
    directions: Vec<Vector2<f64>>,
    marks: Vec<Mark>,
    candidates: Vec<Candidate>,
}

impl Tracker {
    /// A tracker for this map.
    pub fn new(map: WallMap, params: TrackerParams) -> Self {
        Self {
            map,
            params,
            predicted: Vec::new(),
            directions: Vec::new(),
            marks: Vec::new(),
            candidates: Vec::new(),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &TrackerParams {
        &self.params
    }

    /// The candidates in `scan` taken from `pose` (world frame), in beam order (a full-circle
    /// scan's object across its first and last beams is one candidate).
    pub fn update(&mut self, scan: &LaserScan, pose: &Isometry2<f64>) -> &[Candidate] {
        let origin = Point2::from(pose.translation.vector);
        let yaw = heading(pose);
        let n = scan.ranges.len();
        let inc = scan.angle_increment;
        self.map.cast_fan(
            &origin,
            yaw + scan.angle_min,
            inc,
            n,
            scan.range_max,
            &mut self.predicted,
            &mut self.directions,
        );
        let full = n > 0 && n as f64 * inc.abs() >= std::f64::consts::TAU - 1e-9;
        let window = if inc == 0.0 {
            0
        } else {
            ((self.params.heading_tolerance / inc.abs()).ceil() as usize).min(n / 2)
        };
        self.marks.clear();
        for (i, &r) in scan.ranges.iter().enumerate() {
            let mark = if r.is_nan() || r < scan.range_min {
                Mark::Unknown
            } else if r >= scan.range_max {
                Mark::Background
            } else {
                // The fan's direction of ray i is the cosine and sine of this beam's
                // angle, `yaw + angle_min + inc * i`, computed the same way.
                let end = origin + self.directions[i] * r;
                let clear = self.params.wall_tolerance + r * self.params.heading_tolerance;
                if self.unexplained(i, r, window, full) && self.map.distance_to(&end) > clear {
                    Mark::Object
                } else {
                    Mark::Background
                }
            };
            self.marks.push(mark);
        }
        self.cluster(scan, &origin, full);
        &self.candidates
    }

    /// Whether the return `r` of beam `i` matches none of the predictions within `window`
    /// beams of it and is shorter than one of them. A return longer than every prediction
    /// is a gap in the map, not an object.
    fn unexplained(&self, i: usize, r: f64, window: usize, full: bool) -> bool {
        let n = self.predicted.len();
        let (lo, hi) = if full {
            (i + n - window, i + n + window + 1)
        } else {
            (i.saturating_sub(window), (i + window + 1).min(n))
        };
        let tolerance = self.params.range_tolerance;
        let mut shorter = false;
        for j in lo..hi {
            let predicted = self.predicted[j % n];
            if (r - predicted).abs() <= tolerance {
                return false;
            }
            shorter |= r < predicted;
        }
        shorter
    }

    fn cluster(&mut self, scan: &LaserScan, origin: &Point2<f64>, full: bool) {
        self.candidates.clear();
        let n = self.marks.len();
        // A full circle is walked from just after a background beam, so no object is cut in
        // two at the seam.
        let start = if full {
            self.marks
                .iter()
                .position(|&m| m == Mark::Background)
                .map_or(0, |b| b + 1)
        } else {
            0
        };
        let mut open: Option<Open> = None;
        for k in start..start + n {
            let i = k % n;
            match self.marks[i] {
                Mark::Background => self.close(&mut open, scan, origin),
                Mark::Unknown => {
                    if let Some(o) = open.as_mut() {
                        o.gap += 1;
                    }
                }
                Mark::Object => {
                    let r = scan.ranges[i];
                    let end = self.directions[i] * r;
                    let joins = open.as_ref().is_some_and(|o| {
                        o.gap <= self.params.max_gap
                            && (r - o.last_range).abs() <= self.params.join_distance
                    });
                    if joins {
                        let o = open.as_mut().expect("joins only an open cluster");
                        o.last = k;
                        o.beams += 1;
                        o.nearest = o.nearest.min(r);
                        o.last_range = r;
                        o.gap = 0;
                        o.sum += end;
                    } else {
                        self.close(&mut open, scan, origin);
                        open = Some(Open {
                            first: k,
                            last: k,
                            beams: 1,
                            nearest: r,
                            last_range: r,
                            gap: 0,
                            sum: end,
                        });
                    }
                }
            }
        }
        self.close(&mut open, scan, origin);
    }

    fn close(&mut self, open: &mut Option<Open>, scan: &LaserScan, origin: &Point2<f64>) {
        let Some(o) = open.take() else { return };
        if o.beams < self.params.min_beams {
            return;
        }
        let n = scan.ranges.len();
        let end = |k: usize| {
            let i = k % n;
            self.directions[i] * scan.ranges[i]
        };
        let middle = (o.first + o.last) as f64 / 2.0;
        self.candidates.push(Candidate {
            bearing: wrap_angle(scan.angle_min + scan.angle_increment * middle),
            range: o.nearest,
            width: (end(o.last) - end(o.first)).norm(),
            beams: o.beams,
            position: origin + o.sum / o.beams as f64,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solvers::geometry::Segment;
    use crate::solvers::raycast::ray_circle;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::{PI, TAU};

    const RADIUS: f64 = 0.2;
    const THICKNESS: f64 = 0.1;

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    /// A 10 m x 8 m room split at x = 6 by a wall with a 1.2 m door at y = 3.4 .. 4.6.
    fn map() -> WallMap {
        let walls = [
            Segment::new(p(0.0, 0.0), p(10.0, 0.0)),
            Segment::new(p(10.0, 0.0), p(10.0, 8.0)),
            Segment::new(p(10.0, 8.0), p(0.0, 8.0)),
            Segment::new(p(0.0, 8.0), p(0.0, 0.0)),
            Segment::new(p(6.0, 0.0), p(6.0, 3.4)),
            Segment::new(p(6.0, 4.6), p(6.0, 8.0)),
        ];
        WallMap::new(&walls, THICKNESS)
    }

    fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
        let u: f64 = 1.0 - rng.random::<f64>();
        let v: f64 = rng.random();
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }

    /// A 360-beam full-circle scan as the simulator takes it: walls and target discs, 1 cm
    /// range noise, `dropout` NaN beams; and the noisy pose estimate it is read with.
    fn synth(
        truth: &Isometry2<f64>,
        targets: &[Point2<f64>],
        dropout: f64,
        rng: &mut ChaCha8Rng,
    ) -> (LaserScan, Isometry2<f64>) {
        let walls = map();
        let noise = SensorNoise::default();
        let (beams, range_min, range_max) = (360, 0.12, 8.0);
        let origin = Point2::from(truth.translation.vector);
        let mut ranges = Vec::with_capacity(beams);
        for i in 0..beams {
            let a = heading(truth) - PI + TAU / beams as f64 * i as f64;
            let dir = Vector2::new(a.cos(), a.sin());
            let hit = targets
                .iter()
                .filter_map(|c| ray_circle(&origin, &dir, c, RADIUS))
                .chain(walls.cast(&origin, a, f64::INFINITY))
                .fold(f64::INFINITY, f64::min);
            let r = hit + noise.range_sigma * gaussian(rng);
            let dropped = rng.random_bool(dropout);
            ranges.push(if dropped {
                f64::NAN
            } else if hit > range_max {
                f64::INFINITY
            } else {
                r.clamp(range_min, range_max)
            });
        }
        let estimate = Isometry2::new(
            truth.translation.vector
                + Vector2::new(gaussian(rng), gaussian(rng)) * noise.position_sigma,
            heading(truth) + gaussian(rng) * noise.heading_sigma,
        );
        let scan = LaserScan {
            angle_min: -PI,
            angle_increment: TAU / beams as f64,
            range_min,
            range_max,
            ranges,
        };
        (scan, estimate)
    }

    fn bearing_to(pose: &Isometry2<f64>, q: &Point2<f64>) -> f64 {
        let d = q - Point2::from(pose.translation.vector);
        wrap_angle(d.y.atan2(d.x) - heading(pose))
    }

    /// The candidate a target at `q` should produce: bearing within 2 degrees plus the
    /// target's angular radius, near face within 0.1 m of its true distance.
    fn matches(c: &Candidate, truth: &Isometry2<f64>, q: &Point2<f64>) -> bool {
        let d = (q - Point2::from(truth.translation.vector)).norm();
        let half = (RADIUS / d).asin();
        wrap_angle(c.bearing - bearing_to(truth, q)).abs() <= half + 2f64.to_radians()
            && (c.range - (d - RADIUS)).abs() < 0.1
            && c.width <= 2.0 * RADIUS + 0.1
    }

    fn tracker() -> Tracker {
        Tracker::new(map(), TrackerParams::default())
    }

    #[test]
    fn target_in_the_open_is_one_candidate_in_its_direction() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut tracker = tracker();
        for frame in 0..30 {
            let truth = Isometry2::new(Vector2::new(1.5, 2.0 + 0.1 * frame as f64), 0.3);
            let q = p(2.0 + 0.1 * frame as f64, 6.0);
            let (scan, estimate) = synth(&truth, &[q], 0.01, &mut rng);
            let found = tracker.update(&scan, &estimate);
            assert_eq!(found.len(), 1, "frame {frame}: {found:?}");
            assert!(matches(&found[0], &truth, &q), "frame {frame}: {found:?}");
            assert!((found[0].position - q).norm() < 0.35, "{found:?}");
        }
    }

    #[test]
    fn partly_occluded_target_is_seen_by_fewer_beams() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut tracker = tracker();
        let truth = Isometry2::new(Vector2::new(4.5, 4.0), 0.0);
        // Half behind the door's jamb, whose corner is at (5.95, 4.55): the line of sight
        // past the corner reaches y = 5.14 at x = 7.5. The same target in the open is as far.
        let q = p(7.5, 4.0 + 3.0 * 0.55 / 1.45);
        let open_q = p(1.5, q.y);
        let mut partial = 0;
        for frame in 0..30 {
            let (scan, estimate) = synth(&truth, &[q], 0.01, &mut rng);
            let found = tracker.update(&scan, &estimate).to_vec();
            assert!(found.len() <= 1, "frame {frame}: {found:?}");
            let (scan, estimate) = synth(&truth, &[open_q], 0.01, &mut rng);
            let full = tracker.update(&scan, &estimate)[0].beams;
            if let Some(c) = found.first() {
                assert!(matches(c, &truth, &q), "frame {frame}: {c:?}");
                assert!(c.beams < full, "frame {frame}: {c:?} of {full} beams");
                partial += 1;
            }
        }
        assert!(
            partial >= 25,
            "the visible half is found on {partial} of 30 frames"
        );
        // Wholly behind the wall: nothing.
        let hidden = p(7.0, 2.0);
        for _ in 0..30 {
            let (scan, estimate) = synth(&truth, &[hidden], 0.01, &mut rng);
            assert_eq!(tracker.update(&scan, &estimate), &[]);
        }
    }

    #[test]
    fn no_target_gives_no_candidate_despite_noise() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut tracker = tracker();
        for frame in 0..200 {
            let x = 0.5 + 9.0 * rng.random::<f64>();
            let x = if (5.6..6.4).contains(&x) { 5.0 } else { x };
            let y = 0.5 + 7.0 * rng.random::<f64>();
            let truth = Isometry2::new(Vector2::new(x, y), rng.random::<f64>() * TAU);
            let (scan, estimate) = synth(&truth, &[], 0.01, &mut rng);
            let found = tracker.update(&scan, &estimate);
            assert_eq!(found, &[], "frame {frame} at ({x:.2}, {y:.2})");
        }
    }

    #[test]
    fn two_targets_are_two_candidates() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let mut tracker = tracker();
        let truth = Isometry2::new(Vector2::new(2.0, 2.0), 1.0);
        let (a, b) = (p(4.0, 5.0), p(1.0, 6.5));
        for frame in 0..30 {
            let (scan, estimate) = synth(&truth, &[a, b], 0.01, &mut rng);
            let found = tracker.update(&scan, &estimate);
            assert_eq!(found.len(), 2, "frame {frame}: {found:?}");
            for q in [a, b] {
                assert!(
                    found.iter().any(|c| matches(c, &truth, &q)),
                    "frame {frame}: {q} not in {found:?}"
                );
            }
        }
    }

    #[test]
    fn target_across_the_scan_seam_is_one_candidate() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut tracker = tracker();
        let truth = Isometry2::new(Vector2::new(5.0, 4.0), 0.0);
        let q = p(3.0, 4.0);
        for _ in 0..20 {
            let (scan, estimate) = synth(&truth, &[q], 0.01, &mut rng);
            let found = tracker.update(&scan, &estimate);
            assert_eq!(found.len(), 1, "{found:?}");
            assert!(matches(&found[0], &truth, &q), "{found:?}");
            assert!(found[0].beams >= 10, "{found:?}");
        }
    }

    #[test]
    fn dropped_beams_are_bridged_and_say_nothing() {
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        let mut tracker = tracker();
        let truth = Isometry2::new(Vector2::new(1.5, 4.0), 0.0);
        let q = p(3.0, 4.5);
        let mut found_frames = 0;
        for _ in 0..50 {
            let (scan, estimate) = synth(&truth, &[q], 0.1, &mut rng);
            let found = tracker.update(&scan, &estimate);
            assert!(found.len() <= 1, "{found:?}");
            if let Some(c) = found.first() {
                assert!(matches(c, &truth, &q), "{c:?}");
                found_frames += 1;
            }
        }
        assert!(found_frames >= 48, "found on {found_frames} of 50 frames");
        // Every other beam of the target dropped: still one object.
        let (mut scan, estimate) = synth(&truth, &[q], 0.0, &mut rng);
        let before = tracker.update(&scan, &estimate).to_vec();
        assert_eq!(before.len(), 1);
        let centre = ((before[0].bearing + PI) / scan.angle_increment).round() as usize;
        for i in (centre - 6..=centre + 6).step_by(2) {
            scan.ranges[i] = f64::NAN;
        }
        let after = tracker.update(&scan, &estimate);
        assert_eq!(after.len(), 1, "{after:?}");
        assert!(after[0].beams < before[0].beams);
        assert!(matches(&after[0], &truth, &q), "{after:?}");
        // A whole-scan dropout, and a scan of no returns: nothing.
        scan.ranges.fill(f64::NAN);
        assert_eq!(tracker.update(&scan, &estimate), &[]);
        scan.ranges.fill(f64::INFINITY);
        assert_eq!(tracker.update(&scan, &estimate), &[]);
    }

    #[test]
    fn tolerances_follow_the_noise() {
        let quiet = TrackerParams::from_noise(&SensorNoise {
            range_sigma: 0.0,
            position_sigma: 0.0,
            heading_sigma: 0.0,
        });
        assert_eq!(quiet.range_tolerance, 0.0);
        let default = TrackerParams::default();
        assert!((default.range_tolerance - 0.14).abs() < 1e-12);
        assert!((default.heading_tolerance - 0.06).abs() < 1e-12);
    }
}
