//! Target approach from a camera detection: steer toward the detection's bearing and close
//! the distance down to a stopping distance.

use super::command::{SpeedLimits, VelocityCommand};

/// Where a camera sees the target, relative to the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detection {
    /// Direction of the target in the robot frame (0 straight ahead, positive to the left), rad.
    pub bearing: f64,
    /// Distance to the target, m.
    pub distance: f64,
}

/// Tuning of the approach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachParams {
    /// The target counts as reached at this distance or nearer, m.
    pub reach_distance: f64,
    /// Forward speed per metre of distance to the target, 1/s.
    pub linear_gain: f64,
    /// Turn rate per radian of bearing, 1/s.
    pub angular_gain: f64,
    /// Beyond this bearing (rad) the robot only turns.
    pub align_angle: f64,
    /// Speed limits.
    pub limits: SpeedLimits,
}

/// What the approach asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ApproachStatus {
    /// Close enough: stop.
    Reached,
    /// Drive with this command.
    Driving(VelocityCommand),
}

/// One approach step toward a detected target: proportional turn toward the bearing,
/// forward speed proportional to the distance (so it does not fade to nothing before the
/// reach distance) and reduced by the cosine of the bearing (none beyond the alignment
/// angle), both clamped to the limits.
pub fn approach(detection: &Detection, params: &ApproachParams) -> ApproachStatus {
    if detection.distance <= params.reach_distance {
        return ApproachStatus::Reached;
    }
    let angular = params.angular_gain * detection.bearing;
    let linear = if detection.bearing.abs() > params.align_angle {
        0.0
    } else {
        params.linear_gain * detection.distance * detection.bearing.cos()
    };
    ApproachStatus::Driving(
        params
            .limits
            .clamp(VelocityCommand::new(linear.max(0.0), angular)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry2, Point2, Vector2};

    fn params() -> ApproachParams {
        ApproachParams {
            reach_distance: 0.4,
            linear_gain: 0.8,
            angular_gain: 1.5,
            align_angle: 0.8,
            limits: SpeedLimits {
                max_linear: 0.5,
                max_angular: 1.2,
            },
        }
    }

    fn detect(pose: &Isometry2<f64>, target: &Point2<f64>) -> Detection {
        let local = pose.inverse_transform_point(target);
        Detection {
            bearing: local.y.atan2(local.x),
            distance: local.coords.norm(),
        }
    }

    #[test]
    fn converges_on_a_unicycle_from_any_side() {
        let target = Point2::new(3.0, 2.0);
        for start_yaw in [0.0, 1.5, 3.0, -2.5] {
            let mut pose = Isometry2::new(Vector2::zeros(), start_yaw);
            let dt = 0.1;
            let mut steps = 0;
            while let ApproachStatus::Driving(c) = approach(&detect(&pose, &target), &params()) {
                assert!(c.linear >= 0.0 && c.linear <= 0.5 && c.angular.abs() <= 1.2);
                let yaw = pose.rotation.angle() + c.angular * dt;
                let p =
                    pose.translation.vector + Vector2::new(yaw.cos(), yaw.sin()) * c.linear * dt;
                pose = Isometry2::new(p, yaw);
                steps += 1;
                assert!(steps < 400, "no convergence from yaw {start_yaw}");
            }
            let d = detect(&pose, &target);
            assert!(d.distance <= 0.4 && d.distance > 0.3, "{d:?}");
            assert!(d.bearing.abs() < 0.2, "faces the target: {d:?}");
        }
    }

    #[test]
    fn turns_only_when_far_off_bearing() {
        let behind = Detection {
            bearing: 2.0,
            distance: 3.0,
        };
        assert_eq!(
            approach(&behind, &params()),
            ApproachStatus::Driving(VelocityCommand::new(0.0, 1.2))
        );
        let ahead = Detection {
            bearing: 0.0,
            distance: 0.5,
        };
        let ApproachStatus::Driving(c) = approach(&ahead, &params()) else {
            panic!("should drive")
        };
        assert!((c.linear - 0.4).abs() < 1e-12 && c.angular == 0.0);
        let close = Detection {
            bearing: 0.3,
            distance: 0.35,
        };
        assert_eq!(approach(&close, &params()), ApproachStatus::Reached);
    }
}
