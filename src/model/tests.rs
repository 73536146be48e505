//! Hand-checked models of small patterns.

use super::*;

fn built(text: &str) -> Built {
    let compiled = crate::compile("test.knit", text.as_bytes());
    assert!(
        !crate::diagnostics::has_errors(&compiled.diagnostics),
        "{:#?}",
        compiled.diagnostics
    );
    build(&compiled.diagram.unwrap())
}

fn model(text: &str) -> Model {
    let built = built(text);
    assert!(built.diagnostics.is_empty(), "{:#?}", built.diagnostics);
    built.model.unwrap()
}

/// The springs of one kind as (a, b, rest, k), for comparing with hand-written lists.
fn springs(m: &Model, kind: SpringKind) -> Vec<(MassId, MassId, f64, f64)> {
    (0..m.springs.len())
        .filter(|&s| m.springs.kind[s] == kind)
        .map(|s| {
            (
                m.springs.a[s],
                m.springs.b[s],
                m.springs.rest[s],
                m.springs.k[s],
            )
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

fn has(list: &[(MassId, MassId, f64, f64)], a: MassId, b: MassId, rest: f64, k: f64) -> bool {
    list.iter().any(|&(x, y, r, kk)| {
        ((x, y) == (a, b) || (x, y) == (b, a)) && close(r, rest) && close(kk, k)
    })
}

#[test]
fn three_row_jersey_exactly() {
    let m = model("wales 3\nyarn a\nrepeat 3 { row a front \"KKK\" }\n");
    assert_eq!(m.masses.len(), 9);
    for i in 0..9 {
        let (row, needle) = (i / 3, i % 3);
        assert_eq!(
            m.positions[i],
            [needle as f64, 0.8 * row as f64, 0.0],
            "mass {i}"
        );
        assert_eq!(m.masses.column(i as MassId), 2 * (needle as u32 + 1) - 1);
    }
    let yarn = springs(&m, SpringKind::Yarn);
    assert_eq!(yarn.len(), 6);
    for r in 0..3 {
        assert!(has(&yarn, 3 * r, 3 * r + 1, 1.0, 1.0));
        assert!(has(&yarn, 3 * r + 1, 3 * r + 2, 1.0, 1.0));
    }
    let intermesh = springs(&m, SpringKind::Intermesh);
    assert_eq!(intermesh.len(), 6);
    for i in 0..6 {
        assert!(has(&intermesh, i, i + 3, 0.8, 1.0), "intermesh {i}");
    }
    let shear = springs(&m, SpringKind::Shear);
    let diagonal = (1.0f64 + 0.64).sqrt();
    assert_eq!(shear.len(), 8);
    for (a, b) in [
        (0, 4),
        (1, 3),
        (1, 5),
        (2, 4),
        (3, 7),
        (4, 6),
        (4, 8),
        (5, 7),
    ] {
        assert!(has(&shear, a, b, diagonal, 0.25), "shear {a}-{b}");
    }
    // The interior mass has its eight springs.
    assert_eq!(m.adjacency.of(4).count(), 8);
}

#[test]
fn a_tuck_joins_the_yarn_to_the_loop_that_knits_it_off() {
    let m = model(
        "wales 4\nyarn a\nrow a front \"KKKK\"\nrow a front \"KTKK\"\nrow a front \"KKKK\"\n",
    );
    // Row 2's f2 loop (mass 8: rows 0 and 1 have 4 + 3 masses) knits off the tuck and row 0's
    // f2 loop.
    assert_eq!(m.masses.len(), 11);
    assert_eq!(m.tucks_tied, 1);
    let knit_off = 8;
    assert_eq!((m.masses.row[knit_off], m.masses.needle[knit_off]), (2, 2));
    let yarn = springs(&m, SpringKind::Yarn);
    // Row 1's yarn reaches up to the tied mass, rest lengths from the tuck's own needle f2.
    assert!(has(&yarn, 4, knit_off as MassId, 1.0, 1.0));
    assert!(has(&yarn, knit_off as MassId, 5, 1.0, 1.0));
    let intermesh = springs(&m, SpringKind::Intermesh);
    assert!(has(&intermesh, 1, knit_off as MassId, 0.8, 1.0));
    // The tuck's mass starts two courses above the loop it knits off: held over courses.
    let stretched = m.positions[knit_off][1] - m.positions[1][1];
    assert!(close(stretched, 1.6));
}

#[test]
fn a_racked_transfer_makes_an_inclined_intermesh_spring_with_its_rest_length() {
    let m = model(
        "wales 4\nyarn a\nrow a front \"KKKK\"\nxfer f2 -> back\nrack 1\nxfer b2 -> front\nrack 0\nrow a front \"KKKK\"\n",
    );
    // Row 0 f2 (mass 1) and f3 (mass 2) are both knitted off by row 1 f3 (mass 6).
    let intermesh = springs(&m, SpringKind::Intermesh);
    assert!(has(&intermesh, 1, 6, 0.8, 1.0));
    assert!(has(&intermesh, 2, 6, 0.8, 1.0));
    let s = (0..m.springs.len())
        .find(|&s| m.springs.kind[s] == SpringKind::Intermesh && m.springs.a[s] == 1)
        .unwrap();
    // Inclined: one pitch across, one course up, longer than its rest length.
    assert!(close(m.length(&m.positions, s), (1.0f64 + 0.64).sqrt()));
    // f2 in row 1 had nothing to knit off.
    assert!(!intermesh.iter().any(|&(_, b, _, _)| b == 5));
}

#[test]
fn a_birdseye_course_spreads_back_loops_in_y() {
    let m = model(
        "gating interlock\nwales 2\nyarn a\nyarn b\ncourse {\n row a front \"KK\" back \"K-\"\n row b back \"-K\"\n row a back \"K-\"\n}\nrow a front \"KK\" back \"KK\"\n",
    );
    let back_b1: Vec<f64> = (0..m.masses.len())
        .filter(|&i| {
            m.masses.bed[i] == Bed::Back && m.masses.needle[i] == 1 && m.masses.course[i] == 0
        })
        .map(|i| m.positions[i][1])
        .collect();
    assert_eq!(back_b1, [0.0, 0.4]);
    let back_b2: Vec<f64> = (0..m.masses.len())
        .filter(|&i| {
            m.masses.bed[i] == Bed::Back && m.masses.needle[i] == 2 && m.masses.course[i] == 0
        })
        .map(|i| m.positions[i][1])
        .collect();
    assert_eq!(back_b2, [0.0]);
    for i in 0..m.masses.len() {
        let z = if m.masses.bed[i] == Bed::Back {
            -0.5
        } else {
            0.0
        };
        assert_eq!(m.positions[i][2], z);
    }
}

#[test]
fn a_stack_of_two_loops_knitted_off_together_gives_two_springs() {
    let m = model(
        "wales 2\nyarn a\nrow a front \"KK\"\nrow a back \"KK\"\nxfer f1 -> back\nrow a back \"KK\"\n",
    );
    // Masses: f1 0, f2 1, b1 2, b2 3, then row 2: b1 4, b2 5.
    let intermesh = springs(&m, SpringKind::Intermesh);
    let dz_rest = (0.64f64 + 0.25).sqrt();
    assert!(has(&intermesh, 2, 4, 0.8, 1.0));
    assert!(has(&intermesh, 0, 4, dz_rest, 0.8 / dz_rest));
    assert!(has(&intermesh, 3, 5, 0.8, 1.0));
    assert_eq!(intermesh.len(), 3, "f2 is never knitted off");
}

#[test]
fn a_dropped_loop_is_knitted_off_by_nothing_and_its_needle_starts_anew() {
    let m =
        model("wales 2\nyarn a\nrepeat 2 { row a front \"KK\" }\ndrop f1\nrow a front \"KK\"\n");
    // Masses: row 1 f1 0, f2 1; row 2 f1 2, f2 3; row 3 f1 4, f2 5.
    let intermesh = springs(&m, SpringKind::Intermesh);
    assert!(has(&intermesh, 0, 2, 0.8, 1.0));
    assert!(has(&intermesh, 1, 3, 0.8, 1.0));
    assert!(has(&intermesh, 3, 5, 0.8, 1.0));
    assert_eq!(
        intermesh.len(),
        3,
        "the dropped loop 2 holds nothing and nothing holds it"
    );
}

#[test]
fn rib_gating_offsets_the_back_layer_by_half_a_pitch() {
    let m = model("gating rib\nwales 2\nyarn a\nrow a front \"K-\" back \"-K\"\n");
    assert_eq!(m.positions, [[0.0, 0.0, 0.0], [1.5, 0.0, -0.5]]);
    let yarn = springs(&m, SpringKind::Yarn);
    let rest = (1.5f64 * 1.5 + 0.25).sqrt();
    assert!(has(&yarn, 0, 1, rest, 1.0 / rest));
}

#[test]
fn a_tuck_never_knitted_off_gets_its_own_mass() {
    let m = model("wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"TK\"\n");
    assert_eq!(m.masses.len(), 4);
    assert_eq!(m.masses.kind[2], MassKind::Tuck);
    assert_eq!(m.tucks_tied, 0);
}

#[test]
fn forces_obey_newtons_third_law_and_vanish_at_rest() {
    let m = model("wales 4\nyarn a\nrepeat 4 { row a front \"KTKK\" }\nrow a front \"KKKK\"\n");
    let f = m.forces(&m.positions);
    for c in 0..3 {
        let total: f64 = f.iter().map(|v| v[c]).sum();
        assert!(total.abs() < 1e-12, "component {c}: {total}");
    }
    let jersey = model("wales 4\nyarn a\nrepeat 4 { row a front \"KKKK\" }\n");
    assert!(
        jersey
            .forces(&jersey.positions)
            .iter()
            .all(|v| v.iter().all(|c| c.abs() < 1e-12))
    );
}

#[test]
fn a_model_over_the_spring_limit_is_an_error_naming_the_size() {
    let compiled = crate::compile(
        "big.knit",
        b"wales 10\nyarn a\nrepeat 10 { row a front \"K\" * 10 }\n",
    );
    let built = build_limited(&compiled.diagram.unwrap(), 100);
    assert!(built.model.is_none());
    let d = &built.diagnostics[0];
    assert!(d.is_error());
    assert!(d.message.contains("the limit is 100"), "{}", d.message);
    assert!(d.message.contains("100 loops"), "{}", d.message);
}

#[test]
fn two_tucks_tied_to_one_mass_in_one_row_give_one_yarn_spring_per_pair() {
    // f2's tuck is transferred onto b3, which holds a tuck too: both are knitted off by row 1's
    // b3 loop, which then stands twice in row 0's chain (b2 between its two tuck nodes).
    let m = model(
        "wales 4\nyarn a\nrow a front \"KT-K\" back \"KKTK\"\nrack -1\nxfer f2 -> back\nrack 0\nrow a back \"KKKK\"\n",
    );
    let yarn = springs(&m, SpringKind::Yarn);
    let mut pairs: Vec<(MassId, MassId)> = yarn
        .iter()
        .map(|&(a, b, _, _)| (a.min(b), a.max(b)))
        .collect();
    let before = pairs.len();
    pairs.sort_unstable();
    pairs.dedup();
    assert_eq!(pairs.len(), before, "{yarn:?}");
}

#[test]
fn a_loop_held_on_a_slider_is_placed_as_a_loop_moved_through_an_empty_needle() {
    // f3's loop shifts onto f2 through the back slider while b3 holds its own loop; without
    // the back loop, the same shift through the empty b3 builds the same front wales. No
    // stitch happens while a loop is held, so the slider leaves nothing in the model but the
    // move.
    let slider = model(
        "wales 4\nyarn a\nrow a front \"KKKK\" back \"--K-\"\nxfer f3 -> back slider\n\
         rack -1\nxfer bs3 -> front\nrack 0\nrow a front \"KKKK\" back \"--K-\"\n",
    );
    let through_b3 = model(
        "wales 4\nyarn a\nrow a front \"KKKK\"\nxfer f3 -> back\nrack -1\nxfer b3 -> front\n\
         rack 0\nrow a front \"KKKK\"\n",
    );
    // Masses: row 1 f1 0, f2 1, f3 2, b3 3, f4 4; row 2 f1 5, f2 6, f3 7, b3 8, f4 9.
    let intermesh = springs(&slider, SpringKind::Intermesh);
    assert!(
        has(&intermesh, 2, 6, 0.8, 1.0),
        "f3's loop is knitted off on f2"
    );
    assert!(has(&intermesh, 1, 6, 0.8, 1.0), "with f2's own");
    assert!(has(&intermesh, 3, 8, 0.8, 1.0), "b3's loop stayed on b3");
    assert_eq!(intermesh.len(), 5);
    // The front wales of both: masses 0..3 and 4..8 there are 0, 1, 2, 4 and 5, 6, 7, 9 here.
    let front = [0, 1, 2, 4, 5, 6, 7, 9];
    let plain = springs(&through_b3, SpringKind::Intermesh);
    assert_eq!(plain.len(), 4);
    for (a, b, rest, k) in plain {
        let (a, b) = (front[a as usize], front[b as usize]);
        assert!(has(&intermesh, a, b, rest, k), "{a}-{b}");
    }
    for (i, &m) in front.iter().enumerate() {
        assert_eq!(slider.positions[m as usize], through_b3.positions[i]);
    }
}

#[test]
fn a_racked_row_is_warned_of_once_where_its_yarn_may_turn_and_not_where_it_keeps_its_order() {
    // At rack 1, f1 stands at 0 and b4 at 4: the yarn runs rightwards from f1 to b4, as the
    // two stand at rack 0 (0 and 3).
    let text = "wales 4\nyarn a\n\
                row a at rack 1 front \"K---\" back \"---K\"\n\
                row a front \"K---\" back \"---K\"\n";
    model(text);
    // At rack 1 b1 stands with f2: the yarn meets f2 then b1, one place along the bed, and
    // can relax with b1 on either side of f2 (it stands left of it at rack 0).
    let together = built(
        "wales 4\nyarn a\n\
         row a at rack 1 front \"-K-K\" back \"K-K-\"\n\
         row a front \"-K-K\" back \"K-K-\"\n",
    );
    let [warning] = &together.diagnostics[..] else {
        panic!("{:#?}", together.diagnostics)
    };
    assert!(warning.message.contains(" 2 pairs "), "{}", warning.message);
    // A racked row inside a repeat is one statement: warned of once.
    let repeated = built(
        "wales 5\nyarn a\nset bed_gap = 0.5\n\
         repeat 3 {\n  row a at rack -2 front \"-K-K-\" back \"--K-K\"\n}\n\
         row a front \"-K-K-\" back \"--K-K\"\n",
    );
    assert_eq!(repeated.diagnostics.len(), 1, "{:#?}", repeated.diagnostics);
}

#[test]
fn a_racked_row_joins_its_needles_in_the_carriage_order_at_rest_lengths_of_its_racking() {
    // Half gauge: front on even wales, back on odd ones; at rack -2 b3 stands at 1, left of f2
    // (at 2), and b5 at 3: the yarn meets b3 f2 b5 f4 (column order is f2 b3 f4 b5).
    let text = "wales 5\nyarn a\nset bed_gap = 0.5\n\
                row a at rack -2 front \"-K-K-\" back \"--K-K\"\n\
                row a front \"-K-K-\" back \"--K-K\"\n";
    let built = built(text);
    // b3 -> f2 and b5 -> f4 run leftwards as laid, rightwards as the needles stand at rack 0.
    let [warning] = &built.diagnostics[..] else {
        panic!("{:#?}", built.diagnostics)
    };
    assert_eq!(warning.code, "knit::racked_crossing");
    assert!(warning.message.contains(" 2 pairs "), "{}", warning.message);
    assert!(text[warning.span.start as usize..].starts_with("row a at rack -2"));
    let m = built.model.unwrap();
    // Masses in column order: f2 = 0, b3 = 1, f4 = 2, b5 = 3; then the next row 4..8.
    let yarn = springs(&m, SpringKind::Yarn);
    let g = 0.5f64;
    let across = (1.0 + g * g).sqrt();
    // The racked row: b3 - f2 - b5 - f4, every step one pitch along the bed and across.
    assert_eq!(
        &yarn[..3],
        &[
            (1, 0, across, 1.0 / across),
            (0, 3, across, 1.0 / across),
            (3, 2, across, 1.0 / across),
        ]
    );
    // The plain row in column order: f2 b3 f4 b5, one pitch and across each.
    assert_eq!(
        &yarn[3..],
        &[
            (4, 5, across, 1.0 / across),
            (5, 6, across, 1.0 / across),
            (6, 7, across, 1.0 / across),
        ]
    );
    // The loops stay on their needles: each knitted off by the next row's loop on it.
    let intermesh = springs(&m, SpringKind::Intermesh);
    for mass in 0..4 {
        assert!(
            intermesh
                .iter()
                .any(|&(a, b, _, _)| (a, b) == (mass, mass + 4))
        );
    }
    // Placed on their needles as in every row (the rack is undone before the next row).
    assert_eq!(m.positions[1][0], 2.0);
    assert_eq!(m.positions[0][0], 1.0);
}

#[test]
fn a_row_at_the_gatings_own_racking_builds_the_plain_rows_model() {
    let rib = "gating rib\nwales 3\nyarn a\n";
    let rows = "row a front \"KKK\" back \"KKK\"\nrow a front \"KKK\" back \"KKK\"\n";
    let plain = model(&format!("{rib}{rows}"));
    let racked = model(&format!(
        "{rib}{}",
        rows.replacen("row a", "row a at rack 0.25", 1)
    ));
    assert_eq!(
        springs(&plain, SpringKind::Yarn),
        springs(&racked, SpringKind::Yarn)
    );
    // At -0.75 every back needle stands half a pitch left of its front one: b1 f1 b2 f2 b3 f3.
    // Its yarn meets each pair the other way round than they stand at rack 0.25: warned.
    let left = built(&format!(
        "{rib}{}",
        rows.replacen("row a", "row a at rack -0.75", 1)
    ));
    let codes: Vec<_> = left.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["knit::racked_crossing"]);
    assert!(left.diagnostics[0].message.contains(" 3 pairs "));
    let left = left.model.unwrap();
    let g = 0.5f64;
    let half = (0.25 + g * g).sqrt();
    let yarn = springs(&left, SpringKind::Yarn);
    let order: Vec<(MassId, MassId)> = yarn[..5].iter().map(|s| (s.0, s.1)).collect();
    assert_eq!(order, [(1, 0), (0, 3), (3, 2), (2, 5), (5, 4)]);
    assert!(yarn[..5].iter().all(|s| close(s.2, half)));
}
