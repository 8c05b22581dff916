//! Benchmarks of the POMDP planners: the offline solver on Tiger to the default precision,
//! and one DESPOT step on Tag and LaserTag with a fixed number of trials.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use planning::solvers::pomdp::despot::{Despot, DespotConfig, SearchBudget};
use planning::solvers::pomdp::models::{LaserTag, Tag, tiger};
use planning::solvers::pomdp::particles::ParticleBelief;
use planning::solvers::pomdp::point_based::{SolverConfig, solve};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn offline(c: &mut Criterion) {
    let model = tiger();
    let config = SolverConfig::default();
    c.bench_function("hsvi_tiger_1e-3", |b| {
        b.iter(|| black_box(solve(&model, &config).map(|s| s.lower)))
    });
}

fn online(c: &mut Criterion) {
    let config = DespotConfig {
        budget: SearchBudget::Trials(100),
        ..DespotConfig::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let tag = Tag::new();
    let h = tag.heuristics();
    let belief = ParticleBelief::initial(&tag, 5000, &mut rng);
    let mut planner = Despot::new(&tag, config.clone(), h.clone(), h);
    c.bench_function("despot_tag_step_100_trials", |b| {
        b.iter(|| black_box(planner.plan(&tag, &belief).action))
    });
    let laser = LaserTag::new();
    let h = laser.heuristics();
    let belief = ParticleBelief::initial(&laser, 5000, &mut rng);
    let mut planner = Despot::new(&laser, config, h.clone(), h);
    c.bench_function("despot_lasertag_step_100_trials", |b| {
        b.iter(|| black_box(planner.plan(&laser, &belief).action))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = offline, online
}
criterion_main!(benches);
