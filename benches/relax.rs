//! Relaxation benchmarks: force-kernel throughput at 10^4, 10^5 and 10^6 masses on 1 and 2
//! threads, for the springs alone and for the whole version 2 field (springs and hinges, on
//! x, y as a run holds a planar model), the energy on one thread, and time to a residual of 1e-6
//! for Verlet and auto on a 100 × 100 tuck pattern, and for auto on a 96 × 96 refolding
//! ("KT") pattern.
//! Results: docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use knitc::relax::{ForceField, Kernel, RelaxOptions, Solver, relax};

#[path = "common/patterns.rs"]
mod patterns;
use patterns::{rows_pattern, tuck_every_fourth_row, tuck_pattern};

fn kernel(c: &mut Criterion) {
    let mut group = c.benchmark_group("force_kernel");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(5));
    for side in [108, 340, 1076] {
        let model = tuck_pattern(side, side);
        let kernel = Kernel::new(&model);
        let mut forces = vec![[0.0; 2]; model.masses.len()];
        // Each spring is evaluated once from each end by the per-mass gather.
        group.throughput(Throughput::Elements(kernel.ends() as u64));
        on_one_and_two_threads(&mut group, &model, |positions| {
            black_box(kernel.forces(black_box(positions), &mut forces));
        });
    }
    group.finish();
}

/// The version 2 forces (springs and hinges, on x, y), counted in spring ends as the spring
/// kernel is, so that the two throughputs compare.
fn field(c: &mut Criterion) {
    let mut group = c.benchmark_group("force_field");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(5));
    for side in [108, 340, 1076] {
        let model = tuck_pattern(side, side);
        let field = ForceField::new(&model);
        let mut forces = vec![[0.0; 2]; model.masses.len()];
        group.throughput(Throughput::Elements(field.springs().ends() as u64));
        eprintln!(
            "{} masses, {} spring ends, {} hinges",
            model.masses.len(),
            field.springs().ends(),
            field.hinge_count()
        );
        on_one_and_two_threads(&mut group, &model, |positions| {
            black_box(field.forces(black_box(positions), &mut forces));
        });
    }
    group.finish();
}

/// Benchmarks `evaluate` at the model's initial positions, x and y as a run holds those of a
/// planar fabric in one layer, in a pool of 1 and of 2 threads, named `N_threads/MASSES`.
fn on_one_and_two_threads(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    model: &knitc::model::Model,
    mut evaluate: impl FnMut(&[[f64; 2]]) + Send,
) {
    let positions: Vec<[f64; 2]> = model.positions.iter().map(|p| [p[0], p[1]]).collect();
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let id = BenchmarkId::new(format!("{threads}_threads"), model.masses.len());
        group.bench_with_input(id, &positions, |b, positions| {
            pool.install(|| b.iter(|| evaluate(positions)))
        });
    }
}

/// The energy (the line searches' and the descent's other per-step kernel), on one thread,
/// per spring end.
fn other_kernels(c: &mut Criterion) {
    let mut group = c.benchmark_group("other_kernels");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(5));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for side in [108, 340] {
        let model = tuck_pattern(side, side);
        let kernel = Kernel::new(&model);
        let n = model.masses.len();
        group.throughput(Throughput::Elements(kernel.ends() as u64));
        group.bench_function(BenchmarkId::new("energy", n), |b| {
            pool.install(|| b.iter(|| black_box(kernel.energy(black_box(&model.positions)))))
        });
    }
    group.finish();
}

fn time_to_tolerance(c: &mut Criterion) {
    let mut group = c.benchmark_group("relax_100x100_tucks");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(10));
    for (name, model) in [
        ("", tuck_pattern(100, 100)),
        ("every_fourth_row/", tuck_every_fourth_row(100, 100)),
    ] {
        time_patterns_solvers(&mut group, name, &model);
    }
    group.finish();
}

/// Verlet and `auto` on one pattern, their ids prefixed by `name`.
fn time_patterns_solvers(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    model: &knitc::model::Model,
) {
    for solver in [Solver::Verlet, Solver::Auto] {
        let options = RelaxOptions {
            solver,
            ..RelaxOptions::default()
        };
        let result = relax(model, &options);
        eprintln!(
            "{name}{}: {} masses, {} steps, residual {:.2e}, estimated error {:.2e} pitches",
            solver.name(),
            model.masses.len(),
            result.stats.steps,
            result.stats.residual,
            result.stats.error_estimate
        );
        group.bench_function(format!("{name}{}", solver.name()), |b| {
            b.iter(|| black_box(relax(model, &options)))
        });
    }
}

/// A fabric whose Verlet creeps: `auto` is Verlet with checks for most of the run.
fn refolding(c: &mut Criterion) {
    let mut group = c.benchmark_group("relax_96x96_refolding");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(30));
    let model = rows_pattern(96, 96, "KT");
    let options = RelaxOptions::default();
    let result = relax(&model, &options);
    eprintln!(
        "auto: {} masses, {} steps, {} factorizations, residual {:.2e}, estimated error {:.2e} pitches",
        model.masses.len(),
        result.stats.steps,
        result.stats.factorizations,
        result.stats.residual,
        result.stats.error_estimate
    );
    group.bench_function("auto", |b| b.iter(|| black_box(relax(&model, &options))));
    group.finish();
}

criterion_group!(
    benches,
    kernel,
    field,
    other_kernels,
    time_to_tolerance,
    refolding
);
criterion_main!(benches);
