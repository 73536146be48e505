//! The spring-mass models: snapshots of every example, invariants on generated patterns, the
//! §6 JSON.

use std::collections::HashSet;

use knitc::diagram::{Bed, StitchKind};
use knitc::model::{self, MassKind, Model, SpringKind};
use proptest::prelude::*;

use crate::generate::valid_file;

fn build(name: &str, text: &[u8]) -> Model {
    let compiled = knitc::compile(name, text);
    let diagram = compiled
        .diagram
        .unwrap_or_else(|| panic!("{name}: {:#?}", compiled.diagnostics));
    let built = model::build(&diagram);
    // The one warning an example draws: the half-gauge tube's crossed cast-on (docs/model.md).
    let expected = |d: &knitc::diagnostics::Diagnostic| {
        d.code == "knit::racked_crossing" && name.ends_with("halfgauge_tube.knit")
    };
    assert!(
        built.diagnostics.iter().all(expected),
        "{:#?}",
        built.diagnostics
    );
    built.model.unwrap()
}

#[test]
fn every_example_model_is_pinned() {
    insta::glob!("../../examples", "*.knit", |path| {
        let model = build(&crate::relative(path), &std::fs::read(path).unwrap());
        assert_eq!(model.version(), 2);
        insta::assert_snapshot!(model::snapshot_text(&model));
    });
}

/// `set k_bend = 0` with `set planar = 0` is version 1 exactly: these snapshots were written
/// before version 2 existed.
#[test]
fn every_example_version_1_model_is_pinned() {
    insta::glob!("../../examples", "*.knit", |path| {
        let text = std::fs::read_to_string(path).unwrap();
        let model = build(&crate::relative(path), version_1(&text).as_bytes());
        assert_eq!(model.version(), 1);
        assert!(model.hinges.is_empty());
        insta::assert_snapshot!(model::snapshot_text(&model));
    });
}

/// The file with `set k_bend = 0` and `set planar = 0` after its `wales` line.
pub fn version_1(text: &str) -> String {
    let at = if text.starts_with("wales") {
        0
    } else {
        text.find("\nwales").expect("a wales line") + 1
    };
    let end = at + text[at..].find('\n').unwrap_or(text.len() - at);
    format!(
        "{}\nset k_bend = 0\nset planar = 0{}",
        &text[..end],
        &text[end..]
    )
}

