//! The simulator's model parameters as data: robot limits, sensor rates, laser and camera
//! noise, detection probability by distance, odometry and localization noise, and the
//! target's evasion policy. Task domain models are built from these same numbers
//! ([`ModelParams::to_json`] exports them).

use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// Every parameter of the simulated robot, its sensors and the target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelParams {
    /// Physics step rate, Hz (the fixed time step is its inverse).
    pub physics_rate: f64,
    /// The one control rate of every approach, Hz.
    pub control_rate: f64,
    /// The differential-drive robot.
    pub robot: RobotParams,
    /// The sensors' sampling rates.
    pub rates: SensorRates,
    /// The laser scanner.
    pub laser: LaserParams,
    /// The camera and its detector.
    pub camera: CameraParams,
    /// Wheel odometry noise.
    pub odometry: OdometryParams,
    /// Pose estimate (localization) noise.
    pub localization: LocalizationParams,
    /// The moving target and its evasion policy.
    pub target: TargetParams,
}

/// The differential-drive disc robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotParams {
    /// Disc radius, metres.
    pub radius: f64,
    /// Largest forward speed (either direction), m/s.
    pub max_speed: f64,
    /// Largest turn rate, rad/s.
    pub max_turn_rate: f64,
    /// Largest linear acceleration, m/s^2.
    pub max_acceleration: f64,
    /// Largest angular acceleration, rad/s^2.
    pub max_angular_acceleration: f64,
}

/// Sampling rates of the sensors, Hz; each must divide the physics rate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorRates {
    /// Laser scans per second.
    pub laser: f64,
    /// Camera frames per second.
    pub camera: f64,
    /// Odometry samples per second.
    pub odometry: f64,
    /// Pose estimates per second.
    pub pose: f64,
}

/// The 2D laser scanner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaserParams {
    /// Number of beams.
    pub beams: usize,
    /// Field of view, radians, centred on the robot's heading (2 pi for a full circle).
    pub field_of_view: f64,
    /// Shortest valid range, metres.
    pub range_min: f64,
    /// Longest range, metres.
    pub range_max: f64,
    /// Standard deviation of the Gaussian range noise, metres.
    pub noise_sigma: f64,
    /// Probability that a beam drops out (reports NaN).
    pub dropout_probability: f64,
}

/// The camera and its object detector. An object is visible when it lies within `range`,
/// inside the field of view and not occluded by a wall; a visible object is detected with
/// [`CameraParams::detection_probability`] and then recognized correctly with
/// [`CameraParams::recognition_probability`] (otherwise it is labelled `unknown_label`).
///
/// The two `look_alike` kinds (the target and its decoy) are confused when both are in the
/// world: a detection of either carries the other's label with
/// [`CameraParams::confusion_probability`], and otherwise is recognized as above; see
/// [`CameraParams::look_alike_labels`]. In worlds holding at most one of the two kinds the
/// labels are the object's own or `unknown_label` only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraParams {
    /// Horizontal field of view, radians, centred on the heading.
    pub field_of_view: f64,
    /// Longest detection distance, metres.
    pub range: f64,
    /// Up to this distance the detection and recognition probabilities are at their near values.
    pub near_distance: f64,
    /// Detection probability at or below `near_distance`.
    pub detection_near: f64,
    /// Detection probability at `range` (linear in between).
    pub detection_far: f64,
    /// Probability of the right label at or below `near_distance`.
    pub recognition_near: f64,
    /// Probability of the right label at `range` (linear in between).
    pub recognition_far: f64,
    /// Label of a detection that was not recognized.
    pub unknown_label: String,
    /// The two object kinds that look alike (the target and its decoy).
    pub look_alike: [String; 2],
    /// Probability that a detection of one look-alike kind carries the other's label, at or
    /// below `near_distance`.
    pub confusion_near: f64,
    /// Probability of the look-alike confusion at `range` (linear in between).
    pub confusion_far: f64,
    /// Probability per frame of one spurious detection labelled `false_positive_label`.
    pub false_positive_rate: f64,
    /// Label of spurious detections.
    pub false_positive_label: String,
    /// Bearing noise standard deviation at distance zero, radians.
    pub bearing_sigma: f64,
    /// Additional bearing noise standard deviation per metre, radians.
    pub bearing_sigma_per_metre: f64,
    /// Distance noise standard deviation as a fraction of the distance.
    pub distance_sigma_fraction: f64,
}

