//! Angle arithmetic: wrapping into (-pi, pi] and heading of a pose.

use std::f64::consts::{PI, TAU};

use nalgebra::Isometry2;

/// The angle equal to `a` modulo 2 pi, in (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w > PI { w - TAU } else { w }
}

/// The heading (yaw) of a planar pose, in (-pi, pi].
pub fn heading(pose: &Isometry2<f64>) -> f64 {
    pose.rotation.angle()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn wraps_into_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-12);
        assert!((wrap_angle(7.0) - (7.0 - TAU)).abs() < 1e-12);
        assert!((heading(&Isometry2::new(Vector2::new(1.0, 2.0), -2.0)) + 2.0).abs() < 1e-12);
    }
}
