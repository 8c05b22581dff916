//! Task 4 end to end: the grid abstraction keeps world t4's doors passable, the target's
//! motion model explains the simulator's target clearly better than a uniform model does,
//! the three implementations catch the target (the two trees with the same chase), an
//! episode repeats bit for bit, the three take the same decisions, the comparison driver
//! takes them too, and a laser dropout burst spreads the belief and the chase resumes
//! after it. (The full
//! acceptance sweep is `harness eval --task t4`.)

mod common;

use std::rc::Rc;

use nalgebra::{Point2, Vector2};
use sim::{Fault, FaultKind, FaultPlan, Recording, SimConfig, World};
use tasks::interface::Decision;
use tasks::runner::RunOptions;
use tasks::t4_chasing::domain::{self, Belief, CellMap, ChaseModel, Observation, Reading};
use tasks::t4_chasing::driver::{Chooser, drive};
use tasks::{Approach, Task};

/// The seeds checked here.
const SEEDS: [u64; 2] = [3, 7];

/// The seeds on which the three must take the same decisions.
const EQUIVALENCE_SEEDS: std::ops::Range<u64> = 0..20;

fn cells() -> (World, Rc<CellMap>) {
    let world = World::builtin("t4").expect("world t4");
    let params = SimConfig::with_seed(0).params;
    let map = world.known_map(|_| false);
    let cells = CellMap::new(&map, params.robot.radius, params.laser.range_max);
    (world, Rc::new(cells))
}

/// The cell map's tables are those of a cast per pair of centres (the map's own cast, no
/// shared view) and of [`Reading::of`] per offset, bit for bit.
#[test]
fn the_cells_sight_lines_and_readings_are_the_direct_ones() {
    let (world, cells) = cells();
    let range = SimConfig::with_seed(0).params.laser.range_max;
    let walls = tasks::common::walls::wall_map(&world.known_map(|_| false));
    let n = cells.len() as u32;
    for a in 0..n {
        for b in a..n {
            let (from, d) = (cells.centre(a), cells.centre(b) - cells.centre(a));
            let sees = a == b
                || (d.norm() <= range && walls.cast(&from, d.y.atan2(d.x), d.norm()).is_none());
            assert_eq!(
                (cells.visible(a, b), cells.visible(b, a)),
                (sees, sees),
                "{a} {b}"
            );
            assert_eq!(cells.reading(a, b), Reading::of(d), "{a} {b}");
            let back = cells.centre(a) - cells.centre(b);
            assert_eq!(cells.reading(b, a), Reading::of(back), "{b} {a}");
        }
    }
}

#[test]
fn every_door_is_passable_on_the_cells() {
    let (world, cells) = cells();
    assert_eq!(cells.len(), 1007);
    let n = cells.len() as u32;
    assert!(
        (0..n).all(|c| cells.distance(0, c) != u16::MAX),
        "connected"
    );
    for door in &world.passages {
        let mid = Point2::from((door.a.coords + door.b.coords) / 2.0);
        let side = Vector2::new(0.0, 0.5);
        let (a, b) = (mid - side, mid + side);
        let (ca, cb) = (cells.cell_of(&a).unwrap(), cells.cell_of(&b).unwrap());
        assert!(
            nalgebra::distance(&cells.centre(ca), &a) < 1e-9,
            "{}",
            door.name
        );
        assert!(
            nalgebra::distance(&cells.centre(cb), &b) < 1e-9,
            "{}",
            door.name
        );
        assert_eq!(cells.distance(ca, cb), 2, "{}", door.name);
    }
}

#[test]
fn the_motion_model_explains_the_simulated_target_better_than_chance() {
    let (_, cells) = cells();
    let params = SimConfig::with_seed(0).params;
    let model = ChaseModel::new(cells.clone(), &params);
    let options = RunOptions {
        trace: true,
        ..RunOptions::default()
    };
    // One sample per second of the physics' 20 Hz trace.
    let per_second = params.physics_rate as usize;
    for seed in SEEDS {
        let trace = common::episode(Task::T4, Approach::StructuralBt, seed, &options)
            .trace
            .expect("a trace");
        let (mut model_ll, mut uniform_ll, mut steps, mut unexplained) = (0.0, 0.0, 0, 0);
        let cell = |p: &Point2<f64>| cells.cell_of(p).expect("on the map");
        for i in (0..trace.target.len().saturating_sub(per_second)).step_by(per_second) {
            let (robot, from) = (cell(&trace.robot[i]), cell(&trace.target[i]));
            let to = cell(&trace.target[i + per_second]);
            let p: f64 = model
                .target_moves(robot, from, 1.0)
                .iter()
                .filter(|m| m.0 == to)
                .map(|m| m.1)
                .sum();
            let options = cells.open_moves(from).count() + 1;
            let neighbour = to == from || cells.open_moves(from).any(|m| m.1 == to);
            if !neighbour {
                unexplained += 1;
                continue;
            }
            steps += 1;
            model_ll += p.ln();
            uniform_ll += (1.0 / options as f64).ln();
        }
        eprintln!(
            "seed {seed}: {steps} steps, log-likelihood {model_ll:.1} (uniform {uniform_ll:.1}), {unexplained} moves beyond a neighbour"
        );
        assert!(steps >= 20, "seed {seed}: {steps} steps");
        assert!(
            unexplained * 20 <= steps,
            "seed {seed}: {unexplained} jumps"
        );
        // At least a factor 2 per step on average.
        assert!(
            model_ll - uniform_ll >= steps as f64 * 2f64.ln(),
            "seed {seed}: {model_ll} vs {uniform_ll}"
        );
    }
}