/// The invariants of MODEL.md §2–§3 that hold for every model.
fn check_invariants(model: &Model, diagram: &knitc::diagram::Diagram) -> Result<(), TestCaseError> {
    let m = &model.masses;
    let s = &model.springs;
    let g = model.params.bed_gap;
    for i in 0..s.len() {
        prop_assert_ne!(s.a[i], s.b[i], "spring {} joins a mass to itself", i);
        prop_assert!(s.rest[i] > 0.0 && s.rest[i].is_finite());
        prop_assert!(s.k[i] > 0.0 && s.k[i].is_finite());
    }
    let mut kinds = HashSet::new();
    for i in 0..s.len() {
        let pair = (s.kind[i], s.a[i].min(s.b[i]), s.a[i].max(s.b[i]));
        prop_assert!(
            kinds.insert(pair),
            "two {:?} springs join one pair",
            s.kind[i]
        );
    }
    let mut points = HashSet::new();
    for (i, p) in model.positions.iter().enumerate() {
        let key = p.map(|c| (c * 1e9).round() as i64);
        prop_assert!(points.insert(key), "mass {} starts where another does", i);
        let column = m.column(i as u32);
        match m.bed[i] {
            Bed::Front => {
                prop_assert_eq!(column % 2, 1);
                prop_assert_eq!(p[2], 0.0);
            }
            Bed::Back => {
                prop_assert_eq!(column % 2, 0);
                prop_assert_eq!(p[2], -g);
            }
        }
    }
    let forces = model.forces(&model.positions);
    for c in 0..3 {
        let total: f64 = forces.iter().map(|f| f[c]).sum();
        let scale: f64 = forces.iter().map(|f| f[c].abs()).sum::<f64>().max(1.0);
        prop_assert!(
            total.abs() <= 1e-9 * scale,
            "net force {} on axis {}",
            total,
            c
        );
    }
    let loops = diagram
        .loops
        .iter()
        .filter(|l| l.kind == StitchKind::Loop)
        .count();
    let open_tucks = diagram
        .loops
        .iter()
        .filter(|l| l.kind == StitchKind::Tuck && l.knitted_off_by().is_none())
        .count();
    prop_assert_eq!(m.len(), loops + open_tucks);
    prop_assert_eq!(
        m.kind.iter().filter(|k| **k == MassKind::Tuck).count(),
        open_tucks
    );
    // The adjacency lists every spring at both ends.
    let mut seen = vec![0u8; s.len()];
    for i in 0..m.len() {
        for (spring, other) in model.adjacency.of(i as u32) {
            let (a, b) = (s.a[spring as usize], s.b[spring as usize]);
            prop_assert!((a, b) == (i as u32, other) || (b, a) == (i as u32, other));
            seen[spring as usize] += 1;
        }
    }
    prop_assert!(seen.iter().all(|&n| n == 2));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn invariants_hold_on_generated_patterns((text, _, _) in valid_file()) {
        let compiled = knitc::compile("generated.knit", text.as_bytes());
        let diagram = compiled.diagram.unwrap();
        let built = model::build(&diagram);
        prop_assert!(built.diagnostics.is_empty());
        check_invariants(&built.model.unwrap(), &diagram)?;
    }

    #[test]
    fn interior_jersey_masses_have_eight_springs(wales in 3..12u32, rows in 3..12u32) {
        let text = format!("wales {wales}\nyarn a\nrepeat {rows} {{ row a front \"K\" * {wales} }}\n");
        let model = build("jersey.knit", text.as_bytes());
        for i in 0..model.masses.len() {
            let (row, needle) = (model.masses.row[i], model.masses.needle[i]);
            let interior = row > 0 && row + 1 < rows && needle > 1 && needle < wales;
            let springs: Vec<SpringKind> = model
                .adjacency
                .of(i as u32)
                .map(|(s, _)| model.springs.kind[s as usize])
                .collect();
            if interior {
                prop_assert_eq!(springs.len(), 8);
                prop_assert_eq!(springs.iter().filter(|k| **k == SpringKind::Yarn).count(), 2);
                prop_assert_eq!(springs.iter().filter(|k| **k == SpringKind::Intermesh).count(), 2);
                prop_assert_eq!(springs.iter().filter(|k| **k == SpringKind::Shear).count(), 4);
            } else {
                prop_assert!(springs.len() < 8);
            }
        }
    }
}

#[test]
fn the_json_export_has_the_fields_of_model_md_section_6() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/tiny_cable.knit");
    let model = build("tiny_cable.knit", &std::fs::read(path).unwrap());
    let mut bytes = Vec::new();
    model::json::write_json(&model, None, &mut bytes).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    assert!(
        text.starts_with("{\"format\":\"knitc-model\",\"version\":2,"),
        "{}",
        &text[..60]
    );
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    for key in [
        "wale_pitch",
        "course_height",
        "bed_gap",
        "yarn_radius",
        "k_yarn",
        "k_wale",
        "k_shear",
        "k_bend",
        "planar",
        "mass",
        "damping",
        "dt",
        "tolerance",
        "max_steps",
    ] {
        assert!(json["params"][key].is_number(), "params.{key}");
    }
    let masses = json["masses"].as_array().unwrap();
    assert_eq!(masses.len(), model.masses.len());
    for (i, mass) in masses.iter().enumerate() {
        for key in ["row", "course", "needle", "column"] {
            assert!(mass[key].is_u64(), "masses[{i}].{key}");
        }
        assert!(mass["bed"] == "front" || mass["bed"] == "back");
        assert_eq!(mass["yarn"], "main");
        let position: Vec<f64> = serde_json::from_value(mass["position"].clone()).unwrap();
        assert_eq!(position, model.positions[i]);
    }
    let springs = json["springs"].as_array().unwrap();
    assert_eq!(springs.len(), model.springs.len());
    for (i, spring) in springs.iter().enumerate() {
        assert_eq!(spring["a"], model.springs.a[i]);
        assert_eq!(spring["b"], model.springs.b[i]);
        assert_eq!(spring["kind"], model.springs.kind[i].name());
        // Full precision: the number read back is the same float.
        assert_eq!(spring["rest"].as_f64().unwrap(), model.springs.rest[i]);
        assert_eq!(spring["k"].as_f64().unwrap(), model.springs.k[i]);
    }
    let hinges = json["hinges"].as_array().unwrap();
    let h = &model.hinges;
    assert!(!hinges.is_empty());
    assert_eq!(hinges.len(), h.len());
    for (i, hinge) in hinges.iter().enumerate() {
        assert_eq!(hinge["a"], h.a[i]);
        assert_eq!(hinge["b"], h.b[i]);
        assert_eq!(hinge["c"], h.c[i]);
        assert_eq!(hinge["chain"], h.chain[i].name());
        assert_eq!(hinge["angle"].as_f64().unwrap(), h.angle[i]);
        assert_eq!(hinge["k"].as_f64().unwrap(), h.k[i]);
    }
    // Version 1 has no hinges and says so.
    let v1 = build(
        "tiny_cable.knit",
        version_1(&std::fs::read_to_string(path).unwrap()).as_bytes(),
    );
    let mut bytes = Vec::new();
    model::json::write_json(&v1, None, &mut bytes).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(json["version"], 1);
    assert!(json.get("hinges").is_none());
    assert_eq!(json["params"]["planar"], 0);
}

