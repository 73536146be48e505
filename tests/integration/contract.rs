//! The language contract: the complete files written in LANGUAGE.md and the README compile.

fn fenced_blocks(markdown: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        if line.trim_start().starts_with("```") {
            match current.take() {
                Some(block) => blocks.push(block),
                None => current = Some(String::new()),
            }
        } else if let Some(block) = current.as_mut() {
            block.push_str(line);
            block.push('\n');
        }
    }
    blocks
}

#[test]
fn the_complete_file_in_language_md_checks_clean() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/LANGUAGE.md");
    let Ok(markdown) = std::fs::read_to_string(path) else {
        eprintln!("LANGUAGE.md not found beside the project; skipped");
        return;
    };
    let complete = fenced_blocks(&markdown)
        .into_iter()
        .find(|b| b.contains("wales") && b.contains("yarn"))
        .expect("LANGUAGE.md has a complete file");
    let compiled = knitc::compile("language.knit", complete.as_bytes());
    assert!(
        compiled.diagnostics.is_empty(),
        "{:#?}",
        compiled.diagnostics
    );
    let diagram = compiled.diagram.unwrap();
    assert_eq!(diagram.rows.len(), 8);
    assert_eq!(diagram.gating, knitc::diagram::Gating::Rib);
    assert_eq!(diagram.params.course_height, 0.8);
}

#[test]
fn the_fragments_of_language_md_parse() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/LANGUAGE.md");
    let Ok(markdown) = std::fs::read_to_string(path) else {
        return;
    };
    for block in fenced_blocks(&markdown) {
        // The grammar-shape lines (`row YARN [->|<-] ...`) are notation, not code.
        if block.contains("[->|<-]") {
            continue;
        }
        let (_, diagnostics) = knitc::syntax::parse(&block);
        assert!(diagnostics.is_empty(), "{block}\n{diagnostics:#?}");
    }
}

#[test]
fn the_readme_language_summary_checks_clean() {
    let readme = include_str!("../../README.md");
    let block = fenced_blocks(readme)
        .into_iter()
        .find(|b| b.starts_with("pattern"))
        .expect("README has the ten-line summary");
    let compiled = knitc::compile("readme.knit", block.as_bytes());
    assert!(
        compiled.diagnostics.is_empty(),
        "{:#?}",
        compiled.diagnostics
    );
}
