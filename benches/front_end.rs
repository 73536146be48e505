//! Parse + lower throughput on a generated 1000-wale × 10 000-row file (10 million stitches),
//! written out row by row and again with `repeat`. Results: docs/performance.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

const WALES: usize = 1000;
const ROWS: usize = 10_000;

/// A two-colour pattern with tucks, every row written out.
fn written_out() -> String {
    let mut text = format!("pattern \"bench\"\nwales {WALES}\nyarn a\nyarn b\n");
    let ground = "K".repeat(WALES);
    let tucks: String = (0..WALES)
        .map(|i| if i % 4 == 1 { 'T' } else { 'K' })
        .collect();
    for row in 0..ROWS {
        let (yarn, chart) = if row % 2 == 0 {
            ("a", &ground)
        } else {
            ("b", &tucks)
        };
        text.push_str(&format!("row {yarn} front \"{chart}\"\n"));
    }
    text
}

/// The same stitches with `repeat` and motifs.
fn repeated() -> String {
    format!(
        "pattern \"bench\"\nwales {WALES}\nyarn a\nyarn b\nrepeat {} {{\n  row a front \"K\" * {WALES}\n  row b front \"KTKK\" * {}\n}}\n",
        ROWS / 2,
        WALES / 4
    )
}

fn front_end(c: &mut Criterion) {
    let mut group = c.benchmark_group("front_end");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(15));
    group.throughput(Throughput::Elements((WALES * ROWS) as u64));
    for (name, text) in [("written_out", written_out()), ("repeat", repeated())] {
        group.bench_function(format!("parse/{name}"), |b| {
            b.iter(|| black_box(knitc::syntax::parse(black_box(&text))))
        });
        let (tree, _) = knitc::syntax::parse(&text);
        group.bench_function(format!("lower/{name}"), |b| {
            b.iter(|| black_box(knitc::diagram::lower(black_box(&tree), "bench")))
        });
        group.bench_function(format!("parse_and_lower/{name}"), |b| {
            b.iter(|| black_box(knitc::compile("bench.knit", black_box(text.as_bytes()))))
        });
    }
    group.finish();
}

criterion_group!(benches, front_end);
criterion_main!(benches);
