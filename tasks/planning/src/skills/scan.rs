//! A planar laser scan in the shape of a ROS `sensor_msgs/LaserScan`, and sector queries
//! over it.

use super::angles::wrap_angle;

/// One sweep of a planar laser scanner, beams counter-clockwise from `angle_min`, angles in
/// the robot frame (0 is straight ahead).
#[derive(Debug, Clone, PartialEq)]
pub struct LaserScan {
    /// Angle of the first beam, rad.
    pub angle_min: f64,
    /// Angle between consecutive beams, rad.
    pub angle_increment: f64,
    /// Shortest valid range, m.
    pub range_min: f64,
    /// Longest range the scanner reports, m.
    pub range_max: f64,
    /// Measured ranges, m: NaN for a dropout, +infinity (or anything beyond `range_max`)
    /// for no return.
    pub ranges: Vec<f64>,
}

/// One usable beam: its direction and how far it saw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    /// Direction in the robot frame, rad, in (-pi, pi].
    pub bearing: f64,
    /// Range, m; `range_max` when the beam had no return.
    pub range: f64,
}

impl LaserScan {
    /// Direction of beam `i` in the robot frame, in (-pi, pi].
    pub fn bearing(&self, i: usize) -> f64 {
        wrap_angle(self.angle_min + self.angle_increment * i as f64)
    }

    /// The usable beams. A dropout (NaN) or a reading below `range_min` says nothing and is
    /// left out; no return (infinite or beyond `range_max`) means free up to `range_max`.
    pub fn beams(&self) -> impl Iterator<Item = Beam> + '_ {
        self.ranges.iter().enumerate().filter_map(|(i, &r)| {
            if r.is_nan() || r < self.range_min {
                None
            } else {
                Some(Beam {
                    bearing: self.bearing(i),
                    range: r.min(self.range_max),
                })
            }
        })
    }

    /// The closest usable beam whose direction is within `half_width` of `center`.
    pub fn closest_in_sector(&self, center: f64, half_width: f64) -> Option<Beam> {
        self.beams()
            .filter(|b| wrap_angle(b.bearing - center).abs() <= half_width)
            .min_by(|a, b| a.range.total_cmp(&b.range))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn sector_minimum_skips_dropouts_and_caps_no_return() {
        let scan = LaserScan {
            angle_min: -PI / 2.0,
            angle_increment: PI / 4.0,
            range_min: 0.05,
            range_max: 5.0,
            ranges: vec![0.5, f64::NAN, 2.0, 0.01, f64::INFINITY],
        };
        let beams: Vec<Beam> = scan.beams().collect();
        assert_eq!(beams.len(), 3);
        assert_eq!(beams[2].range, 5.0);
        assert!((beams[2].bearing - PI / 2.0).abs() < 1e-12);
        let front = scan.closest_in_sector(0.0, PI / 4.0 + 1e-9).unwrap();
        assert_eq!(front.range, 2.0);
        assert_eq!(scan.closest_in_sector(-PI / 2.0, 0.1).unwrap().range, 0.5);
        assert_eq!(scan.closest_in_sector(PI, 0.5), None);
    }
}
