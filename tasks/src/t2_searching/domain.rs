//! Task 2's models, shared by its three implementations: the known map as a planning grid
//! and as walls to compare scans with and to see through, the parameters of the three
//! prioritized behaviours (evade an unexplained obstacle, approach a recognized target,
//! otherwise search the floor), and the conversions from the robot's sensor data to the
//! skills' types.
//!
//! The behaviours, in priority order, each a sensing check and an action:
//! 1. evade: [`HazardDetector`] finds an object the map does not explain within
//!    [`HAZARD`]'s trigger distance, from any side (or a blind scan); [`evade`] drives away
//!    from it ([`EVASION`]), or stops while the laser is blind;
//! 2. approach: [`TargetSighting`] confirms the target from the camera's detections; a
//!    [`GoalSeeker`] drives to its estimated position through doors ([`approach_seeker`])
//!    until within [`APPROACH_TOLERANCE`], which ends the task;
//! 3. search: the seeded [`Coverage`] wander picks goals among the places not yet seen
//!    and a [`GoalSeeker`] drives to them ([`search_seeker`]).

//!
//! The decision trace names the behaviour that holds the robot: [`EVADE`], [`APPROACH`],
//! [`SEARCH`].

use planning::skills::approach::Detection;
use planning::skills::command::VelocityCommand;
use planning::skills::coverage::{Coverage, CoverageParams};
use planning::skills::evasion::{self, EvasionParams};
use planning::skills::free_direction::Corridor;
use planning::skills::goal_seeking::{GoalSeeker, SeekParams};
use planning::skills::hazard::{Hazard, HazardDetector, HazardParams};
use planning::skills::path_following::PursuitParams;
use planning::skills::scan::LaserScan;
use planning::skills::sighting::{SightingParams, TargetSighting};
use planning::skills::tracking::{SensorNoise, Tracker, TrackerParams};
use planning::solvers::grid::{GridError, OccupancyGrid};
use planning::solvers::raycast::WallMap;
use sim::{Detections, KnownMap, ModelParams};

use crate::common;
use crate::common::grid::{SNAP_RINGS, inflated_grid};
use crate::common::walls::segments;

/// The rule that evades an unexplained obstacle, as the decision trace names it.
pub const EVADE: &str = "evade";
/// The rule that approaches the recognized target.
pub const APPROACH: &str = "approach";
/// The rule that searches the floor.
pub const SEARCH: &str = "search";

/// The label the camera's detector gives the target.
pub const TARGET_LABEL: &str = "target";
/// Clearance kept from walls beyond the robot's radius and half the wall thickness, metres.
pub const MARGIN: f64 = 0.15;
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
/// The target counts as reached when its estimated position is this near, metres (the
/// scenario's reach distance, 0.6 m, leaves room for the estimate's error).
pub const APPROACH_TOLERANCE: f64 = 0.2;
/// The path follower's lookahead, metres: short, so it keeps close to paths that turn
/// around door jambs.
pub const LOOKAHEAD: f64 = 0.35;
/// A goal that moved this far is planned for again, metres.
pub const REPLAN_DISTANCE: f64 = 0.25;

/// The known map's walls rasterized and inflated for a robot of `robot_radius`, with
/// [`MARGIN`]'s wider clearance (obstacles push the robot towards walls).
pub fn grid(map: &KnownMap, robot_radius: f64) -> Result<OccupancyGrid, GridError> {
    inflated_grid(map, robot_radius, MARGIN)
}

/// The known map's walls for ray casting (their true thickness).
pub fn walls(map: &KnownMap) -> WallMap {
    WallMap::new(&segments(&map.walls), map.wall_thickness)
}

/// The obstacle detector: scans compared with the known walls, tolerances from the
/// laser's and the pose estimate's noise.
pub fn hazard_detector(map: &KnownMap, params: &ModelParams) -> HazardDetector {
    let noise = SensorNoise {
        range_sigma: params.laser.noise_sigma,
        position_sigma: params.localization.position_sigma,
        heading_sigma: params.localization.heading_sigma,
    };
    HazardDetector::new(
        Tracker::new(walls(map), TrackerParams::from_noise(&noise)),
        HAZARD,
    )
}

/// The target's recognition, its distance noise the camera's.
pub fn sighting(params: &ModelParams) -> TargetSighting {
    TargetSighting::new(SightingParams {
        distance_sigma_fraction: params.camera.distance_sigma_fraction,
        ..SightingParams::default()
    })
}

/// The seeded search wander over the free cells of `grid`, seeing as far as the camera
/// recognizes the target in most frames, across its field of view.
pub fn coverage(
    map: &KnownMap,
    grid: &OccupancyGrid,
    params: &ModelParams,
    seed: u64,
) -> Result<Coverage, GridError> {
    let search = CoverageParams {
        field_of_view: params.camera.field_of_view,
        snap_rings: SNAP_RINGS,
        ..CoverageParams::default()
    };
    Coverage::new(grid, walls(map), search, seed)
}

/// Pure pursuit within the robot's speed limits, stopping `tolerance` from the goal.
fn pursuit(params: &ModelParams, tolerance: f64) -> PursuitParams {
    PursuitParams {
        goal_tolerance: tolerance,
        lookahead: LOOKAHEAD,
        ..common::pursuit::pursuit(params)
    }
}

/// The goal seeker of the search: the path follower's default tolerance.
pub fn search_seeker(params: &ModelParams) -> GoalSeeker {
    GoalSeeker::new(SeekParams {
        pursuit: pursuit(params, PursuitParams::default().goal_tolerance),
        snap_rings: SNAP_RINGS,
        replan_distance: REPLAN_DISTANCE,
    })
}

/// The goal seeker of the approach: stops [`APPROACH_TOLERANCE`] from the target.
pub fn approach_seeker(params: &ModelParams) -> GoalSeeker {
    GoalSeeker::new(SeekParams {
        pursuit: pursuit(params, APPROACH_TOLERANCE),
        snap_rings: SNAP_RINGS,
        replan_distance: REPLAN_DISTANCE,
    })
}

/// The evasion command for a hazard: stand still while blind, else evade it.
pub fn evade(hazard: &Hazard, scan: &LaserScan) -> VelocityCommand {
    match hazard {
        Hazard::Blind => VelocityCommand::STOP,
        Hazard::Obstacle { bearing, .. } => evasion::evade(*bearing, scan, &EVASION),
    }
}

/// The detections labelled as the target in a camera frame (none in an invalid frame).
pub fn target_detections(frame: &Detections) -> Vec<Detection> {
    if !frame.valid {
        return Vec::new();
    }
    frame
        .items
        .iter()
        .filter(|d| d.label == TARGET_LABEL)
        .map(|d| Detection {
            bearing: d.bearing,
            distance: d.distance,
        })
        .collect()
}
