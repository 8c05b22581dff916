//! Free-direction selection: among the scan's beam directions, the one closest to a
//! preferred direction along which a robot-wide corridor is free for a given length.

use super::angles::wrap_angle;
use super::scan::{Beam, LaserScan};

/// How free a direction must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corridor {
    /// Length of the corridor that must be free, m.
    pub length: f64,
    /// Half its width (the robot radius plus a margin), m.
    pub half_width: f64,
}

impl Corridor {
    /// Whether no return of `scan` lies in the corridor from the robot along `direction`.
    pub fn is_free(&self, scan: &LaserScan, direction: f64) -> bool {
        self.is_free_of(&self.near_beams(scan), direction)
    }

    /// The usable beams of `scan` that may lie in a corridor along some direction: those
    /// nearer than the corridor's far corners. A return inside the corridor is nearer, so
    /// the others are passed over before any trigonometry; the 1% margin is far above the
    /// rounding of [`Corridor::is_free_of`]'s `along` and `across`, so no return is passed
    /// over that the test would find inside. Collected once, they serve every direction.
    pub fn near_beams(&self, scan: &LaserScan) -> Vec<Beam> {
        let reach = 1.01 * self.length.hypot(self.half_width);
        scan.beams().filter(|b| b.range < reach).collect()
    }

    /// Whether none of `near` (a scan's [`Corridor::near_beams`]) lies in the corridor
    /// along `direction`.
    pub fn is_free_of(&self, near: &[Beam], direction: f64) -> bool {
        near.iter().all(|b| {
            let off = wrap_angle(b.bearing - direction);
            let along = b.range * off.cos();
            let across = b.range * off.sin();
            !(along > 0.0 && along < self.length && across.abs() < self.half_width)
        })
    }

    /// The beam direction closest to `preferred` whose corridor is free, if any.
    pub fn select(&self, scan: &LaserScan, preferred: f64) -> Option<f64> {
        let near = self.near_beams(scan);
        (0..scan.ranges.len())
            .map(|i| scan.bearing(i))
            .filter(|&d| self.is_free_of(&near, d))
            .min_by(|a, b| {
                let da = wrap_angle(a - preferred).abs();
                let db = wrap_angle(b - preferred).abs();
                da.total_cmp(&db)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A 360-beam scan of a robot at the origin of a world with point-like walls: beams
    /// are given their range by `range_at(bearing)`.
    fn scan(range_at: impl Fn(f64) -> f64) -> LaserScan {
        let n = 360;
        let inc = 2.0 * PI / n as f64;
        LaserScan {
            angle_min: -PI,
            angle_increment: inc,
            range_min: 0.05,
            range_max: 6.0,
            ranges: (0..n).map(|i| range_at(-PI + inc * i as f64)).collect(),
        }
    }

    proptest::proptest! {
        #[test]
        fn far_returns_passed_over_change_no_answer(
            ranges in proptest::collection::vec(0.0..4.0f64, 36),
            length in 0.1..2.5f64,
            half_width in 0.01..0.6f64,
            direction in -PI..PI,
        ) {
            let s = scan(|b| ranges[((b + PI) / (2.0 * PI) * 36.0) as usize % 36]);
            let corridor = Corridor { length, half_width };
            let every_return = s.beams().all(|b| {
                let off = wrap_angle(b.bearing - direction);
                let (along, across) = (b.range * off.cos(), b.range * off.sin());
                !(along > 0.0 && along < length && across.abs() < half_width)
            });
            proptest::prop_assert_eq!(corridor.is_free(&s, direction), every_return);
        }
    }

    #[test]
    fn picks_the_smallest_turn_that_fits_the_robot() {
        // A wall segment ahead spanning bearings -0.6..0.6 at 1 m; open elsewhere.
        let s = scan(|b| if b.abs() < 0.6 { 1.0 } else { f64::INFINITY });
        let corridor = Corridor {
            length: 2.0,
            half_width: 0.3,
        };
        assert!(!corridor.is_free(&s, 0.0));
        let chosen = corridor.select(&s, 0.0).unwrap();
        // The corridor must clear the wall's end at bearing 0.6, 1 m away.
        assert!(chosen.abs() > 0.6 + (0.3_f64).asin() - 0.02, "{chosen}");
        assert!(chosen.abs() < 1.3, "{chosen}");
        assert!(corridor.is_free(&s, chosen));
        // Preferring the left side picks a positive bearing.
        assert!(corridor.select(&s, 1.0).unwrap() > 0.0);
    }

    #[test]
    fn narrow_gaps_are_rejected_and_dead_ends_give_none() {
        // A 10-degree gap at bearing 1.0 in a ring of walls 1 m away.
        let s = scan(|b| {
            if (b - 1.0).abs() < 0.09 {
                f64::INFINITY
            } else {
                1.0
            }
        });
        let wide = Corridor {
            length: 2.0,
            half_width: 0.3,
        };
        assert_eq!(wide.select(&s, 0.0), None);
        let thin = Corridor {
            length: 2.0,
            half_width: 0.05,
        };
        let d = thin.select(&s, 0.0).unwrap();
        assert!((d - 1.0).abs() < 0.05, "{d}");
        let short = Corridor {
            length: 0.9,
            half_width: 0.3,
        };
        let near = short.select(&s, 0.2).unwrap();
        assert!(
            (near - 0.2).abs() <= s.angle_increment / 2.0 + 1e-12,
            "{near}"
        );
    }
}