#[test]
fn the_implementations_catch_the_target_and_the_trees_agree_step_for_step() {
    for seed in SEEDS {
        let results = common::the_three(Task::T4, seed);
        for r in &results {
            assert!(r.success, "seed {seed} {}: {:?}", r.approach, r.reason);
            assert_eq!(r.collisions, 0, "seed {seed} {}", r.approach);
            let caught = r.metrics["time_to_catch"].as_f64().expect("a catch time");
            eprintln!("seed {seed} {}: caught after {caught:.1} s", r.approach);
        }
        // The two trees tick the same leaves in the same order: the same chase.
        let [_, classical, structural] = &results[..] else {
            unreachable!("three approaches")
        };
        assert_eq!(classical.metrics, structural.metrics, "seed {seed}");
    }
}

#[test]
fn an_episode_repeats_bit_for_bit_with_its_recording() {
    let options = RunOptions {
        record: true,
        ..RunOptions::default()
    };
    for (approach, stream) in [
        (Approach::StructuralBt, "/events/bt"),
        (Approach::TopicService, "/events/topics"),
    ] {
        let a = common::episode(Task::T4, approach, SEEDS[0], &options);
        let b = common::episode(Task::T4, approach, SEEDS[0], &options);
        assert_eq!(a.to_json(), b.to_json(), "{approach}");
        let recording = a.recording.expect("a recording");
        assert!(recording == b.recording.expect("a recording"), "{approach}");
        let text = String::from_utf8_lossy(&recording);
        assert!(
            text.contains(stream) && text.contains("/events/belief"),
            "{approach}"
        );
    }
}

#[test]
fn a_dropped_scan_spreads_the_belief_and_a_reading_gathers_it_again() {
    let (_, cells) = cells();
    let model = ChaseModel::new(cells.clone(), &SimConfig::with_seed(0).params);
    let mut belief = Belief::new(&model, 1);
    let robot = cells.cell_of(&Point2::new(1.5, 7.5)).unwrap();
    let seen = Observation {
        robot,
        reading: Some(Reading::Seen { sector: 0, band: 1 }),
        caught: false,
    };
    for t in 0..5 {
        belief.update(&model, &seen, f64::from(t)).unwrap();
    }
    let gathered = belief.support();
    let blind = Observation {
        reading: None,
        ..seen
    };
    for t in 5..25 {
        belief.update(&model, &blind, f64::from(t)).unwrap();
    }
    let spread = belief.support();
    for t in 25..30 {
        belief.update(&model, &seen, f64::from(t)).unwrap();
    }
    let again = belief.support();
    eprintln!("cells: {gathered} seen, {spread} after 20 s blind, {again} seen again");
    assert!(2 * spread >= 3 * gathered, "{gathered} -> {spread}");
    assert!(again < spread, "{spread} -> {again}");
}

#[test]
fn the_target_model_does_not_depend_on_how_a_clock_rounds_a_duration() {
    use rand::SeedableRng;
    let (_, cells) = cells();
    let model = ChaseModel::new(cells.clone(), &SimConfig::with_seed(0).params);
    let robot = cells.cell_of(&Point2::new(1.5, 7.5)).unwrap();
    let target = cells.cell_of(&Point2::new(4.5, 7.5)).unwrap();
    let walk = |duration: f64| {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        (0..200)
            .map(|_| model.sample_target(robot, target, duration, &mut rng))
            .collect::<Vec<_>>()
    };
    // A second between two f64 simulated times, against the same second between two
    // nanosecond stamps: rounded up or down, it is one step of the model.
    let (from, to) = (0.1 * 13.0, 0.1 * 23.0);
    assert!(to - from > 1.0, "{}", to - from);
    assert_eq!(walk(to - from), walk(1.0));
    assert_eq!(walk(1.0 + 1e-12), walk(1.0));
    assert_eq!(walk(1.0 - 1e-12), walk(1.0));
    assert_eq!(walk(1e-12), walk(0.0));
    assert_ne!(walk(1.5), walk(1.0), "a longer duration takes another step");
}

