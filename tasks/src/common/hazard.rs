//! The reaction to obstacles the known map does not explain, which tasks 2 and 5 share:
//! the hazard detector (an unexplained object within the trigger distance from any side,
//! or a blind scan) and the evasion from it, with the rule's name in the decision trace.

use planning::skills::command::VelocityCommand;
use planning::skills::evasion::{self, EvasionParams};
use planning::skills::free_direction::Corridor;
use planning::skills::hazard::{Hazard, HazardDetector, HazardParams};
use planning::skills::scan::LaserScan;
use planning::skills::tracking::{SensorNoise, Tracker, TrackerParams};
use sim::{KnownMap, ModelParams};

use super::walls::wall_map;

/// The rule that evades an unexplained obstacle, as the decision trace names it.
pub const EVADE: &str = "evade";

/// The avoidance trigger: an unexplained object nearer than 0.8 m to the scanner (0.6 m
/// from the robot's rim), held until it is 1.1 m away; blind below half the beams.
pub const HAZARD: HazardParams = HazardParams {
    trigger_distance: 0.8,
    release_distance: 1.1,
    min_usable_fraction: 0.5,
};
/// The evasion: along a free corridor 0.3 m to either side of the robot's centre for
/// 0.8 m, about 45 degrees off straight away from the obstacle, at 0.45 m/s.
pub const EVASION: EvasionParams = EvasionParams {
    corridor: Corridor {
        length: 0.8,
        half_width: 0.3,
    },
    sidestep: 0.8,
    turn_weight: 0.5,
    speed: 0.45,
    turn_gain: 2.5,
    max_turn_rate: 1.5,
};

/// The obstacle detector: scans compared with the known walls, tolerances from the
/// laser's and the pose estimate's noise.
pub fn hazard_detector(map: &KnownMap, params: &ModelParams) -> HazardDetector {
    let noise = SensorNoise {
        range_sigma: params.laser.noise_sigma,
        position_sigma: params.localization.position_sigma,
        heading_sigma: params.localization.heading_sigma,
    };
    HazardDetector::new(
        Tracker::new(wall_map(map), TrackerParams::from_noise(&noise)),
        HAZARD,
    )
}

/// The evasion command for a hazard: stand still while blind, else evade it.
pub fn evade(hazard: &Hazard, scan: &LaserScan) -> VelocityCommand {
    match hazard {
        Hazard::Blind => VelocityCommand::STOP,
        Hazard::Obstacle { bearing, .. } => evasion::evade(*bearing, scan, &EVASION),
    }
}