/// MODEL.md §3: every hinge is a row chain of three consecutive masses of one row's yarn or
/// a wale chain (a loop, its knitter, that one's knitter), pairwise distinct, with an initial
/// in-plane edge of at least p/4, its angle the initial turning angle, and each chain once.
#[test]
fn hinges_follow_the_chains_of_model_md() {
    for name in [
        "tuck_mesh.knit",
        "cable2x2.knit",
        "birdseye_jacquard.knit",
        "interlock.knit",
    ] {
        let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
        let model = build(name, &std::fs::read(path).unwrap());
        let h = &model.hinges;
        let s = &model.springs;
        let joined = |kind: SpringKind, a: u32, b: u32| {
            (0..s.len()).any(|i| {
                s.kind[i] == kind && ((s.a[i] == a && s.b[i] == b) || (s.a[i] == b && s.b[i] == a))
            })
        };
        let up = |a: u32, b: u32| {
            (0..s.len()).any(|i| s.kind[i] == SpringKind::Intermesh && s.a[i] == a && s.b[i] == b)
        };
        let mut seen = HashSet::new();
        for i in 0..h.len() {
            let (a, b, c) = (h.a[i], h.b[i], h.c[i]);
            assert!(a != b && b != c && a != c, "{name} hinge {i}");
            assert!(
                seen.insert((h.chain[i], b, a.min(c), a.max(c))),
                "{name}: hinge {i} twice"
            );
            match h.chain[i] {
                model::ChainKind::Row => {
                    assert!(joined(SpringKind::Yarn, a, b) && joined(SpringKind::Yarn, b, c))
                }
                model::ChainKind::Wale => assert!(up(a, b) && up(b, c), "{name} hinge {i}"),
            }
            let p = &model.positions;
            let (angle, shorter) =
                model::turning_angle(p[a as usize], p[b as usize], p[c as usize]);
            assert_eq!(angle, h.angle[i]);
            assert!(shorter >= model.params.wale_pitch / 4.0);
            assert_eq!(h.k[i], model.params.k_bend * model.params.k_yarn);
        }
        assert!(h.count(model::ChainKind::Wale) > 0, "{name}");
    }
}

/// The file alone is enough to recompute the model's forces: rebuild them from the JSON.
#[test]
fn the_json_alone_gives_the_same_forces() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/cable2x2.knit");
    let model = build("cable2x2.knit", &std::fs::read(path).unwrap());
    let mut bytes = Vec::new();
    model::json::write_json(&model, None, &mut bytes).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    let positions: Vec<[f64; 3]> = json["masses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| serde_json::from_value(m["position"].clone()).unwrap())
        .collect();
    let mut forces = vec![[0.0f64; 3]; positions.len()];
    for s in json["springs"].as_array().unwrap() {
        let (a, b) = (
            s["a"].as_u64().unwrap() as usize,
            s["b"].as_u64().unwrap() as usize,
        );
        let (rest, k) = (s["rest"].as_f64().unwrap(), s["k"].as_f64().unwrap());
        let d: Vec<f64> = (0..3).map(|c| positions[b][c] - positions[a][c]).collect();
        let len = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        for c in 0..3 {
            let f = k * (len - rest) * d[c] / len;
            forces[a][c] += f;
            forces[b][c] -= f;
        }
    }
    let ours = model.forces(&model.positions);
    for (i, (x, y)) in forces.iter().zip(&ours).enumerate() {
        for c in 0..3 {
            assert!((x[c] - y[c]).abs() < 1e-12, "mass {i}");
        }
    }
    assert!(
        ours.iter().any(|f| f.iter().any(|c| c.abs() > 1e-3)),
        "a cable starts strained"
    );
}
