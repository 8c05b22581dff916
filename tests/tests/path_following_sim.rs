//! The planning crate driving the simulated robot: in world t1, the tour over the world's
//! targets is planned on an occupancy grid of its walls, each leg is planned by A* and
//! followed by pure pursuit on the pose estimate, and the robot never touches a wall.

use nalgebra::Point2;
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::geometry::Segment;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;
use sim::{RobotInterface, Sim, SimConfig, Twist, World};

/// Extra clearance kept from walls beyond the robot radius and half the wall thickness, m.
const MARGIN: f64 = 0.1;
/// Cell size of the planning grid, m.
const RESOLUTION: f64 = 0.05;

fn grid_of(world: &World, robot_radius: f64) -> OccupancyGrid {
    let walls: Vec<Segment> = world.walls.iter().map(|w| Segment::new(w.a, w.b)).collect();
    OccupancyGrid::from_geometry(
        Point2::origin(),
        Point2::new(world.width, world.height),
        RESOLUTION,
        &walls,
        &[],
        robot_radius + world.wall_thickness / 2.0 + MARGIN,
    )
    .expect("t1 gives a valid grid")
}

/// Drives one leg at the control rate; returns whether the follower arrived in time.
fn drive_leg(sim: &mut Sim, path: Vec<Point2<f64>>, params: PursuitParams, seconds: f64) -> bool {
    let mut follower = PathFollower::new(path, params).expect("valid follower");
    let end = sim.time() + seconds;
    while sim.time() < end {
        match follower.step(&sim.pose().pose.isometry()) {
            FollowStatus::Arrived => {
                sim.command(Twist::new(0.0, 0.0));
                sim.step_control();
                return true;
            }
            FollowStatus::Driving(cmd) => sim.command(Twist::new(cmd.linear, cmd.angular)),
        }
        sim.step_control();
    }
    false
}

#[test]
fn tour_of_world_t1_is_driven_without_collisions() {
    for seed in [1, 2, 3] {
        let world = World::builtin("t1").expect("world t1");
        let mut sim = Sim::new(world.clone(), SimConfig::with_seed(seed)).expect("sim");
        let robot = sim.params().robot.clone();
        let grid = grid_of(&world, robot.radius);
        let targets: Vec<Waypoint> = world
            .objects
            .iter()
            .filter(|o| o.kind == "target")
            .map(|o| Waypoint::new(o.name.clone(), o.position))
            .collect();
        assert!(targets.len() >= 3, "t1 has targets to visit");
        let start = sim.pose().pose.position;
        let problem = generate_problem(&grid, start, &targets, 4).expect("tour problem");
        let plan = plan_tour(&problem).expect("tour plan");
        let params = PursuitParams {
            limits: planning::skills::command::SpeedLimits {
                max_linear: robot.max_speed,
                max_angular: robot.max_turn_rate,
            },
            ..PursuitParams::default()
        };
        for &wp in &plan.order {
            let target = &problem.waypoints()[wp];
            let here = sim.pose().pose.position;
            let path = plan_path(&grid, here, target.position, 4).expect("leg path");
            assert!(
                drive_leg(&mut sim, path, params, 120.0),
                "seed {seed}: did not reach {} in time",
                target.name
            );
            let truth = sim.true_pose().position;
            assert!(
                (truth - target.position).norm() < 0.4,
                "seed {seed}: stopped {:.2} m from {}",
                (truth - target.position).norm(),
                target.name
            );
            assert_eq!(
                sim.collisions(),
                0,
                "seed {seed}: collision on the way to {}",
                target.name
            );
        }
        let elapsed = sim.time();
        assert!(
            elapsed >= plan.cost * 0.8 / robot.max_speed,
            "seed {seed}: {elapsed:.1} s is too fast for a {:.1} m tour",
            plan.cost
        );
    }
}
