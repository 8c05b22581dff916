//! Benchmark of the reuse analysis of this workspace (its own `reuse.toml`), which must
//! stay under a second. The formatting check runs an external `rustfmt` and is measured
//! separately from the analysis proper.

use std::path::Path;

use analysis::reuse::{Config, analyze};
use criterion::{Criterion, criterion_group, criterion_main};

fn workspace_config(rustfmt_check: bool) -> Config {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../reuse.toml");
    let mut config = Config::load(&path).expect("the workspace reuse.toml loads");
    config.analysis.rustfmt_check = rustfmt_check;
    config
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("reuse");
    group.sample_size(10);
    let config = workspace_config(false);
    group.bench_function("workspace", |b| b.iter(|| analyze(&config)));
    let config = workspace_config(true);
    group.bench_function("workspace_with_rustfmt_check", |b| {
        b.iter(|| analyze(&config))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
