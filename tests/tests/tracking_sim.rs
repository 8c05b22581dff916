//! The planning crate's tracking skill on the simulator's scans: in world t4 the robot
//! drives after the evasive target (on paths planned to its true position, which only this
//! test knows), every scan is converted to planning's type and read with the pose estimate,
//! and whenever the target is in line of sight and laser range its true bearing is among
//! the candidates on most frames, while target-sized candidates elsewhere stay rare. An
//! episode ends when the robot catches the target (inside it, every beam sees the target).

use nalgebra::Point2;
use planning::skills::command::SpeedLimits;
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::skills::tracking::{SensorNoise, Tracker, TrackerParams};
use planning::solvers::geometry::Segment;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::raycast::WallMap;
use sim::{RobotInterface, Sim, SimConfig, Twist, World};
use tasks::common::scan::scan;

/// Clearance kept from walls beyond the robot radius and half the wall thickness, m.
const MARGIN: f64 = 0.1;
/// Cell size of the driving grid, m.
const RESOLUTION: f64 = 0.1;
/// Seconds between two plans to the target's current position.
const REPLAN: f64 = 2.0;

/// Per seed: (frames with the target in sight, frames where a candidate matched it, other
/// candidates no wider than a target).
fn chase(seed: u64) -> (usize, usize, usize) {
    let world = World::builtin("t4").expect("world t4");
    let mut sim = Sim::new(world.clone(), SimConfig::with_seed(seed)).expect("sim");
    let params = sim.params().clone();
    let radius = world.target.as_ref().expect("t4 has a target").radius;
    let walls: Vec<Segment> = world.walls.iter().map(|w| Segment::new(w.a, w.b)).collect();
    let grid = OccupancyGrid::from_geometry(
        Point2::origin(),
        Point2::new(world.width, world.height),
        RESOLUTION,
        &walls,
        &[],
        params.robot.radius + world.wall_thickness / 2.0 + MARGIN,
    )
    .expect("t4 gives a valid grid");
    let noise = SensorNoise {
        range_sigma: params.laser.noise_sigma,
        position_sigma: params.localization.position_sigma,
        heading_sigma: params.localization.heading_sigma,
    };
    let mut tracker = Tracker::new(
        WallMap::new(&walls, world.wall_thickness),
        TrackerParams::from_noise(&noise),
    );
    let pursuit = PursuitParams {
        limits: SpeedLimits {
            max_linear: params.robot.max_speed,
            max_angular: params.robot.max_turn_rate,
        },
        ..PursuitParams::default()
    };
    let (mut seen, mut matched, mut others) = (0, 0, 0);
    let mut follower: Option<PathFollower> = None;
    let mut next_plan = 0.0;
    while sim.time() < 60.0 {
        let here = sim.pose().pose.position;
        let target = sim.target_position().expect("t4 has a target");
        if sim.time() >= next_plan {
            next_plan = sim.time() + REPLAN;
            follower = plan_path(&grid, here, target, 4)
                .ok()
                .and_then(|path| PathFollower::new(path, pursuit).ok());
        }
        let cmd = match follower
            .as_mut()
            .map(|f| f.step(&sim.pose().pose.isometry()))
        {
            Some(FollowStatus::Driving(c)) => Twist::new(c.linear, c.angular),
            _ => Twist::new(0.0, 0.0),
        };
        sim.command(cmd);
        sim.step_control();
        if !sim.updates().laser {
            continue;
        }
        let truth = sim.true_pose();
        let target = sim.target_position().expect("t4 has a target");
        let d = (target - truth.position).norm();
        if d < params.target.catch_distance {
            break;
        }
        let scan = scan(sim.scan());
        let found = tracker.update(&scan, &sim.pose().pose.isometry());
        let bearing = (target - truth.position)
            .y
            .atan2((target - truth.position).x);
        let tolerance = (radius / d).asin() + 3f64.to_radians();
        let hits = |c: &&planning::skills::tracking::Candidate| {
            planning::skills::angles::wrap_angle(c.bearing + truth.heading - bearing).abs()
                <= tolerance
        };
        others += found
            .iter()
            .filter(|c| !hits(c) && c.width <= 3.0 * radius)
            .count();
        let in_sight = d > 0.5 && d < params.laser.range_max - 1.0;
        if in_sight && sim.line_of_sight(truth.position, target) {
            seen += 1;
            matched += usize::from(found.iter().any(|c| hits(&c)));
        }
    }
    (seen, matched, others)
}

#[test]
fn target_bearing_is_among_the_candidates_when_in_sight() {
    for seed in 0..8 {
        let (seen, matched, others) = chase(seed);
        eprintln!(
            "seed {seed}: target matched on {matched} of {seen} frames in sight, {others} other target-sized candidates"
        );
        assert!(
            seen >= 50,
            "seed {seed}: target in sight on only {seen} frames"
        );
        assert!(
            matched * 10 >= seen * 9,
            "seed {seed}: matched on {matched} of {seen} frames"
        );
        assert!(
            others * 20 <= seen,
            "seed {seed}: {others} target-sized candidates elsewhere"
        );
    }
}
