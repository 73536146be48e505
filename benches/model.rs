//! Model build time and peak memory for 10^4, 10^5 and 10^6 masses (a two-colour tuck pattern
//! on a double bed, so every spring kind is present). Results: docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

#[path = "common/counting.rs"]
mod counting;

/// A pattern of about `wales × rows × 1.5` masses: front jersey with a tuck every fourth
/// needle every other row, and a rib-like back bed every other needle.
fn pattern(wales: usize, rows: usize) -> String {
    let tucks: String = (0..wales)
        .map(|i| if i % 4 == 1 { 'T' } else { 'K' })
        .collect();
    format!(
        "wales {wales}\nyarn a\nyarn b\nrepeat {} {{\n  row a front \"K\" * {wales} back \"K-\" * {}\n  row b front \"{tucks}\" back \"-K\" * {}\n}}\nrow a front \"K\" * {wales}\n",
        rows / 2,
        wales / 2,
        wales / 2
    )
}

fn model_build(c: &mut Criterion) {
    let mut group = c.benchmark_group("model_build");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(10));
    for (wales, rows) in [(82, 82), (258, 258), (816, 816)] {
        let text = pattern(wales, rows);
        let compiled = knitc::compile("bench.knit", text.as_bytes());
        let diagram = compiled.diagram.expect("bench pattern is valid");
        let (model, peak) = counting::peak_during(|| knitc::model::build(&diagram).model.unwrap());
        let masses = model.masses.len();
        eprintln!(
            "model_build {masses} masses, {} springs: model {} bytes/mass, peak during build {} bytes/mass",
            model.springs.len(),
            model.heap_bytes() / masses,
            peak / masses
        );
        drop(model);
        group.throughput(Throughput::Elements(masses as u64));
        group.bench_with_input(BenchmarkId::from_parameter(masses), &diagram, |b, d| {
            b.iter(|| black_box(knitc::model::build(black_box(d))))
        });
    }
    group.finish();
}

criterion_group!(benches, model_build);
criterion_main!(benches);
