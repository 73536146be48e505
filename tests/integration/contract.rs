//! The language contract: the complete files written in LANGUAGE.md and the README compile.

/// The core contract, copied into the repository so that a clone checks it (a missing file is a
/// build error, not a skip).
const LANGUAGE_MD: &str = include_str!("../../docs/contract/LANGUAGE.md");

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
    let complete = fenced_blocks(LANGUAGE_MD)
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
    for block in fenced_blocks(LANGUAGE_MD) {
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
