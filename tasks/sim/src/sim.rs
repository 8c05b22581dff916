//! The simulator itself: one world, one robot, fixed 20 Hz physics steps, sensors sampled
//! on their own schedule, per-subsystem random streams, faults, collision counting, and the
//! [`RobotInterface`] implementation.

use nalgebra::Point2;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::camera;
use crate::error::SimError;
use crate::faults::{ActiveFaults, FaultPlan};
use crate::interface::RobotInterface;
use crate::laser;
use crate::obstacles::Obstacle;
use crate::odometry::Odometer;
use crate::params::ModelParams;
use crate::physics::Physics;
use crate::streams;
use crate::target::Target;
use crate::types::{Detections, LaserScan, Odometry, Pose2, PoseEstimate, Twist};
use crate::world::World;

/// How to set up an episode.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// The episode's seed; every random stream derives from it.
    pub seed: u64,
    /// Model parameters.
    pub params: ModelParams,
    /// Scheduled faults.
    pub faults: FaultPlan,
    /// Where the robot starts (the world's `robot_start` when `None`).
    pub robot_start: Option<Pose2>,
}

impl SimConfig {
    /// Default parameters, no faults, the world's start pose.
    pub fn with_seed(seed: u64) -> Self {
        Self {
            seed,
            params: ModelParams::default(),
            faults: FaultPlan::none(),
            robot_start: None,
        }
    }
}

/// Which samples the last step produced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SensorUpdates {
    /// A new pose estimate.
    pub pose: bool,
    /// A new odometry reading.
    pub odometry: bool,
    /// A new laser scan.
    pub laser: bool,
    /// A new camera frame.
    pub camera: bool,
}

/// The simulated world with its robot; see the crate documentation for the schedule.
pub struct Sim {
    world: World,
    config: SimConfig,
    physics: Physics,
    step_index: u64,
    command: Twist,
    applied: Twist,
    obstacles: Vec<Obstacle>,
    target: Option<Target>,
    odometer: Odometer,
    laser_rng: ChaCha8Rng,
    camera_rng: ChaCha8Rng,
    localization_rng: ChaCha8Rng,
    pose: PoseEstimate,
    odometry: Odometry,
    scan: LaserScan,
    detections: Detections,
    updates: SensorUpdates,
    faults: ActiveFaults,
    collisions: u32,
    new_collisions: u32,
}

impl std::fmt::Debug for Sim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Sim")
            .field("world", &self.world.name)
            .field("seed", &self.config.seed)
            .field("time", &self.time())
            .field("collisions", &self.collisions)
            .finish_non_exhaustive()
    }
}

