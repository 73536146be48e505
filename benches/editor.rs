//! The editor on a 100-wale × 100-row tuck mesh written row by row: keystroke to frame (the
//! app's update and a full draw into a 120 × 40 `TestBackend`), and the relaxation after a
//! one-stitch edit, from the last equilibrium (what the editor does) and from the initial
//! state (what `knitc relax` does).
//! Results: docs/performance.md.

use std::hint::black_box;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
use knitc::tui::worker::{Job, Warm, process};
use knitc::tui::{App, Pipeline, draw};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

const WALES: usize = 100;
const ROWS: usize = 100;

/// Two colours in bands of 12 rows; tucks on every fourth needle for two rows, knitted off by
/// the third, the tucked needle moving by two wales every three rows; the last rows plain.
fn pattern() -> String {
    let mut text = format!(
        "pattern \"editor bench\"\nwales {WALES}\nyarn a color \"#efe6d2\"\nyarn b color \"#b5532f\"\n"
    );
    for row in 0..ROWS {
        let tuck = match row % 6 {
            _ if row + 2 >= ROWS => None,
            0 | 1 => Some(3),
            3 | 4 => Some(1),
            _ => None,
        };
        let chart: String = (0..WALES)
            .map(|i| if Some(i % 4) == tuck { 'T' } else { 'K' })
            .collect();
        let yarn = if (row / 12) % 2 == 0 { "a" } else { "b" };
        text.push_str(&format!("row {yarn} front \"{chart}\"\n"));
    }
    text
}

fn key(code: KeyCode) -> Event {
    Event::Key(KeyEvent::new(code, KeyModifiers::NONE))
}

fn job(text: &str, generation: u64, warm: Option<Warm>) -> Job {
    let diagram = knitc::compile("bench.knit", text.as_bytes())
        .diagram
        .expect("the bench pattern is clean");
    Job {
        generation,
        diagram: Arc::new(diagram),
        dots: knitc::tui::yarns::DEFAULT_DOTS,
        warm,
    }
}

fn keystroke_to_frame(c: &mut Criterion) {
    let path: PathBuf =
        std::env::temp_dir().join(format!("knitc-bench-{}.knit", std::process::id()));
    std::fs::write(&path, pattern()).unwrap();
    let mut app = App::open(&path, Pipeline::inline(), Instant::now()).unwrap();
    app.settle();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    // The cursor in the middle of the pattern, on a loop.
    for _ in 0..50 {
        app.handle_event(&key(KeyCode::Char('k')), Instant::now());
    }
    for _ in 0..40 {
        app.handle_event(&key(KeyCode::Char('l')), Instant::now());
    }
    let mut group = c.benchmark_group("editor");
    group.sample_size(50);
    group.measurement_time(Duration::from_secs(10));
    let mut flip = false;
    group.bench_function("keystroke_to_frame/set_stitch", |b| {
        b.iter(|| {
            flip = !flip;
            let symbol = if flip { 'T' } else { 'K' };
            app.handle_event(&key(KeyCode::Char(symbol)), Instant::now());
            terminal.draw(|frame| draw(frame, &mut app)).unwrap();
        })
    });
    group.bench_function("keystroke_to_frame/move", |b| {
        b.iter(|| {
            flip = !flip;
            let code = if flip { KeyCode::Up } else { KeyCode::Down };
            app.handle_event(&key(code), Instant::now());
            terminal.draw(|frame| draw(frame, &mut app)).unwrap();
        })
    });
    group.finish();
    let _ = std::fs::remove_file(&path);
}

fn relaxation_after_an_edit(c: &mut Criterion) {
    let text = pattern();
    // Row 51, needle 51: a loop becomes a tuck (knitted off by the row above).
    let line_start: usize = text.split_inclusive('\n').take(4 + 50).map(str::len).sum();
    let at = line_start + text[line_start..].find('"').unwrap() + 51;
    let mut edited = text.clone();
    edited.replace_range(at..=at, "T");
    let before = process(&job(&text, 1, None), &mut |_| true);
    let warm = Warm {
        model: before.model.clone().expect("the bench pattern builds"),
        positions: Arc::new(before.positions.clone()),
    };
    let cold = job(&edited, 2, None);
    let warmed = job(&edited, 2, Some(warm));
    for (name, job) in [("cold", &cold), ("warm", &warmed)] {
        let run = process(job, &mut |_| true);
        let stats = run.stats.as_ref().unwrap();
        eprintln!(
            "{name}: {} masses, {} steps, {} factorizations, residual {:.2e}, converged {}",
            run.model.as_ref().unwrap().masses.len(),
            stats.steps,
            stats.factorizations,
            stats.residual,
            stats.converged
        );
    }
    let mut group = c.benchmark_group("editor_relaxation");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(30));
    group.bench_function("one_stitch_edit/from_the_last_equilibrium", |b| {
        b.iter(|| black_box(process(&warmed, &mut |_| true)))
    });
    group.bench_function("one_stitch_edit/from_the_initial_state", |b| {
        b.iter(|| black_box(process(&cold, &mut |_| true)))
    });
    group.finish();
}

criterion_group!(benches, keystroke_to_frame, relaxation_after_an_edit);
criterion_main!(benches);
