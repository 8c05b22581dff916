//! Same seed and commands give the same episode bit for bit; the world's evolution does not
//! depend on sensor settings or on how often software reads the sensors.

use sim::{ModelParams, RobotInterface, Sim, SimConfig, Twist, World};

/// A fixed command pattern: drive, turn, reverse, at the 10 Hz control rate.
fn command_at(k: u64) -> Twist {
    match (k / 20) % 4 {
        0 => Twist::new(0.5, 0.0),
        1 => Twist::new(0.3, 0.8),
        2 => Twist::new(0.4, -0.6),
        _ => Twist::new(-0.2, 0.3),
    }
}

#[derive(PartialEq, Debug)]
struct Trace {
    poses: Vec<(u64, u64, u64)>,
    obstacles: Vec<(u64, u64)>,
    target: Vec<(u64, u64)>,
    ranges: Vec<u64>,
    detections: Vec<String>,
    odometry: Vec<(u64, u64)>,
    collisions: u32,
}

fn run(world: &str, config: SimConfig, reads_per_period: usize) -> Trace {
    let mut sim = Sim::new(World::builtin(world).unwrap(), config).unwrap();
    let mut t = Trace {
        poses: vec![],
        obstacles: vec![],
        target: vec![],
        ranges: vec![],
        detections: vec![],
        odometry: vec![],
        collisions: 0,
    };
    for k in 0..600 {
        for _ in 0..reads_per_period {
            let _ = (
                sim.scan().ranges.len(),
                sim.detections().items.len(),
                sim.pose(),
            );
        }
        sim.command(command_at(k));
        sim.step_control();
        let p = sim.true_pose();
        t.poses.push((
            p.position.x.to_bits(),
            p.position.y.to_bits(),
            p.heading.to_bits(),
        ));
        t.obstacles.extend(
            sim.obstacle_positions()
                .iter()
                .map(|o| (o.x.to_bits(), o.y.to_bits())),
        );
        t.target.extend(
            sim.target_position()
                .map(|o| (o.x.to_bits(), o.y.to_bits())),
        );
        t.ranges
            .extend(sim.scan().ranges.iter().map(|r| r.to_bits()));
        t.detections.push(format!("{:?}", sim.detections()));
        let o = sim.odometry();
        t.odometry
            .push((o.pose.position.x.to_bits(), o.pose.heading.to_bits()));
    }
    t.collisions = sim.collisions();
    t
}

#[test]
fn same_seed_same_episode_bit_for_bit() {
    for world in ["t2", "t4"] {
        let a = run(world, SimConfig::with_seed(11), 1);
        let b = run(world, SimConfig::with_seed(11), 1);
        assert!(a == b, "world {world} is not deterministic");
        let c = run(world, SimConfig::with_seed(12), 1);
        assert_ne!(a.ranges, c.ranges, "the seed must matter in {world}");
    }
}

#[test]
fn reading_sensors_more_often_changes_nothing() {
    assert_eq!(
        run("t2", SimConfig::with_seed(4), 0),
        run("t2", SimConfig::with_seed(4), 5)
    );
}

#[test]
fn sensor_settings_do_not_change_the_world() {
    let mut params = ModelParams::default();
    params.laser.noise_sigma = 0.2;
    params.laser.beams = 90;
    params.camera.detection_far = 0.9;
    let a = run("t2", SimConfig::with_seed(9), 1);
    let b = run(
        "t2",
        SimConfig {
            params,
            ..SimConfig::with_seed(9)
        },
        1,
    );
    assert_eq!(a.obstacles, b.obstacles);
    assert_eq!(a.poses, b.poses);
    assert_ne!(a.ranges, b.ranges);
}

#[test]
fn the_target_flees_and_stays_slower_than_the_robot() {
    let world = World::builtin("t4").unwrap();
    let start = world.target.as_ref().unwrap().start;
    let mut sim = Sim::new(
        world,
        SimConfig {
            robot_start: Some(sim::Pose2::new(start.x - 2.0, start.y, 0.0)),
            ..SimConfig::with_seed(2)
        },
    )
    .unwrap();
    let mut last = sim.target_position().unwrap();
    let mut fled = false;
    let limit = sim.params().target.flee_speed * sim.params().dt() + 1e-9;
    for _ in 0..100 {
        sim.step();
        let now = sim.target_position().unwrap();
        assert!(nalgebra::distance(&now, &last) <= limit);
        fled |= sim.target_fleeing();
        last = now;
    }
    assert!(fled, "the target saw the robot 2 m away and did not flee");
    assert!(nalgebra::distance(&last, &start) > 0.5);
}
