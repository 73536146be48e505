//! Every example compiles clean, and its diagram is pinned by a snapshot.

use knitc::diagram::{ChartOptions, chart_text};

#[test]
fn every_example_checks_clean_and_its_diagram_is_pinned() {
    insta::glob!("../../examples", "*.knit", |path| {
        let bytes = std::fs::read(path).unwrap();
        let name = crate::relative(path);
        let compiled = knitc::compile(&name, &bytes);
        assert!(
            compiled.diagnostics.is_empty(),
            "{name}: {:#?}",
            compiled.diagnostics
        );
        let diagram = compiled.diagram.expect("clean file has a diagram");
        insta::assert_snapshot!(chart_text(&diagram, &ChartOptions::default()));
    });
}

#[test]
fn the_paper_stitches_have_the_structure_their_headers_claim() {
    let load = |name: &str| {
        let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
        knitc::compile(name, &std::fs::read(path).unwrap())
            .diagram
            .unwrap()
    };
    // Birdseye backing: three rows per course, front:back loop density 2:3.
    let birdseye = load("birdseye_jacquard.knit");
    let (front, back) = birdseye
        .loops
        .iter()
        .fold((0, 0), |(f, b), l| match l.formed.bed {
            knitc::diagram::Bed::Front => (f + 1, b),
            knitc::diagram::Bed::Back => (f, b + 1),
        });
    assert_eq!(front * 3, back * 2, "front {front} back {back}");
    assert_eq!(birdseye.rows.len(), 3 * birdseye.courses as usize);
    // Cables: loops are knitted off on another needle than they were formed on.
    for cable in ["cable2x2.knit", "cable3x3.knit", "tiny_cable.knit"] {
        let d = load(cable);
        assert!(
            d.loops.iter().any(|l| l.held.index != l.formed.index),
            "{cable}"
        );
    }
    // The tuck mesh has tucks, all knitted off.
    let tuck = load("tuck_mesh.knit");
    let tucks: Vec<_> = tuck
        .loops
        .iter()
        .filter(|l| l.kind == knitc::diagram::StitchKind::Tuck)
        .collect();
    assert!(!tucks.is_empty());
    assert!(tucks.iter().all(|t| t.knitted_off_by().is_some()));
}
