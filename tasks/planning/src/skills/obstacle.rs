//! Obstacle detection from a laser scan: the closest return in the frontal sector, if it is
//! nearer than a trigger distance.

use super::scan::{Beam, LaserScan};

/// Watches the sector straight ahead of the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObstacleDetector {
    /// Half the sector's opening angle, rad.
    pub half_width: f64,
    /// Returns nearer than this (m) count as an obstacle.
    pub trigger_distance: f64,
}

impl ObstacleDetector {
    /// The closest return in the frontal sector when it is nearer than the trigger distance.
    pub fn detect(&self, scan: &LaserScan) -> Option<Beam> {
        scan.closest_in_sector(0.0, self.half_width)
            .filter(|b| b.range < self.trigger_distance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(ranges: Vec<f64>) -> LaserScan {
        LaserScan {
            angle_min: -1.0,
            angle_increment: 0.5,
            range_min: 0.0,
            range_max: 8.0,
            ranges,
        }
    }

    #[test]
    fn triggers_only_inside_the_sector_and_distance() {
        let d = ObstacleDetector {
            half_width: 0.6,
            trigger_distance: 1.0,
        };
        assert_eq!(d.detect(&scan(vec![0.2, 3.0, 3.0, 3.0, 0.2])), None);
        let hit = d.detect(&scan(vec![3.0, 0.8, 3.0, 0.9, 3.0])).unwrap();
        assert_eq!(hit.range, 0.8);
        assert!((hit.bearing + 0.5).abs() < 1e-12);
        assert_eq!(d.detect(&scan(vec![3.0, 1.2, 1.0, 3.0, 3.0])), None);
    }
}