fn interpolate(near: f64, far: f64, near_distance: f64, range: f64, d: f64) -> f64 {
    if d <= near_distance {
        near
    } else if d >= range {
        far
    } else {
        near + (far - near) * (d - near_distance) / (range - near_distance)
    }
}

impl CameraParams {
    /// Probability that a visible object at distance `d` is detected in one frame (zero
    /// beyond the range).
    pub fn detection_probability(&self, d: f64) -> f64 {
        if d > self.range {
            return 0.0;
        }
        interpolate(
            self.detection_near,
            self.detection_far,
            self.near_distance,
            self.range,
            d,
        )
    }

    /// Probability that a detection at distance `d` carries the object's true label.
    pub fn recognition_probability(&self, d: f64) -> f64 {
        interpolate(
            self.recognition_near,
            self.recognition_far,
            self.near_distance,
            self.range,
            d,
        )
    }

    /// Probability that a detection at distance `d` of one look-alike kind carries the
    /// other's label (when both are in the world).
    pub fn confusion_probability(&self, d: f64) -> f64 {
        interpolate(
            self.confusion_near,
            self.confusion_far,
            self.near_distance,
            self.range,
            d,
        )
    }

    /// The other kind of the look-alike pair, if `kind` is one of the two.
    pub fn look_alike_of(&self, kind: &str) -> Option<&str> {
        match &self.look_alike {
            [a, b] if a == kind => Some(b),
            [a, b] if b == kind => Some(a),
            _ => None,
        }
    }

    /// The label distribution of one detection at distance `d` of a look-alike kind in a
    /// world holding both kinds: the other kind's label with the confusion probability `c`,
    /// its own with `(1 - c) r` (`r` the recognition probability), `unknown_label` with the
    /// rest. The detector draws the label with one uniform number `u`: other below `c`, own
    /// below `c + (1 - c) r`, unknown above.
    pub fn look_alike_labels(&self, d: f64) -> LookAlikeLabels {
        let c = self.confusion_probability(d);
        let r = self.recognition_probability(d);
        LookAlikeLabels {
            other: c,
            own: (1.0 - c) * r,
            unknown: (1.0 - c) * (1.0 - r),
        }
    }

    /// Bearing noise standard deviation at distance `d`, radians.
    pub fn bearing_sigma_at(&self, d: f64) -> f64 {
        self.bearing_sigma + self.bearing_sigma_per_metre * d
    }
}

/// The label probabilities of one detection of a look-alike kind (they sum to one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LookAlikeLabels {
    /// The detection carries the object's own kind.
    pub own: f64,
    /// The detection carries the other look-alike kind.
    pub other: f64,
    /// The detection is labelled unknown.
    pub unknown: f64,
}

/// Wheel odometry noise: the measured motion of each step is the true motion scaled by
/// `1 + N(0, sigma)`, plus a heading drift proportional to the distance travelled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OdometryParams {
    /// Relative noise of the travelled distance.
    pub linear_sigma: f64,
    /// Relative noise of the heading change.
    pub angular_sigma: f64,
    /// Heading drift standard deviation per metre travelled, radians.
    pub drift_per_metre: f64,
}

/// Pose estimate noise: the true pose plus independent Gaussian noise per sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LocalizationParams {
    /// Position noise standard deviation per axis, metres.
    pub position_sigma: f64,
    /// Heading noise standard deviation, radians.
    pub heading_sigma: f64,
}