impl Sim {
    /// Sets up an episode in `world`. Fails when the parameters are invalid, an obstacle is
    /// not slower than the robot, or a fault names an unknown passage.
    pub fn new(world: World, config: SimConfig) -> Result<Sim, SimError> {
        let p = &config.params;
        p.validate()?;
        for o in &world.obstacles {
            if o.speed >= p.robot.max_speed {
                return Err(SimError::Config(format!(
                    "obstacle {:?} ({} m/s) must be slower than the robot ({} m/s)",
                    o.name, o.speed, p.robot.max_speed
                )));
            }
        }
        for f in &config.faults.faults {
            if let crate::FaultKind::BlockedPassage(name) = &f.kind
                && world.passage(name).is_none()
            {
                return Err(SimError::Config(format!(
                    "fault blocks unknown passage {name:?} of world {}",
                    world.name
                )));
            }
        }
        let seed = config.seed;
        let start = config.robot_start.unwrap_or(world.robot_start);
        let obstacles: Vec<Obstacle> = world
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                Obstacle::new(
                    o.clone(),
                    streams::stream(seed, streams::OBSTACLE_BASE + i as u64),
                )
            })
            .collect();
        let target = world
            .target
            .as_ref()
            .map(|t| Target::new(t.start, t.radius, streams::stream(seed, streams::TARGET)));
        let physics = Physics::new(
            &world,
            &start,
            p.robot.radius,
            p.dt(),
            &obstacles
                .iter()
                .map(|o| (o.position(), o.radius()))
                .collect::<Vec<_>>(),
            target.as_ref().map(|t| {
                (
                    t.position(),
                    world.target.as_ref().map_or(0.2, |s| s.radius),
                )
            }),
        );
        let mut sim = Sim {
            odometer: Odometer::new(start, streams::stream(seed, streams::ODOMETRY)),
            laser_rng: streams::stream(seed, streams::LASER),
            camera_rng: streams::stream(seed, streams::CAMERA),
            localization_rng: streams::stream(seed, streams::LOCALIZATION),
            pose: PoseEstimate {
                stamp: 0.0,
                pose: start,
            },
            odometry: Odometry {
                stamp: 0.0,
                pose: start,
                twist: Twist::default(),
            },
            scan: LaserScan {
                stamp: 0.0,
                angle_min: 0.0,
                angle_increment: 0.0,
                range_min: p.laser.range_min,
                range_max: p.laser.range_max,
                ranges: Vec::new(),
            },
            detections: Detections::default(),
            updates: SensorUpdates::default(),
            faults: ActiveFaults::default(),
            collisions: 0,
            new_collisions: 0,
            step_index: 0,
            command: Twist::default(),
            applied: Twist::default(),
            obstacles,
            target,
            physics,
            world,
            config,
        };
        sim.apply_faults();
        sim.sample_sensors(true);
        Ok(sim)
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The model parameters.
    pub fn params(&self) -> &ModelParams {
        &self.config.params
    }

    /// The episode's seed.
    pub fn seed(&self) -> u64 {
        self.config.seed
    }

    /// Simulation time in seconds (also [`RobotInterface::time`]).
    pub fn time(&self) -> f64 {
        self.step_index as f64 * self.config.params.dt()
    }

    /// Number of physics steps taken.
    pub fn step_index(&self) -> u64 {
        self.step_index
    }

    /// The robot's true pose (ground truth, for scoring and plots; software reads
    /// [`RobotInterface::pose`]).
    pub fn true_pose(&self) -> Pose2 {
        self.physics.robot_pose()
    }

    /// The velocity the wheels applied during the last step (after limits and faults).
    pub fn applied_velocity(&self) -> Twist {
        self.applied
    }

    /// The last command written.
    pub fn last_command(&self) -> Twist {
        self.command
    }

    /// Collisions so far: each new contact between the robot and a wall, a blocker or an
    /// obstacle counts once, whoever moved.
    pub fn collisions(&self) -> u32 {
        self.collisions
    }

    /// Collisions that began during the last step.
    pub fn new_collisions(&self) -> u32 {
        self.new_collisions
    }

    /// Whether the robot is touching something now.
    pub fn in_contact(&self) -> bool {
        self.physics.in_contact()
    }

    /// The moving obstacles' positions, in world order.
    pub fn obstacle_positions(&self) -> Vec<Point2<f64>> {
        self.obstacles.iter().map(|o| o.position()).collect()
    }

    /// The moving target's position, if the world has one.
    pub fn target_position(&self) -> Option<Point2<f64>> {
        self.target.as_ref().map(|t| t.position())
    }

    /// Whether the target fled from the robot during the last step.
    pub fn target_fleeing(&self) -> bool {
        self.target.as_ref().is_some_and(|t| t.fleeing())
    }

    /// The faults active during the last step.
    pub fn active_faults(&self) -> &ActiveFaults {
        &self.faults
    }

    /// Which sensors produced a new sample in the last step.
    pub fn updates(&self) -> SensorUpdates {
        self.updates
    }

    /// Whether no wall stands between two points (ground truth, for scenarios).
    pub fn line_of_sight(&self, a: Point2<f64>, b: Point2<f64>) -> bool {
        let d = b - a;
        let dist = d.norm();
        dist < 1e-9
            || self
                .physics
                .cast(a, d / dist, dist, crate::physics::RayTargets::Walls)
                .is_none()
    }

    /// Advances one fixed physics step (`1 / physics_rate` seconds).
    pub fn step(&mut self) {
        let p = self.config.params.clone();
        let dt = p.dt();
        let before = self.physics.robot_pose();
        let limits = &p.robot;
        let (v, omega) = if self.faults.stall {
            (0.0, 0.0)
        } else {
            let v_goal = self.command.v.clamp(-limits.max_speed, limits.max_speed);
            let w_goal = self
                .command
                .omega
                .clamp(-limits.max_turn_rate, limits.max_turn_rate);
            let dv = limits.max_acceleration * dt;
            let dw = limits.max_angular_acceleration * dt;
            (
                self.applied.v + (v_goal - self.applied.v).clamp(-dv, dv),
                self.applied.omega + (w_goal - self.applied.omega).clamp(-dw, dw),
            )
        };
        self.applied = Twist::new(v, omega);
        self.physics.set_robot_velocity(v, omega);
        for (i, o) in self.obstacles.iter_mut().enumerate() {
            let next = o.advance(&self.physics, i, dt);
            self.physics.move_obstacle(i, next);
        }
        if let Some(t) = &mut self.target {
            let next = t.advance(&self.physics, before.position, &p.target, dt);
            self.physics.move_target(next);
        }
        self.new_collisions = self.physics.step();
        self.step_index += 1;
        let after = self.physics.robot_pose();
        self.odometer.measure(&before, &after, dt, &p.odometry);
        self.collisions += self.new_collisions;
        self.apply_faults();
        self.sample_sensors(false);
    }

    /// Advances one control period (`1 / control_rate` seconds).
    pub fn step_control(&mut self) {
        for _ in 0..self.config.params.steps_per_control() {
            self.step();
        }
    }

    /// Advances whole physics steps until at least `seconds` more have passed.
    pub fn run_for(&mut self, seconds: f64) {
        let end = self.step_index + (seconds * self.config.params.physics_rate).ceil() as u64;
        while self.step_index < end {
            self.step();
        }
    }

    fn apply_faults(&mut self) {
        let active = self.config.faults.active_at(self.time());
        let open: Vec<String> = self
            .physics
            .blocked()
            .filter(|b| !active.blocked.iter().any(|a| a == b))
            .map(str::to_owned)
            .collect();
        for name in open {
            self.physics.unblock(&name);
        }
        for name in &active.blocked {
            if let Some(passage) = self.world.passage(name) {
                self.physics.block(name, passage.a, passage.b);
            }
        }
        self.faults = active;
    }

    fn sample_sensors(&mut self, all: bool) {
        let p = &self.config.params;
        let t = self.time();
        let due = |rate: f64| all || self.step_index.is_multiple_of(p.period_steps(rate));
        let updates = SensorUpdates {
            pose: due(p.rates.pose),
            odometry: due(p.rates.odometry),
            laser: due(p.rates.laser),
            camera: due(p.rates.camera),
        };
        let truth = self.physics.robot_pose();
        if updates.pose {
            let l = &p.localization;
            let nx: f64 = self.localization_rng.sample(StandardNormal);
            let ny: f64 = self.localization_rng.sample(StandardNormal);
            let nh: f64 = self.localization_rng.sample(StandardNormal);
            self.pose = PoseEstimate {
                stamp: t,
                pose: Pose2::new(
                    truth.position.x + l.position_sigma * nx,
                    truth.position.y + l.position_sigma * ny,
                    truth.heading + l.heading_sigma * nh,
                ),
            };
        }
        if updates.odometry {
            self.odometry = self.odometer.reading(t);
        }
        if updates.laser {
            self.scan = laser::sample(
                &self.physics,
                &truth,
                &p.laser,
                &mut self.laser_rng,
                self.faults.laser,
                t,
            );
        }
        if updates.camera {
            let mut objects: Vec<(&str, Point2<f64>)> = self
                .world
                .objects
                .iter()
                .map(|o| (o.kind.as_str(), o.position))
                .collect();
            if let (Some(spec), Some(target)) = (&self.world.target, &self.target) {
                objects.push((spec.name.as_str(), target.position()));
            }
            self.detections = camera::detect(
                &self.physics,
                &truth,
                &p.camera,
                &objects,
                &mut self.camera_rng,
                self.faults.camera,
                t,
            );
        }
        self.updates = updates;
    }
}

impl RobotInterface for Sim {
    fn time(&self) -> f64 {
        Sim::time(self)
    }

    fn pose(&self) -> PoseEstimate {
        self.pose
    }

    fn odometry(&self) -> Odometry {
        self.odometry
    }

    fn scan(&self) -> &LaserScan {
        &self.scan
    }

    fn detections(&self) -> &Detections {
        &self.detections
    }

    fn command(&mut self, cmd: Twist) {
        self.command = cmd;
    }
}
