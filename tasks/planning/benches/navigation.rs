//! Benchmarks of the navigation solvers: A* on a task-1-sized grid (20 m x 15 m) and the
//! exact tour planner at 8, 10 and 12 targets.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{DMatrix, Point2};
use planning::solvers::astar::astar;
use planning::solvers::geometry::{Polygon, Segment};
use planning::solvers::grid::OccupancyGrid;
use planning::solvers::tour::held_karp::plan_tour;
use planning::solvers::tour::problem::{TourProblem, Waypoint};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// An office-like 20 m x 15 m map: outer walls, two interior walls with doors, pillars.
fn office(resolution: f64) -> OccupancyGrid {
    let p = Point2::new;
    let walls = [
        Segment::new(p(0.0, 0.0), p(20.0, 0.0)),
        Segment::new(p(20.0, 0.0), p(20.0, 15.0)),
        Segment::new(p(20.0, 15.0), p(0.0, 15.0)),
        Segment::new(p(0.0, 15.0), p(0.0, 0.0)),
        Segment::new(p(7.0, 0.0), p(7.0, 6.0)),
        Segment::new(p(7.0, 7.5), p(7.0, 15.0)),
        Segment::new(p(13.0, 0.0), p(13.0, 11.0)),
        Segment::new(p(13.0, 12.5), p(13.0, 15.0)),
        Segment::new(p(13.0, 8.0), p(18.0, 8.0)),
    ];
    let pillars: Vec<Polygon> = [
        (3.0, 4.0),
        (3.0, 10.0),
        (10.0, 3.0),
        (10.0, 11.0),
        (16.5, 4.0),
    ]
    .iter()
    .map(|&(x, y)| Polygon::rectangle(p(x - 0.4, y - 0.4), p(x + 0.4, y + 0.4)))
    .collect();
    OccupancyGrid::from_geometry(
        p(0.0, 0.0),
        p(20.0, 15.0),
        resolution,
        &walls,
        &pillars,
        0.25,
    )
    .expect("valid map")
}

fn bench_astar(c: &mut Criterion) {
    let mut group = c.benchmark_group("astar_20x15m");
    for resolution in [0.1, 0.05] {
        let grid = office(resolution);
        let start = grid.cell_of(&Point2::new(1.0, 1.0)).expect("in map");
        let goal = grid.cell_of(&Point2::new(19.0, 14.0)).expect("in map");
        assert!(astar(&grid, start, goal).is_some());
        group.bench_with_input(
            BenchmarkId::from_parameter(format!("{resolution}m")),
            &grid,
            |b, grid| b.iter(|| astar(grid, black_box(start), black_box(goal))),
        );
    }
    group.finish();
}

fn random_tour(targets: usize, seed: u64) -> TourProblem {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let points: Vec<Point2<f64>> = (0..=targets)
        .map(|_| Point2::new(rng.random_range(0.0..20.0), rng.random_range(0.0..15.0)))
        .collect();
    let n = points.len();
    let costs = DMatrix::from_fn(n, n, |i, j| (points[i] - points[j]).norm());
    let waypoints = points
        .iter()
        .enumerate()
        .map(|(i, p)| Waypoint::new(format!("wp{i}"), *p))
        .collect();
    TourProblem::new(waypoints, costs).expect("valid problem")
}

fn bench_tour(c: &mut Criterion) {
    let mut group = c.benchmark_group("tour_held_karp");
    for targets in [8, 10, 12] {
        let problem = random_tour(targets, 42);
        group.bench_with_input(BenchmarkId::from_parameter(targets), &problem, |b, p| {
            b.iter(|| plan_tour(black_box(p)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_astar, bench_tour);
criterion_main!(benches);
