//! Real-time factor of the busiest world (t2: moving obstacles, 360-beam laser at 10 Hz,
//! 20 Hz physics): one criterion iteration simulates 60 s, with and without recording.

use criterion::{Criterion, criterion_group, criterion_main};
use sim::World;

fn real_time_factor(c: &mut Criterion) {
    let world = World::builtin("t2").expect("built-in world");
    let mut group = c.benchmark_group("sim_60s_t2");
    group.sample_size(10);
    group.bench_function("simulate", |b| {
        b.iter(|| sim::bench::run(&world, 60.0, 1, false).expect("simulation runs"))
    });
    group.bench_function("simulate_and_record", |b| {
        b.iter(|| sim::bench::run(&world, 60.0, 1, true).expect("simulation runs"))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    // Criterion's own charts need system fonts; the figures are what matters here.
    config = Criterion::default().without_plots();
    targets = real_time_factor
}
criterion_main!(benches);
