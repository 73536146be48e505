//! Imported Milano and half-Milano ribs (CMU's generators, tests/corpus/) relax as the same
//! fabrics written by hand: course inference gives the import the hand-written courses.

use knitc::diagram::Diagram;
use knitc::relax::{RelaxOptions, relax};

/// What `knitc relax` says of a fabric, and its shape at equilibrium.
#[derive(Debug)]
struct Summary {
    courses: u32,
    steps: u64,
    unfolded: bool,
    /// Mean distance between consecutive courses (mean height of their masses), in pitches.
    course_height: f64,
    /// Extent across the wales, in pitches.
    width: f64,
}

fn summary(name: &str, diagram: &Diagram) -> Summary {
    let model = knitc::model::build(diagram).model.unwrap();
    let relaxed = relax(&model, &RelaxOptions::default());
    assert!(relaxed.stats.converged, "{name}: {:?}", relaxed.stats);
    let courses = model.masses.course.iter().max().map_or(0, |c| c + 1);
    let mut sums = vec![(0.0, 0usize); courses as usize];
    for (course, position) in model.masses.course.iter().zip(&relaxed.positions) {
        let slot = &mut sums[*course as usize];
        *slot = (slot.0 + position[1], slot.1 + 1);
    }
    let means: Vec<f64> = sums.iter().map(|(y, n)| y / *n as f64).collect();
    let gaps: Vec<f64> = means.windows(2).map(|w| w[1] - w[0]).collect();
    let xs = relaxed.positions.iter().map(|p| p[0]);
    let width = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
    Summary {
        courses: diagram.courses,
        steps: relaxed.stats.steps,
        unfolded: relaxed.stats.folds.unfolded(),
        course_height: gaps.iter().sum::<f64>() / gaps.len() as f64,
        width,
    }
}

fn imported(program: &str) -> Diagram {
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(
        diagnostics.iter().all(|d| !d.is_error()),
        "{diagnostics:#?}"
    );
    compiled(&source.unwrap())
}

fn compiled(source: &str) -> Diagram {
    let compiled = knitc::compile("t.knit", source.as_bytes());
    assert!(
        !knitc::diagnostics::has_errors(&compiled.diagnostics),
        "{source}\n{:#?}",
        compiled.diagnostics
    );
    compiled.diagram.unwrap()
}

/// CMU's cast-on (alternate needles each way, one course) and three jersey rows, as a designer
/// writes them, then the pattern.
fn by_hand(pattern: &str) -> String {
    format!(
        "gating rib\nwales 12\nyarn main\ncourse {{\n  row main <- front \"-K\" * 6\n  \
         row main front \"K-\" * 6\n}}\nrepeat 3 {{ row main front \"K\" * 12 }}\n{pattern}"
    )
}

/// The figures (docs/knitout.md, "Milano rib"): the import and the hand-written file are one
/// diagram, so every figure agrees to rounding; the thresholds (0.01 pitch) sit far below the
/// difference a wrong course grouping makes (0.24 pitch per course, 0.025 in width, 5 steps).
fn assert_alike(import: &Summary, hand: &Summary) {
    assert_eq!(import.courses, hand.courses, "{import:?} {hand:?}");
    assert_eq!(import.steps, hand.steps, "{import:?} {hand:?}");
    assert!(import.unfolded && hand.unfolded, "{import:?} {hand:?}");
    assert!(
        (import.course_height - hand.course_height).abs() < 0.01,
        "{import:?} {hand:?}"
    );
    assert!(
        (import.width - hand.width).abs() < 0.01,
        "{import:?} {hand:?}"
    );
}

#[test]
fn an_imported_milano_rib_relaxes_like_a_hand_written_one() {
    let program = include_str!("../corpus/knitout-examples/generated/MilanoRib-w12-h24.k");
    let import = summary("import", &imported(program));
    // A full rib course, then the front and the back row that together are one course.
    let milano = "repeat 8 {\n  row main front \"K\" * 12 back \"K\" * 12\n  course {\n    \
                  row main front \"K\" * 12\n    row main back \"K\" * 12\n  }\n}\n";
    let hand = summary("by hand", &compiled(&by_hand(milano)));
    assert_alike(&import, &hand);
    // At rest from the start, one course pitch (0.8) per course.
    assert_eq!((import.courses, import.steps), (20, 0), "{import:?}");
    assert!((import.course_height - 0.8).abs() < 1e-9, "{import:?}");
    // Each row a course of its own (what import did before course inference): 28 courses that
    // start too tall and must shrink, so the comparison above would fail.
    let ungrouped = milano.replace("  course {\n", "").replace("  }\n", "");
    let ungrouped = summary("ungrouped", &compiled(&by_hand(&ungrouped)));
    assert_eq!(ungrouped.courses, 28, "{ungrouped:?}");
    assert!(ungrouped.steps > 0, "{ungrouped:?}");
    assert!(
        (ungrouped.course_height - hand.course_height).abs() > 0.2,
        "{ungrouped:?}"
    );
}

#[test]
fn an_imported_half_milano_relaxes_like_the_hand_written_example() {
    let program = include_str!("../corpus/knitout-examples/generated/halfmilano-w12-h24.k");
    let import = summary("import", &imported(program));
    // examples/half_milano.knit at 12 wales, with the back bed's row where CMU knits it (the
    // example knits the front: the mirror image, which relaxes the same).
    let half = "repeat 24 {\n  row main front \"K\" * 12 back \"K\" * 12\n  \
                row main back \"K\" * 12\n}\n";
    let hand = summary("by hand", &compiled(&by_hand(half)));
    assert_alike(&import, &hand);
    assert_eq!(import.courses, 52, "{import:?}");
}
