//! Geometry and export speed for 10^4 and 10^6 loops: control points, curves, tubes, the OBJ
//! text (written to a sink; for 10^6 loops one run, with KNITC_BENCH_OBJ_1M set) and, for 10^4
//! loops, a 1200-pixel SVG and PNG. The state is the initial one with every mass moved a little,
//! so every loop is rotated. Results: docs/performance.md.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use knitc::diagram::Diagram;
use knitc::export::{self, SvgOptions};
use knitc::geometry::{self, GeometryOptions, Side};
use knitc::model::Model;

/// Front jersey with a tuck on every fourth needle every other row, and a back bed knitting
/// every other needle: loops, tucks and both layers. About `wales × rows × 1.4` loops.
fn pattern(wales: usize, rows: usize) -> String {
    let tucks: String = (0..wales)
        .map(|i| if i % 4 == 1 { 'T' } else { 'K' })
        .collect();
    format!(
        "wales {wales}\nyarn a\nyarn b color \"#b5532f\"\nrepeat {} {{\n  row a front \"K\" * {wales} back \"K-\" * {}\n  row b front \"{tucks}\" back \"-K\" * {}\n}}\nrow a front \"K\" * {wales}\n",
        rows / 2,
        wales / 2,
        wales / 2
    )
}

fn setup(wales: usize, rows: usize) -> (Diagram, Model, Vec<[f64; 3]>) {
    let text = pattern(wales, rows);
    let diagram = knitc::compile("bench.knit", text.as_bytes())
        .diagram
        .expect("bench pattern is valid");
    let model = knitc::model::build(&diagram).model.expect("model");
    let moved = model
        .positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let w = i as f64 * 0.618;
            [
                p[0] + 0.05 * w.sin(),
                p[1] + 0.05 * w.cos(),
                p[2] + 0.02 * (2.0 * w).sin(),
            ]
        })
        .collect();
    (diagram, model, moved)
}

fn geometry_stages(c: &mut Criterion) {
    let mut group = c.benchmark_group("geometry");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(8));
    let options = GeometryOptions::default();
    for (wales, rows) in [(84, 84), (846, 846)] {
        let (diagram, model, moved) = setup(wales, rows);
        let loops = diagram.loops.len();
        let mut g = geometry::build(&diagram, &model, &moved, &options);
        eprintln!(
            "geometry {loops} loops and tucks: {} control points, {} curve samples",
            g.control_point_count(),
            g.sample_count()
        );
        group.throughput(Throughput::Elements(loops as u64));
        group.bench_function(BenchmarkId::new("control_points", loops), |b| {
            b.iter(|| black_box(geometry::control_points(&diagram, &model, &moved, &options)))
        });
        group.bench_function(BenchmarkId::new("curves", loops), |b| {
            b.iter(|| {
                geometry::sample_curves(&mut g, options.tolerance);
                black_box(g.sample_count())
            })
        });
        group.bench_function(BenchmarkId::new("tubes", loops), |b| {
            let mut mesh = geometry::Mesh::default();
            b.iter(|| {
                for row in &g.rows {
                    mesh.clear();
                    geometry::tube(&row.curve, row.radius, export::TUBE_SIDES, &mut mesh);
                }
                black_box(mesh.positions.len())
            })
        });
        if loops < 100_000 {
            group.bench_function(BenchmarkId::new("obj", loops), |b| {
                b.iter(|| export::write_obj(&g, None, &mut std::io::sink()).unwrap())
            });
        } else if std::env::var_os("KNITC_BENCH_OBJ_1M").is_some() {
            // One run: the OBJ text of a million loops is over 20 GB.
            let mut counter = Counter(0);
            let clock = Instant::now();
            export::write_obj(&g, None, &mut counter).unwrap();
            eprintln!(
                "geometry/obj {loops}: one run {:.2} s, {:.2} GB of OBJ text, {:.0} loops/s",
                clock.elapsed().as_secs_f64(),
                counter.0 as f64 / 1e9,
                loops as f64 / clock.elapsed().as_secs_f64()
            );
        }
    }
    group.finish();
}

fn picture(c: &mut Criterion) {
    let mut group = c.benchmark_group("picture");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(10));
    let (diagram, model, moved) = setup(84, 84);
    let loops = diagram.loops.len();
    let options = SvgOptions::default();
    group.throughput(Throughput::Elements(loops as u64));
    // `knitc render` looks at the front and skips back loops hidden behind it; "all" draws every
    // stitch of both layers.
    for (name, side) in [("front", Side::Front), ("all", Side::Both)] {
        let geometry_options = GeometryOptions {
            side,
            ..GeometryOptions::default()
        };
        let mut g = geometry::control_points(&diagram, &model, &moved, &geometry_options);
        let tolerance = export::picture_tolerance(&[&g], &options);
        geometry::sample_curves(&mut g, tolerance);
        group.bench_function(BenchmarkId::new(format!("svg_{name}"), loops), |b| {
            b.iter(|| black_box(export::svg(&[&g], &options)))
        });
        group.bench_function(BenchmarkId::new(format!("png_1200px_{name}"), loops), |b| {
            b.iter(|| black_box(export::png(&export::svg(&[&g], &options)).unwrap()))
        });
    }
    group.finish();
}

/// Counts the bytes written.
struct Counter(u64);

impl std::io::Write for Counter {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        self.0 += bytes.len() as u64;
        Ok(bytes.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

criterion_group!(benches, geometry_stages, picture);
criterion_main!(benches);
