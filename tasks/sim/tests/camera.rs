//! The camera's labels: worlds without a look-alike pair see exactly what they saw before the
//! look-alike was modelled, and the decoy and target are confused as often as the exported
//! parameters say, more often the farther they are.

use sim::{FaultPlan, ModelParams, RobotInterface, Sim, SimConfig, World};

/// A room with a target and a box in view of the robot, and no decoy.
const NO_DECOY: &str = r#"
name = "no_decoy"
width = 10.0
height = 4.0
robot_start = [1.0, 2.0, 0.0]
walls = [
  [0.0, 0.0, 10.0, 0.0],
  [10.0, 0.0, 10.0, 4.0],
  [10.0, 4.0, 0.0, 4.0],
  [0.0, 4.0, 0.0, 0.0],
]

[[object]]
name = "near_target"
kind = "target"
position = [2.5, 2.0]

[[object]]
name = "box"
kind = "box"
position = [4.5, 2.6]

[[object]]
name = "far_target"
kind = "target"
position = [6.5, 1.2]
"#;

/// FNV-1a over the bytes of every label, bearing and distance of `frames` camera frames.
fn fingerprint(sim: &mut Sim, frames: usize) -> (u64, usize, usize, usize) {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            hash ^= u64::from(*b);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let (mut targets, mut boxes, mut unknown) = (0, 0, 0);
    for _ in 0..frames {
        sim.step_control();
        for d in &sim.detections().items {
            eat(d.label.as_bytes());
            eat(&d.bearing.to_bits().to_le_bytes());
            eat(&d.distance.to_bits().to_le_bytes());
            match d.label.as_str() {
                "target" => targets += 1,
                "box" => boxes += 1,
                _ => unknown += 1,
            }
        }
    }
    (hash, targets, boxes, unknown)
}

#[test]
fn worlds_without_a_decoy_see_what_they_saw_before() {
    let world = World::parse(NO_DECOY, "no_decoy.toml").unwrap();
    let mut sim = Sim::new(world, SimConfig::with_seed(7)).unwrap();
    // Recorded before the look-alike confusion was modelled.
    assert_eq!(
        fingerprint(&mut sim, 400),
        (11_859_347_033_869_516_411, 443, 212, 128)
    );
}

/// A room with the target left of the robot's heading and the decoy right of it, both at
/// `distance`.
fn look_alike_room(distance: f64) -> String {
    let (dx, dy) = (distance * 0.3f64.cos(), distance * 0.3f64.sin());
    format!(
        r#"
name = "look_alike"
width = 12.0
height = 8.0
robot_start = [1.0, 4.0, 0.0]
walls = [[0.0, 0.0, 12.0, 0.0], [12.0, 0.0, 12.0, 8.0], [12.0, 8.0, 0.0, 8.0], [0.0, 8.0, 0.0, 0.0]]

[[object]]
name = "target"
kind = "target"
position = [{tx}, {ty}]

[[object]]
name = "decoy"
kind = "decoy"
position = [{tx}, {dy}]
"#,
        tx = 1.0 + dx,
        ty = 4.0 + dy,
        dy = 4.0 - dy,
    )
}

/// Label counts `(own, other, unknown)` of the target (left) and the decoy (right) over
/// `frames` frames with certain detection and no spurious detections.
fn label_counts(distance: f64, frames: usize) -> [[usize; 3]; 2] {
    let mut params = ModelParams::default();
    params.camera.detection_near = 1.0;
    params.camera.detection_far = 1.0;
    params.camera.false_positive_rate = 0.0;
    let world = World::parse(&look_alike_room(distance), "look_alike.toml").unwrap();
    let config = SimConfig {
        params,
        faults: FaultPlan::none(),
        ..SimConfig::with_seed(3)
    };
    let mut sim = Sim::new(world, config).unwrap();
    let mut counts = [[0; 3]; 2];
    for _ in 0..frames {
        sim.step_control();
        let frame = sim.detections();
        assert_eq!(frame.items.len(), 2, "both objects are seen in every frame");
        for d in &frame.items {
            let (object, own, other) = if d.bearing > 0.0 {
                (0, "target", "decoy")
            } else {
                (1, "decoy", "target")
            };
            let column = match d.label.as_str() {
                l if l == own => 0,
                l if l == other => 1,
                _ => 2,
            };
            counts[object][column] += 1;
        }
    }
    counts
}

#[test]
fn the_decoy_and_the_target_are_confused_as_the_parameters_say() {
    let camera = ModelParams::default().camera;
    let frames = 3000;
    let mut confusion = Vec::new();
    for distance in [1.5, 3.5, 5.5] {
        let l = camera.look_alike_labels(distance);
        let counts = label_counts(distance, frames);
        for object in counts {
            for (count, p) in object.iter().zip([l.own, l.other, l.unknown]) {
                let observed = *count as f64 / frames as f64;
                let sigma = (p * (1.0 - p) / frames as f64).sqrt();
                assert!(
                    (observed - p).abs() < 4.5 * sigma + 1e-9,
                    "at {distance} m: observed {observed}, expected {p} ({counts:?})"
                );
            }
        }
        confusion.push(counts[1][1]);
    }
    assert!(
        confusion.windows(2).all(|w| w[0] < w[1]),
        "the decoy is taken for the target more often farther away: {confusion:?}"
    );
}

#[test]
fn world_t3_holds_the_decoy_and_the_two_areas() {
    let world = World::builtin("t3").unwrap();
    let kinds: Vec<&str> = world.objects.iter().map(|o| o.kind.as_str()).collect();
    assert!(
        kinds.contains(&"target") && kinds.contains(&"decoy"),
        "{kinds:?}"
    );
    for area in ["explore_a", "explore_b"] {
        assert!(world.areas.iter().any(|a| a.name == area), "{area}");
    }
}
