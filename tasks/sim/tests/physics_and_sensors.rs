//! Sensors against known geometry, a scan's exact trip through its ROS message, camera occlusion, collision counting and faults.

use nalgebra::Point2;
use sim::{
    Fault, FaultKind, FaultPlan, ModelParams, Pose2, RobotInterface, Sim, SimConfig, Twist, World,
};

const ROOM: &str = r#"
name = "room"
width = 4.0
height = 4.0
robot_start = [2.0, 2.0, 0.0]
walls = [
  [0.0, 0.0, 4.0, 0.0],
  [4.0, 0.0, 4.0, 4.0],
  [4.0, 4.0, 0.0, 4.0],
  [0.0, 4.0, 0.0, 0.0],
]
"#;

fn exact_params() -> ModelParams {
    let mut p = ModelParams::default();
    p.laser.noise_sigma = 0.0;
    p.laser.dropout_probability = 0.0;
    p.camera.detection_near = 1.0;
    p.camera.detection_far = 1.0;
    p.camera.recognition_near = 1.0;
    p.camera.recognition_far = 1.0;
    p.camera.false_positive_rate = 0.0;
    p.camera.bearing_sigma = 0.0;
    p.camera.bearing_sigma_per_metre = 0.0;
    p.camera.distance_sigma_fraction = 0.0;
    p
}

fn sim_in(text: &str, params: ModelParams, faults: FaultPlan) -> Sim {
    let world = World::parse(text, "test.toml").unwrap();
    Sim::new(
        world,
        SimConfig {
            params,
            faults,
            ..SimConfig::with_seed(1)
        },
    )
    .unwrap()
}

#[test]
fn laser_ranges_match_the_room_geometry() {
    let sim = sim_in(ROOM, exact_params(), FaultPlan::none());
    let scan = sim.scan();
    assert_eq!(scan.ranges.len(), 360);
    // Inner wall faces are 2.0 - 0.05 m from the centre.
    let inner = 1.95;
    for (i, &r) in scan.ranges.iter().enumerate() {
        let a = scan.angle(i);
        let expected = inner / a.cos().abs().max(a.sin().abs());
        assert!(
            (r - expected).abs() < 1e-3,
            "beam {i} at {a}: {r} vs {expected}"
        );
    }
}

#[test]
fn a_scan_reads_back_exactly_from_its_ros_message() {
    // with noise and dropped beams, as the tasks' laser has them
    let mut params = ModelParams::default();
    params.laser.dropout_probability = 0.1;
    let mut sim = sim_in(ROOM, params, FaultPlan::none());
    sim.command(Twist::new(0.2, 0.3));
    for _ in 0..10 {
        sim.run_for(0.1);
        let scan = sim.scan().clone();
        let back = sim::bridge::convert::scan(&sim::bridge::convert::laser_scan(&scan, 0.1));
        // the topic-service nodes read the numbers the trees read
        let bits =
            |s: &sim::LaserScan| -> Vec<u64> { s.ranges.iter().map(|r| r.to_bits()).collect() };
        assert_eq!(bits(&back), bits(&scan));
        assert_eq!(
            (
                back.angle_min,
                back.angle_increment,
                back.range_min,
                back.range_max
            ),
            (
                scan.angle_min,
                scan.angle_increment,
                scan.range_min,
                scan.range_max
            )
        );
    }
}

#[test]
fn laser_reports_infinity_beyond_range_and_noise_is_bounded() {
    let mut p = exact_params();
    p.laser.range_max = 1.0;
    let sim = sim_in(ROOM, p, FaultPlan::none());
    assert!(sim.scan().ranges.iter().all(|r| r.is_infinite()));
    let mut p = ModelParams::default();
    p.laser.dropout_probability = 0.0;
    let sim = sim_in(ROOM, p, FaultPlan::none());
    let front = sim.scan().ranges[180];
    assert!(front != 1.95 && (front - 1.95).abs() < 0.06, "{front}");
}

const OCCLUDED: &str = r#"
name = "occluded"
width = 8.0
height = 4.0
robot_start = [1.0, 2.0, 0.0]
walls = [
  [4.0, 0.5, 4.0, 1.5],
]