/// The evasive target. Policy: the target sees the robot when it is within `sight_range`
/// with no wall between them. Seeing it, the target flees: among `headings` evenly spaced
/// headings with at least `clearance` metres free ahead, it takes the one that points most
/// directly away from the robot and moves at `flee_speed`. Otherwise it wanders at
/// `wander_speed`, its heading taking a Gaussian random walk of `wander_turn_sigma` rad
/// per square-root second, and turning to the freest heading when blocked.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TargetParams {
    /// Distance within which the target notices the robot, metres.
    pub sight_range: f64,
    /// Speed when fleeing, m/s; below the robot's maximum speed.
    pub flee_speed: f64,
    /// Speed when wandering, m/s.
    pub wander_speed: f64,
    /// Free distance required ahead to take a heading, metres.
    pub clearance: f64,
    /// Number of candidate headings.
    pub headings: usize,
    /// Wander heading random walk, rad per square-root second.
    pub wander_turn_sigma: f64,
    /// The robot catches the target within this centre-to-centre distance, metres.
    pub catch_distance: f64,
}

impl Default for ModelParams {
    fn default() -> Self {
        Self {
            physics_rate: 20.0,
            control_rate: 10.0,
            robot: RobotParams {
                radius: 0.2,
                max_speed: 0.5,
                max_turn_rate: 1.5,
                max_acceleration: 1.0,
                max_angular_acceleration: 3.0,
            },
            rates: SensorRates {
                laser: 10.0,
                camera: 10.0,
                odometry: 20.0,
                pose: 20.0,
            },
            laser: LaserParams {
                beams: 360,
                field_of_view: std::f64::consts::TAU,
                range_min: 0.12,
                range_max: 8.0,
                noise_sigma: 0.01,
                dropout_probability: 0.01,
            },
            camera: CameraParams {
                field_of_view: std::f64::consts::FRAC_PI_2,
                range: 6.0,
                near_distance: 1.5,
                detection_near: 0.95,
                detection_far: 0.3,
                recognition_near: 0.95,
                recognition_far: 0.6,
                unknown_label: "unknown".to_owned(),
                look_alike: ["target".to_owned(), "decoy".to_owned()],
                confusion_near: 0.05,
                confusion_far: 0.3,
                false_positive_rate: 0.01,
                false_positive_label: "target".to_owned(),
                bearing_sigma: 0.01,
                bearing_sigma_per_metre: 0.01,
                distance_sigma_fraction: 0.1,
            },
            odometry: OdometryParams {
                linear_sigma: 0.02,
                angular_sigma: 0.03,
                drift_per_metre: 0.01,
            },
            localization: LocalizationParams {
                position_sigma: 0.03,
                heading_sigma: 0.02,
            },
            target: TargetParams {
                sight_range: 5.0,
                flee_speed: 0.35,
                wander_speed: 0.1,
                clearance: 0.6,
                headings: 16,
                wander_turn_sigma: 0.5,
                catch_distance: 0.6,
            },
        }
    }
}

impl ModelParams {
    /// The fixed physics time step, seconds.
    pub fn dt(&self) -> f64 {
        1.0 / self.physics_rate
    }

    /// Physics steps per control period.
    pub fn steps_per_control(&self) -> u64 {
        (self.physics_rate / self.control_rate).round() as u64
    }

    /// Physics steps between two samples of a sensor running at `rate` Hz.
    pub fn period_steps(&self, rate: f64) -> u64 {
        (self.physics_rate / rate).round().max(1.0) as u64
    }

