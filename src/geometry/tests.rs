use super::*;

fn compiled(text: &str) -> (Diagram, Model) {
    let compiled = crate::compile("test.knit", text.as_bytes());
    let diagram = compiled.diagram.expect("valid test pattern");
    let model = crate::model::build(&diagram).model.expect("model");
    (diagram, model)
}

#[test]
fn a_vertical_axis_needs_no_rotation_and_a_downward_one_a_half_turn() {
    assert_eq!(rotation_to([0.0, 0.8, 0.0], 1e-12), Rotation3::identity());
    assert_eq!(rotation_to([0.0, 0.0, 0.0], 1e-12), Rotation3::identity());
    let down = rotation_to([0.0, -2.0, 0.0], 1e-12) * Vector3::y();
    assert!((down - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
    let tilted = rotation_to([1.0, 1.0, 0.0], 1e-12) * Vector3::y();
    let expected = Vector3::new(1.0, 1.0, 0.0).normalize();
    assert!((tilted - expected).norm() < 1e-12);
}

#[test]
fn jersey_loops_sit_on_their_masses_with_shared_feet() {
    let (diagram, model) = compiled("wales 3\nyarn a\nrow a front \"KKK\"\nrow a front \"KKK\"\n");
    let g = control_points(
        &diagram,
        &model,
        &model.positions,
        &GeometryOptions::default(),
    );
    assert_eq!(g.rows.len(), 2);
    assert_eq!((g.loops, g.tucks, g.hidden), (6, 0, 0));
    // Left foot, then per loop its body and one foot: 1 + 3 · 7.
    assert_eq!(g.rows[0].control.len(), 22);
    let r = model.params.yarn_radius;
    assert_eq!(g.rows[0].control[7], [0.5, 0.0, -2.0 * r]);
    // The head of a bottom loop hangs from the root of the loop above it.
    let head = g.rows[0].control[1 + 2];
    assert!((head[1] - (0.8 + 0.44 * 0.8)).abs() < 1e-12);
}

#[test]
fn the_front_view_skips_back_loops_behind_knitted_front_needles() {
    let text = "wales 4\nyarn a\nrepeat 3 {\n  course {\n    row a front \"K-K-\" back \"-K-K\"\n    row a front \"-K-K\" back \"K-K-\"\n  }\n}\n";
    let (diagram, model) = compiled(text);
    let front = GeometryOptions {
        side: Side::Front,
        ..GeometryOptions::default()
    };
    let g = control_points(&diagram, &model, &model.positions, &front);
    assert_eq!((g.loops, g.hidden), (12, 12));
    let both = control_points(
        &diagram,
        &model,
        &model.positions,
        &GeometryOptions::default(),
    );
    assert_eq!((both.loops, both.hidden), (24, 0));
}

#[test]
fn a_region_keeps_only_its_wales_and_rows() {
    let (diagram, model) = compiled("wales 6\nyarn a\nrepeat 5 { row a front \"KKKKKK\" }\n");
    let options = GeometryOptions {
        region: Some(Region {
            wales: 2..=4,
            rows: 2..=3,
        }),
        ..GeometryOptions::default()
    };
    let g = control_points(&diagram, &model, &model.positions, &options);
    assert_eq!(g.rows.iter().map(|r| r.row).collect::<Vec<_>>(), [1, 2]);
    assert_eq!(g.loops, 6);
    assert!(
        g.rows[0]
            .stitches
            .iter()
            .all(|s| (2..=4).contains(&s.needle))
    );
}
