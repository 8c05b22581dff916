//! Pure-pursuit parameters within the robot's exported speed limits.

use planning::skills::command::SpeedLimits;
use planning::skills::path_following::PursuitParams;
use sim::ModelParams;

/// The path follower's default parameters, limited to the robot's speed and turn rate.
pub fn pursuit(params: &ModelParams) -> PursuitParams {
    PursuitParams {
        limits: SpeedLimits {
            max_linear: params.robot.max_speed,
            max_angular: params.robot.max_turn_rate,
        },
        ..PursuitParams::default()
    }
}