    /// The parameters as pretty JSON, for task domain models and the report.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("model parameters always serialize")
    }

    /// Checks that the parameters are usable: positive limits, probabilities in `[0, 1]`,
    /// rates that divide the physics rate, a target slower than the robot.
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |m: &str| Err(SimError::Config(m.to_owned()));
        let positive = [
            ("physics_rate", self.physics_rate),
            ("robot.radius", self.robot.radius),
            ("robot.max_speed", self.robot.max_speed),
            ("robot.max_turn_rate", self.robot.max_turn_rate),
            ("robot.max_acceleration", self.robot.max_acceleration),
            (
                "robot.max_angular_acceleration",
                self.robot.max_angular_acceleration,
            ),
            ("laser.field_of_view", self.laser.field_of_view),
            ("laser.range_max", self.laser.range_max),
            ("camera.field_of_view", self.camera.field_of_view),
            ("camera.range", self.camera.range),
            ("target.sight_range", self.target.sight_range),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return bad(&format!("{name} must be positive, got {v}"));
            }
        }
        let probabilities = [
            ("laser.dropout_probability", self.laser.dropout_probability),
            ("camera.detection_near", self.camera.detection_near),
            ("camera.detection_far", self.camera.detection_far),
            ("camera.recognition_near", self.camera.recognition_near),
            ("camera.recognition_far", self.camera.recognition_far),
            ("camera.confusion_near", self.camera.confusion_near),
            ("camera.confusion_far", self.camera.confusion_far),
            (
                "camera.false_positive_rate",
                self.camera.false_positive_rate,
            ),
        ];
        for (name, p) in probabilities {
            if !(0.0..=1.0).contains(&p) {
                return bad(&format!("{name} must be a probability, got {p}"));
            }
        }
        let rates = [
            ("control_rate", self.control_rate),
            ("rates.laser", self.rates.laser),
            ("rates.camera", self.rates.camera),
            ("rates.odometry", self.rates.odometry),
            ("rates.pose", self.rates.pose),
        ];
        for (name, r) in rates {
            let k = self.physics_rate / r;
            if r.is_nan() || r <= 0.0 || (k - k.round()).abs() > 1e-9 || k < 1.0 {
                return bad(&format!(
                    "{name} ({r} Hz) must divide the physics rate ({} Hz)",
                    self.physics_rate
                ));
            }
        }
        if self.laser.beams == 0 || self.target.headings == 0 {
            return bad("laser.beams and target.headings must be at least 1");
        }
        if self.camera.look_alike[0] == self.camera.look_alike[1] {
            return bad("camera.look_alike must name two different kinds");
        }
        if self.laser.range_min >= self.laser.range_max {
            return bad("laser.range_min must be below laser.range_max");
        }
        if self.target.flee_speed >= self.robot.max_speed
            || self.target.wander_speed >= self.robot.max_speed
        {
            return bad("the target must be slower than the robot");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_round_trip_through_json() {
        let p = ModelParams::default();
        p.validate().unwrap();
        let back: ModelParams = serde_json::from_str(&p.to_json()).unwrap();
        assert_eq!(back, p);
        assert_eq!(p.steps_per_control(), 2);
        assert_eq!(p.period_steps(p.rates.laser), 2);
    }

    #[test]
    fn detection_probability_falls_with_distance() {
        let c = ModelParams::default().camera;
        assert_eq!(c.detection_probability(0.5), c.detection_near);
        assert_eq!(c.detection_probability(c.range), c.detection_far);
        assert_eq!(c.detection_probability(c.range + 0.1), 0.0);
        let mid = c.detection_probability((c.near_distance + c.range) / 2.0);
        assert!((mid - (c.detection_near + c.detection_far) / 2.0).abs() < 1e-12);
    }

    #[test]
    fn the_look_alike_confusion_grows_with_distance() {
        let c = ModelParams::default().camera;
        assert_eq!(c.look_alike_of("decoy"), Some("target"));
        assert_eq!(c.look_alike_of("target"), Some("decoy"));
        assert_eq!(c.look_alike_of("box"), None);
        let near = c.look_alike_labels(1.0);
        let far = c.look_alike_labels(c.range);
        assert!(near.other < far.other);
        assert_eq!(near.other, c.confusion_near);
        assert!((far.own - (1.0 - c.confusion_far) * c.recognition_far).abs() < 1e-12);
        for l in [near, far, c.look_alike_labels(3.7)] {
            assert!((l.own + l.other + l.unknown - 1.0).abs() < 1e-12);
            assert!(l.own > l.other, "the labels stay informative: {l:?}");
        }
        let mut p = ModelParams::default();
        p.camera.look_alike[1] = "target".to_owned();
        assert!(p.validate().is_err());
        let mut p = ModelParams::default();
        p.camera.confusion_far = 1.5;
        assert!(p.validate().is_err());
    }

    #[test]
    fn a_target_faster_than_the_robot_is_rejected() {
        let mut p = ModelParams::default();
        p.target.flee_speed = 0.6;
        assert!(p.validate().is_err());
        let mut p = ModelParams::default();
        p.rates.laser = 7.0;
        assert!(p.validate().is_err());
    }
}
