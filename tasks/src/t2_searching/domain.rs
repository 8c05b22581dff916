//! Task 2's models, shared by its three implementations: the parameters of the three
//! prioritized behaviours (evade an unexplained obstacle, approach a recognized target,
//! otherwise search the floor), and the conversions from the robot's sensor data to the
//! skills' types. The planning grid with the wider clearance a crowded floor needs
//! (`common::grid::crowded`) and the evasion (`common::hazard`) are shared with task 5.
//!
//! The behaviours, in priority order, each a sensing check and an action:
//! 1. evade: `common::hazard`'s detector finds an object the map does not explain within
//!    its trigger distance, from any side (or a blind scan); its `evade` drives away from
//!    it, or stops while the laser is blind;
//! 2. approach: [`TargetSighting`] confirms the target from the camera's detections; a
//!    [`GoalSeeker`] drives to its estimated position through doors ([`approach_seeker`])
//!    until within [`APPROACH_TOLERANCE`], which ends the task;
//! 3. search: the seeded [`Coverage`] wander picks goals among the places not yet seen
//!    and a [`GoalSeeker`] drives to them ([`search_seeker`]).
//!
//! The decision trace names the behaviour that holds the robot: `common::hazard::EVADE`,
//! [`APPROACH`], [`SEARCH`].

use planning::skills::approach::Detection;
use planning::skills::coverage::{Coverage, CoverageParams};
use planning::skills::goal_seeking::{GoalSeeker, SeekParams};
use planning::skills::path_following::PursuitParams;
use planning::skills::sighting::{SightingParams, TargetSighting};
use planning::solvers::grid::{GridError, OccupancyGrid};
use sim::{Detections, KnownMap, ModelParams};

use crate::common;
use crate::common::grid::SNAP_RINGS;
use crate::common::walls::wall_map;

/// The rule that approaches the recognized target.
pub const APPROACH: &str = "approach";
/// The rule that searches the floor.
pub const SEARCH: &str = "search";

/// The label the camera's detector gives the target.
pub const TARGET_LABEL: &str = "target";
/// The target counts as reached when its estimated position is this near, metres (the
/// scenario's reach distance, 0.6 m, leaves room for the estimate's error).
pub const APPROACH_TOLERANCE: f64 = 0.2;
/// The path follower's lookahead, metres: short, so it keeps close to paths that turn
/// around door jambs.
pub const LOOKAHEAD: f64 = 0.35;
/// A goal that moved this far is planned for again, metres.
pub const REPLAN_DISTANCE: f64 = 0.25;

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
    Coverage::new(grid, wall_map(map), search, seed)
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
