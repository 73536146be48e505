//! Properties of the front end: no input makes it panic, hang or allocate without bound, and
//! generated valid files check clean with the rows and loops they were built with.

use proptest::prelude::*;

use crate::generate::valid_file;

fn assert_well_formed(bytes: &[u8]) {
    let compiled = knitc::compile("fuzz.knit", bytes);
    let len = compiled.source.text.len() as u32;
    for d in &compiled.diagnostics {
        assert!(d.span.start <= d.span.end && d.span.end <= len, "{d:?}");
        assert!(!d.message.is_empty());
    }
    // Rendering must not panic either.
    let _ = knitc::diagnostics::render(
        &compiled.source,
        &compiled.diagnostics,
        knitc::diagnostics::Style::Plain,
        80,
    );
}

const TOKENS: &[&str] = &[
    "row",
    "a",
    "b",
    "front",
    "back",
    "\"KK\"",
    "\"K-T\"",
    "\"",
    "*",
    "3",
    "+",
    "course",
    "{",
    "}",
    "repeat",
    "2",
    "0",
    "-1",
    "xfer",
    "f1",
    "b2",
    "f1..f3",
    "->",
    "<-",
    "rack",
    "1",
    "wales",
    "4",
    "yarn",
    "color",
    "\"#aabbcc\"",
    "radius",
    "0.1",
    "set",
    "dt",
    "=",
    "1e999",
    "pattern",
    "gating",
    "rib",
    "interlock",
    "cable",
    "over",
    "under",
    "f2..f3",
    "#",
    "\n",
    "99999999999999999999",
    "\u{e9}",
    "\\",
    "..",
    "f0",
];

fn token_soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(TOKENS), 0..60).prop_map(|tokens| {
        let mut text = String::from("wales 4\nyarn a\n");
        for t in tokens {
            text.push_str(t);
            text.push(' ');
        }
        text
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        assert_well_formed(&bytes);
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        assert_well_formed(text.as_bytes());
    }

    #[test]
    fn token_soup_never_panics(text in token_soup()) {
        assert_well_formed(text.as_bytes());
    }

    #[test]
    fn generated_valid_files_check_clean((text, rows, loops) in valid_file()) {
        let compiled = knitc::compile("generated.knit", text.as_bytes());
        let errors: Vec<_> = compiled.diagnostics.iter().filter(|d| d.is_error()).collect();
        prop_assert!(errors.is_empty(), "{text}\n{errors:#?}");
        let diagram = compiled.diagram.unwrap();
        prop_assert_eq!(diagram.rows.len(), rows);
        prop_assert_eq!(diagram.loops.len(), loops);
        // Every loop that was knitted off was knitted off by a later loop on the needle
        // that held it.
        for l in &diagram.loops {
            if let Some(by) = l.knitted_off_by() {
                let by = &diagram.loops[by as usize];
                prop_assert!(by.row > l.row);
                prop_assert_eq!(by.formed, l.held);
            }
        }
    }
}
