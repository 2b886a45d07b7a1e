//! Criterion benchmarks of the figures: the 1000 × 1000 basin grid of Fig 5 with rayon and on
//! one thread, one cell of it, and each figure's data and drawing at the default resolution.

use std::hint::black_box;

use compass_gait::gait::figures::{
    self, BasinGrid, DEFAULT_RESOLUTION, Figure, SpeedRange, paper_nominal, reachable,
};
use compass_gait::gait::{Limits, reachability};
use compass_gait::plot;
use criterion::{Criterion, criterion_group, criterion_main};

fn basin_grid(c: &mut Criterion) {
    let full = SpeedRange::FULL;
    let mut group = c.benchmark_group("basin_grid_1000x1000");
    group.sample_size(10);
    group.bench_function("rayon", |b| {
        b.iter(|| BasinGrid::compute(black_box(full), full, 1000).unwrap())
    });
    group.bench_function("serial", |b| {
        b.iter(|| BasinGrid::compute_serial(black_box(full), full, 1000).unwrap())
    });
    group.finish();

    let mut cell = c.benchmark_group("basin_cell");
    cell.bench_function("closed_form", |b| {
        b.iter(|| reachable(black_box(0.85), black_box(0.4)))
    });
    cell.bench_function("reachability", |b| {
        b.iter(|| reachability(black_box(0.85), black_box(0.4), &Limits::NONE))
    });
    cell.finish();
}

fn figure_data(c: &mut Criterion) {
    let g = paper_nominal().unwrap();
    let (full, n) = (SpeedRange::FULL, DEFAULT_RESOLUTION);
    let mut group = c.benchmark_group("figure_data_201");
    group.bench_function("feasible_region", |b| {
        b.iter(|| figures::feasible_region(&g, full, n).unwrap())
    });
    group.bench_function("controllers", |b| {
        b.iter(|| figures::controllers(&g, full, n).unwrap())
    });
    group.bench_function("basin", |b| {
        b.iter(|| figures::basin(&g, full, full, n, false).unwrap())
    });
    group.bench_function("capture", |b| {
        b.iter(|| figures::capture_curve(&g, full, n).unwrap())
    });
    group.finish();

    let mut svg = c.benchmark_group("figure_svg");
    svg.sample_size(20);
    for figure in Figure::ALL {
        svg.bench_function(figure.name(), |b| {
            b.iter(|| plot::paper_figure(black_box(figure)).unwrap())
        });
    }
    svg.finish();
}

criterion_group!(benches, basin_grid, figure_data);
criterion_main!(benches);
