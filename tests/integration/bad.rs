//! The bad-input corpus: every file gets located diagnostics, pinned by snapshots.

use knitc::diagnostics::{Style, render};

#[test]
fn every_bad_file_gets_its_located_diagnostic() {
    insta::glob!("../bad", "*.knit", |path| {
        let bytes = std::fs::read(path).unwrap();
        let name = crate::relative(path);
        let compiled = knitc::compile(&name, &bytes);
        let stem = path.file_stem().unwrap().to_string_lossy();
        assert!(
            !compiled.diagnostics.is_empty(),
            "{name} produced no diagnostic"
        );
        if stem.starts_with("warn_") {
            assert!(
                compiled.diagnostics.iter().all(|d| !d.is_error()),
                "{name} should only warn"
            );
            assert!(compiled.diagram.is_some());
        } else {
            assert!(
                compiled.diagnostics.iter().any(|d| d.is_error()),
                "{name} should have an error"
            );
            assert!(compiled.diagram.is_none());
        }
        if stem.starts_with("multi_") {
            assert!(
                compiled.diagnostics.len() >= 2,
                "{name}: all errors in one pass"
            );
        }
        for d in &compiled.diagnostics {
            let (line, _) = compiled.source.line_column(d.span.start);
            assert!(line >= 1, "{name}: located");
        }
        insta::assert_snapshot!(render(
            &compiled.source,
            &compiled.diagnostics,
            Style::Plain,
            100
        ));
    });
}