[[object]]
name = "behind_wall"
kind = "target"
position = [6.0, 1.0]

[[object]]
name = "in_view"
kind = "box"
position = [5.0, 3.0]
"#;

#[test]
fn walls_occlude_the_camera() {
    let sim = sim_in(OCCLUDED, exact_params(), FaultPlan::none());
    let d = sim.detections();
    assert!(d.valid);
    let labels: Vec<&str> = d.items.iter().map(|i| i.label.as_str()).collect();
    assert_eq!(labels, ["box"], "the target is behind the wall");
    let seen = &d.items[0];
    let expected = (1.0f64).atan2(4.0);
    assert!((seen.bearing - expected).abs() < 1e-9, "{}", seen.bearing);
    assert!((seen.distance - 17f64.sqrt()).abs() < 1e-9);
}

#[test]
fn objects_outside_the_field_of_view_are_not_detected() {
    let text = OCCLUDED.replace(
        "robot_start = [1.0, 2.0, 0.0]",
        "robot_start = [1.0, 2.0, 3.14159]",
    );
    let sim = sim_in(&text, exact_params(), FaultPlan::none());
    assert!(sim.detections().items.is_empty());
}

#[test]
fn driving_into_a_wall_counts_one_collision_and_stops_at_the_wall() {
    let mut sim = sim_in(ROOM, ModelParams::default(), FaultPlan::none());
    sim.command(Twist::new(0.5, 0.0));
    sim.run_for(8.0);
    assert_eq!(sim.collisions(), 1);
    assert!(sim.in_contact());
    let x = sim.true_pose().position.x;
    assert!(x < 3.95 - 0.2 + 0.02 && x > 3.6, "x = {x}");
    sim.command(Twist::new(-0.3, 0.0));
    sim.run_for(2.0);
    assert!(!sim.in_contact());
    sim.command(Twist::new(0.5, 0.0));
    sim.run_for(4.0);
    assert_eq!(sim.collisions(), 2);
}

#[test]
fn a_moving_obstacle_hitting_a_still_robot_is_a_collision() {
    let text = format!(
        "{ROOM}\n[[obstacle]]\nname = \"walker\"\nradius = 0.25\nspeed = 0.3\npatrol = [[0.5, 2.0], [3.5, 2.0]]\n"
    );
    let text = text.replace(
        "robot_start = [2.0, 2.0, 0.0]",
        "robot_start = [2.0, 1.9, 0.0]",
    );
    let mut sim = sim_in(&text, ModelParams::default(), FaultPlan::none());
    assert_eq!(sim.collisions(), 0);
    sim.run_for(10.0);
    assert!(sim.collisions() >= 1);
}

#[test]
fn acceleration_and_speed_limits_hold() {
    let mut sim = sim_in(ROOM, ModelParams::default(), FaultPlan::none());
    sim.command(Twist::new(5.0, 9.0));
    sim.step();
    let a = sim.applied_velocity();
    assert!((a.v - 0.05).abs() < 1e-12 && (a.omega - 0.15).abs() < 1e-12);
    sim.run_for(2.0);
    let a = sim.applied_velocity();
    assert_eq!((a.v, a.omega), (0.5, 1.5));
}

#[test]
fn faults_stall_the_wheels_and_blind_the_sensors() {
    let plan = FaultPlan {
        faults: vec![
            Fault {
                kind: FaultKind::ActuatorStall,
                start: 0.0,
                duration: 1.0,
            },
            Fault {
                kind: FaultKind::LaserDropout,
                start: 0.0,
                duration: 1.0,
            },
            Fault {
                kind: FaultKind::CameraDropout,
                start: 0.0,
                duration: 1.0,
            },
        ],
    };
    let mut sim = sim_in(OCCLUDED, exact_params(), plan);
    sim.command(Twist::new(0.3, 0.0));
    sim.run_for(0.5);
    assert_eq!(sim.true_pose().position, Point2::new(1.0, 2.0));
    assert!(sim.scan().ranges.iter().all(|r| r.is_nan()));
    assert!(!sim.detections().valid && sim.detections().items.is_empty());
    sim.run_for(1.0);
    assert!(sim.true_pose().position.x > 1.05);
    assert!(sim.scan().ranges.iter().any(|r| r.is_finite()));
    assert!(sim.detections().valid);
}

