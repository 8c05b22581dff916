//! End-to-end navigation without the simulator: the tour of an office map planned on its
//! occupancy grid, each leg planned by A* and followed by pure pursuit on a kinematic
//! unicycle, keeping clear of every wall.

use nalgebra::{Isometry2, Point2, Vector2};
use planning::skills::command::VelocityCommand;
use planning::skills::path_following::{FollowStatus, PathFollower, PursuitParams};
use planning::solvers::geometry::Segment;
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::path_planner::plan_path;
use planning::solvers::tour::generator::generate_problem;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::Waypoint;

const ROBOT_RADIUS: f64 = 0.2;
const DT: f64 = 0.1;

/// A 20 m x 15 m floor: a corridor with rooms north and south, 1.2 m doors.
fn walls() -> Vec<Segment> {
    let s = |x0, y0, x1, y1| Segment::new(Point2::new(x0, y0), Point2::new(x1, y1));
    vec![
        s(0.0, 0.0, 20.0, 0.0),
        s(20.0, 0.0, 20.0, 15.0),
        s(20.0, 15.0, 0.0, 15.0),
        s(0.0, 15.0, 0.0, 0.0),
        s(0.0, 6.5, 4.4, 6.5),
        s(5.6, 6.5, 14.4, 6.5),
        s(15.6, 6.5, 20.0, 6.5),
        s(0.0, 8.5, 2.9, 8.5),
        s(4.1, 8.5, 9.4, 8.5),
        s(10.6, 8.5, 20.0, 8.5),
        s(7.0, 8.5, 7.0, 15.0),
        s(10.0, 0.0, 10.0, 6.5),
        s(14.0, 0.0, 14.0, 3.0),
    ]
}

fn grid() -> OccupancyGrid {
    let inflation = ROBOT_RADIUS + 0.1;
    OccupancyGrid::from_geometry(
        Point2::origin(),
        Point2::new(20.0, 15.0),
        0.05,
        &walls(),
        &[],
        inflation,
    )
    .expect("valid map")
}

/// One exact step of the unicycle model (arc of constant speed and turn rate).
fn unicycle(pose: &Isometry2<f64>, cmd: VelocityCommand, dt: f64) -> Isometry2<f64> {
    let theta = pose.rotation.angle();
    let p = pose.translation.vector;
    let next = if cmd.angular.abs() < 1e-9 {
        p + Vector2::new(theta.cos(), theta.sin()) * cmd.linear * dt
    } else {
        let r = cmd.linear / cmd.angular;
        let t1 = theta + cmd.angular * dt;
        p + Vector2::new(t1.sin() - theta.sin(), theta.cos() - t1.cos()) * r
    };
    Isometry2::new(next, theta + cmd.angular * dt)
}

fn clearance(walls: &[Segment], p: &Point2<f64>) -> f64 {
    walls
        .iter()
        .map(|w| w.distance_to(p))
        .fold(f64::INFINITY, f64::min)
}

/// Follows `path` from `pose`, returning the final pose and the closest approach to a wall.
fn drive(
    path: Vec<Point2<f64>>,
    mut pose: Isometry2<f64>,
    walls: &[Segment],
) -> (Isometry2<f64>, f64) {
    let params = PursuitParams::default();
    let mut follower = PathFollower::new(path, params).expect("valid follower");
    let mut closest = f64::INFINITY;
    for _ in 0..2000 {
        match follower.step(&pose) {
            FollowStatus::Arrived => return (pose, closest),
            FollowStatus::Driving(cmd) => {
                assert!(cmd.linear.abs() <= params.limits.max_linear + 1e-12);
                assert!(cmd.angular.abs() <= params.limits.max_angular + 1e-12);
                pose = unicycle(&pose, cmd, DT);
                closest = closest.min(clearance(walls, &Point2::from(pose.translation.vector)));
            }
        }
    }
    panic!("did not arrive, stuck at {pose:?}");
}

#[test]
fn tour_of_the_office_is_driven_without_touching_walls() {
    let g = grid();
    let walls = walls();
    let start = Isometry2::new(Vector2::new(1.5, 7.5), 0.0);
    let targets = [
        Waypoint::new("printer", Point2::new(3.0, 12.0)),
        Waypoint::new("lab", Point2::new(12.0, 3.0)),
        Waypoint::new("kitchen", Point2::new(17.0, 1.5)),
        Waypoint::new("desk", Point2::new(8.0, 4.0)),
        Waypoint::new("meeting", Point2::new(15.0, 12.0)),
    ];
    let problem = generate_problem(&g, Point2::new(1.5, 7.5), &targets, 4).expect("problem");
    let plan = plan_tour(&problem).expect("tour");
    assert_eq!(plan.order.len(), targets.len());
    let mut pose = start;
    let mut closest = f64::INFINITY;
    let mut driven = Vec::new();
    for &wp in &plan.order {
        let goal = problem.waypoints()[wp].position;
        let here = Point2::from(pose.translation.vector);
        let path = plan_path(&g, here, goal, 4).expect("path");
        for seg in path.windows(2) {
            assert!(
                g.segment_free(&seg[0], &seg[1]),
                "planned segment crosses an inflated cell"
            );
        }
        let (end, near) = drive(path, pose, &walls);
        assert!((Point2::from(end.translation.vector) - goal).norm() <= 0.15 + 1e-9);
        closest = closest.min(near);
        driven.push(problem.waypoints()[wp].name.clone());
        pose = end;
    }
    assert!(
        closest > ROBOT_RADIUS,
        "came within {closest:.3} m of a wall"
    );
    driven.sort();
    let mut names: Vec<String> = targets.iter().map(|t| t.name.clone()).collect();
    names.sort();
    assert_eq!(driven, names);
}

#[test]
fn follower_recovers_from_a_pose_facing_away() {
    let walls = walls();
    let g = grid();
    let start = Isometry2::new(Vector2::new(2.0, 7.5), std::f64::consts::PI);
    let goal = Point2::new(18.0, 7.5);
    let path = plan_path(&g, Point2::new(2.0, 7.5), goal, 4).expect("path");
    let (end, near) = drive(path, start, &walls);
    assert!((Point2::from(end.translation.vector) - goal).norm() <= 0.15 + 1e-9);
    assert!(near > ROBOT_RADIUS, "came within {near:.3} m of a wall");
}