#[test]
fn a_laser_dropout_burst_spreads_the_belief_and_the_chase_resumes_after_it() {
    // Seed 3 is caught at 25.8 s without the fault, its target first seen at 4.9 s: the
    // burst starts at 8 s and lasts 10 s, so the chase has to resume after it.
    let (start, duration) = (8.0, 10.0);
    let options = RunOptions {
        record: true,
        faults: FaultPlan {
            faults: vec![Fault {
                kind: FaultKind::LaserDropout,
                start,
                duration,
            }],
        },
        ..RunOptions::default()
    };
    let end = start + duration;
    for approach in Approach::ALL {
        let r = common::episode(Task::T4, approach, SEEDS[0], &options);
        assert!(r.success, "{approach}: {:?}", r.reason);
        let recording = Recording::from_bytes(r.recording.as_ref().expect("a recording"))
            .expect("the recording reads back");
        let beliefs = recording.events("belief").expect("belief events");
        let cells = |from: f64, to: f64| {
            beliefs
                .iter()
                .filter(|(t, _)| *t >= from && *t < to)
                .map(|(_, b)| b["cells"].as_u64().expect("a cell count"))
                .collect::<Vec<_>>()
        };
        let before = *cells(0.0, start).last().expect("a belief before the burst");
        let during = cells(start, end);
        let widest = during
            .iter()
            .copied()
            .max()
            .expect("beliefs during the burst");
        eprintln!("{approach}: {before} cells before the burst, up to {widest} during it");
        assert!(2 * widest >= 3 * before, "{approach}: {before} -> {widest}");
        let moves_after = r
            .decisions
            .iter()
            .filter(|d| d.time > end && matches!(d.decision, Decision::Move { .. }))
            .count();
        assert!(moves_after > 0, "{approach}: no move after the burst");
        let caught = r.metrics["time_to_catch"].as_f64().expect("a catch time");
        assert!(
            caught > end,
            "{approach}: caught at {caught} s, during the burst"
        );
    }
}

#[test]
fn the_three_take_the_same_decisions() {
    for seed in EQUIVALENCE_SEEDS {
        let runs = common::the_three(Task::T4, seed);
        assert_eq!(
            common::partings(Task::T4, &runs),
            [None, None],
            "seed {seed}: topic-service or structural-bt parts from classical-bt"
        );
    }
}

#[test]
fn the_comparison_driver_takes_the_implementations_decisions() {
    // The report's catch-time ratio sets the implementations' episodes beside the driver's
    // greedy chase; the driver with DESPOT must then be the implementations' chase, so that
    // its pilots measure what the report measures.
    for seed in SEEDS {
        let run = common::episode(
            Task::T4,
            Approach::ClassicalBt,
            seed,
            &RunOptions::default(),
        );
        let driven = drive(seed, Chooser::Despot(domain::TRIALS)).expect("the episode runs");
        assert!(driven.success, "seed {seed}");
        assert_eq!(
            driven.time_to_catch,
            run.metrics["time_to_catch"].as_f64(),
            "seed {seed}"
        );
        assert_eq!(driven.plans, run.decisions.len(), "seed {seed}");
    }
}

#[test]
#[ignore = "a pilot of several minutes"]
fn pilot_of_the_trial_count() {
    let choosers = [
        Chooser::Greedy,
        Chooser::Despot(1),
        Chooser::Despot(5),
        Chooser::Despot(10),
        Chooser::Despot(20),
        Chooser::Despot(40),
    ];
    for chooser in choosers {
        let drives: Vec<_> = (0..50)
            .map(|seed| drive(seed, chooser).expect("the episode runs"))
            .collect();
        let caught: Vec<f64> = drives
            .iter()
            .filter(|d| d.success)
            .filter_map(|d| d.time_to_catch)
            .collect();
        let cpu: Vec<f64> = drives.iter().map(|d| d.planning.as_secs_f64()).collect();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        eprintln!(
            "{chooser:?}: {}/50 caught, catch time mean {:.1} s max {:.1} s, planning CPU per episode mean {:.3} s max {:.3} s",
            caught.len(),
            mean(&caught),
            max(&caught),
            mean(&cpu),
            max(&cpu)
        );
        assert!(drives.iter().all(|d| d.plans > 0), "{chooser:?}");
    }
}
