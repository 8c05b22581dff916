//! The independent random streams: one seed, one ChaCha stream per subsystem, so that what
//! one subsystem draws never shifts what another one sees.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Stream of the laser's noise and dropouts.
pub const LASER: u64 = 1;
/// Stream of the camera detector.
pub const CAMERA: u64 = 2;
/// Stream of the odometry noise.
pub const ODOMETRY: u64 = 3;
/// Stream of the pose estimate noise.
pub const LOCALIZATION: u64 = 4;
/// Stream of the evasive target.
pub const TARGET: u64 = 5;
/// Stream of random fault plans.
pub const FAULTS: u64 = 6;
/// Stream of a task scenario's seeded initial conditions (where targets, decoys and the
/// evasive target are placed, the obstacles' phases); the simulator itself never draws
/// from it.
pub const SCENARIO: u64 = 7;
/// Stream of obstacle `i` is `OBSTACLE_BASE + i`.
pub const OBSTACLE_BASE: u64 = 1000;

/// The generator of `stream` for episode `seed`.
pub fn stream(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

#[cfg(test)]
mod tests {
    use rand::RngExt;

    #[test]
    fn streams_differ_and_repeat() {
        let a: u64 = super::stream(1, super::LASER).random();
        let b: u64 = super::stream(1, super::CAMERA).random();
        let c: u64 = super::stream(1, super::LASER).random();
        assert_ne!(a, b);
        assert_eq!(a, c);
    }
}