#[test]
fn a_blocked_passage_appears_on_schedule() {
    let world = World::builtin("t1").unwrap();
    let door = world.passage("door_n").unwrap().clone();
    let below = Pose2::new(10.0, 7.5, std::f64::consts::FRAC_PI_2);
    let plan = FaultPlan {
        faults: vec![Fault {
            kind: FaultKind::BlockedPassage("door_n".into()),
            start: 1.0,
            duration: f64::INFINITY,
        }],
    };
    let mut sim = Sim::new(
        world,
        SimConfig {
            params: exact_params(),
            faults: plan,
            robot_start: Some(below),
            ..SimConfig::with_seed(3)
        },
    )
    .unwrap();
    // Beam 180 points along the heading (north, through the door).
    let open = sim.scan().ranges[180];
    assert!(open > 5.0, "door open: {open}");
    sim.run_for(1.2);
    let closed = sim.scan().ranges[180];
    assert!(
        (closed - (door.a.y - 7.5 - 0.05)).abs() < 0.01,
        "door closed: {closed}"
    );
    assert_eq!(sim.active_faults().blocked, ["door_n"]);
}

#[test]
fn obstacles_slower_than_the_robot_are_required() {
    let text = format!(
        "{ROOM}\n[[obstacle]]\nname = \"fast\"\nradius = 0.25\nspeed = 0.9\npatrol = [[0.5, 1.0], [3.5, 1.0]]\n"
    );
    let world = World::parse(&text, "fast.toml").unwrap();
    let e = Sim::new(world, SimConfig::with_seed(0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("slower"), "{e}");
}

#[test]
fn a_scenario_places_objects_and_sets_starts_and_phases() {
    let text = format!(
        "{ROOM}\n[[obstacle]]\nname = \"walker\"\nradius = 0.1\nspeed = 0.3\npatrol = [[0.5, 3.0], [3.5, 3.0]]\n\n[[obstacle]]\nname = \"ball\"\nradius = 0.1\nspeed = 0.3\nbounce_start = [1.0, 1.0]\nbounce_heading = 0.0\n\n[target]\nname = \"runner\"\nstart = [3.0, 1.0]\nradius = 0.2\n"
    );
    let mut world = World::parse(&text, "test.toml").unwrap();
    // phase 0 is the first waypoint; a quarter of the 6 m loop is the middle of the first leg
    let first = Sim::new(world.clone(), SimConfig::with_seed(1)).unwrap();
    assert_eq!(first.obstacle_positions()[0], Point2::new(0.5, 3.0));
    world.set_obstacle_phase("walker", 0.25).unwrap();
    world.set_target_start(Point2::new(1.0, 3.5)).unwrap();
    world
        .place_object("box", "target", Point2::new(3.5, 0.5))
        .unwrap();
    let sim = Sim::new(world.clone(), SimConfig::with_seed(1)).unwrap();
    let walker = sim.obstacle_positions()[0];
    assert!((walker - Point2::new(2.0, 3.0)).norm() < 1e-12, "{walker}");
    assert_eq!(sim.target_position(), Some(Point2::new(1.0, 3.5)));
    assert_eq!(sim.world().object("box").unwrap().kind, "target");
    // bad placements are errors naming what was wrong
    assert!(world.set_obstacle_phase("ball", 0.5).is_err());
    assert!(world.set_obstacle_phase("walker", 1.0).is_err());
    assert!(world.set_obstacle_phase("nobody", 0.1).is_err());
    assert!(world.set_target_start(Point2::new(5.0, 1.0)).is_err());
    let err = world
        .place_object("box", "target", Point2::new(-1.0, 1.0))
        .unwrap_err();
    assert!(err.to_string().contains("box"), "{err}");
    assert!(
        World::parse(
            &text.replace("speed = 0.3\nbounce", "speed = 0.3\nphase = 0.5\nbounce"),
            "t.toml"
        )
        .is_err()
    );
}
