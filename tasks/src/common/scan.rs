//! The simulator's laser scan as the skills' scan (`planning` knows nothing of the
//! simulator).

use planning::skills::scan::LaserScan;

/// `planning`'s scan of a simulator scan.
pub fn scan(scan: &sim::LaserScan) -> LaserScan {
    LaserScan {
        angle_min: scan.angle_min,
        angle_increment: scan.angle_increment,
        range_min: scan.range_min,
        range_max: scan.range_max,
        ranges: scan.ranges.clone(),
    }
}
