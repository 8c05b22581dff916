//! The one simulated robot that all task implementations run on: worlds, a differential-drive
//! robot, laser, camera, moving obstacles and target, fault injection, recording and plots.
//!
//! # The robot interface
//!
//! Every approach talks to the robot through [`RobotInterface`], implemented by [`Sim`]:
//!
//! | read / write | method | type | sampled |
//! |---|---|---|---|
//! | time | [`RobotInterface::time`] | `f64` seconds | every physics step |
//! | pose estimate | [`RobotInterface::pose`] | [`PoseEstimate`] (world frame) | `rates.pose` (20 Hz) |
//! | odometry | [`RobotInterface::odometry`] | [`Odometry`] (odometry frame = world frame at the start pose) | `rates.odometry` (20 Hz) |
//! | laser scan | [`RobotInterface::scan`] | [`LaserScan`] (ROS LaserScan layout) | `rates.laser` (10 Hz) |
//! | detections | [`RobotInterface::detections`] | [`Detections`] | `rates.camera` (10 Hz) |
//! | velocity command | [`RobotInterface::command`] | [`Twist`] `(v, omega)` | held until the next command |
//!
//! Units are SI (metres, radians, seconds); angles are counter-clockwise; public types use
//! nalgebra. A read returns the latest sample, so reading more or less often changes nothing.
//!
//! # The schedule
//!
//! [`Sim::step`] advances one fixed physics step of `1 / physics_rate` (20 Hz): the wheels
//! move towards the command within the acceleration limits, obstacles and the target move,
//! rapier resolves contacts, collisions are counted, faults are applied, and each sensor
//! takes a sample when its period (in steps) divides the step index. Software runs at the
//! one control rate (10 Hz): read, decide, [`RobotInterface::command`], then
//! [`Sim::step_control`].
//!
//! # Randomness and determinism
//!
//! One seed ([`SimConfig::seed`]) feeds independent ChaCha streams (see [`streams`]): each
//! obstacle, the target, the laser, the camera, odometry and localization. Each sensor
//! draws the same numbers per sample whatever it sees, so the world's evolution never
//! depends on how software reads it, and the same seed and commands give the same episode,
//! bit for bit.
//!
//! Ground truth for scoring ([`Sim::true_pose`], [`Sim::collisions`],
//! [`Sim::target_position`]) is not part of the interface. The model parameters the tasks'
//! planning models need are exported by [`ModelParams::to_json`].
#![deny(missing_docs)]

pub mod bench;
pub mod bridge;
mod camera;
pub mod error;
pub mod faults;
pub mod interface;
pub mod laser;
pub mod messages;
mod obstacles;
mod odometry;
pub mod params;
mod physics;
pub mod plot;
pub mod record;
pub mod replay;
pub mod schemas;
pub mod sim;
pub mod streams;
mod target;
pub mod trace;
pub mod types;
pub mod world;

pub use error::SimError;
pub use faults::{ActiveFaults, Fault, FaultKind, FaultPlan, FaultProfile};
pub use interface::RobotInterface;
pub use params::{
    CameraParams, LaserParams, LocalizationParams, LookAlikeLabels, ModelParams, OdometryParams,
    RobotParams, SensorRates, TargetParams,
};
pub use record::Recorder;
pub use replay::{RecordedMessage, Recording};
pub use sim::{SensorUpdates, Sim, SimConfig};
pub use trace::Trace;
pub use types::{
    Detection, Detections, LaserScan, Odometry, Pose2, PoseEstimate, Twist, normalize_angle,
};
pub use world::{
    Area, BUILTIN_WORLDS, KnownMap, ObstacleMotion, ObstacleSpec, Passage, TargetSpec, Wall, World,
    WorldObject,
};
