//! The spring Laplacian's solves: knitc's own supernodal sweeps (`relax/triangular.rs`, both or
//! all three coordinates in one pass over the factor) against faer's supernodal solve with a
//! 2- or 3-column right-hand side, on the same f64 factor, at 10⁴, 10⁵ and 10⁶ masses. knitc's
//! on one thread and on two; faer's is sequential (knitc builds faer without its `rayon`
//! feature). Results: docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use knitc::relax::{Kernel, LaplacianSolves};

#[path = "common/patterns.rs"]
mod patterns;
use patterns::tuck_pattern;

fn solves(c: &mut Criterion) {
    let mut group = c.benchmark_group("laplacian_solve");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(4));
    for side in [108, 340, 1076] {
        let model = tuck_pattern(side, side);
        let kernel = Kernel::new(&model);
        let shift = 1e-8 * kernel.k_yarn(model.params.wale_pitch);
        let mut solves = LaplacianSolves::new(&kernel, shift).expect("the Laplacian factors");
        let n = model.masses.len();
        let rhs: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let t = i as f64;
                [(1.3 * t).sin(), (0.7 * t).cos(), (2.1 * t).sin()]
            })
            .collect();
        let mut out = vec![[0.0; 3]; n];
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            for columns in [2, 3] {
                let id =
                    |who: &str| BenchmarkId::new(format!("{who}_{columns}col_{threads}thr"), n);
                group.bench_function(id("knitc"), |b| {
                    pool.install(|| b.iter(|| solves.own(black_box(&rhs), &mut out, columns)))
                });
                if threads == 1 {
                    group.bench_function(id("faer"), |b| {
                        b.iter(|| solves.faer(black_box(&rhs), &mut out, columns))
                    });
                }
            }
        }
    }
    group.finish();
}

criterion_group!(benches, solves);
criterion_main!(benches);
