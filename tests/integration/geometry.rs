//! Loop geometry and export: control-point snapshots, properties of the rotation and
//! translation on generated patterns, and the files read back by other libraries (tobj, usvg,
//! the PNG header).

use std::fmt::Write as _;
use std::process::Command;

use knitc::diagram::Diagram;
use knitc::export::{self, SvgOptions};
use knitc::geometry::{self, Geometry, GeometryOptions, LOWER, UPPER};
use knitc::model::Model;
use proptest::prelude::*;

use crate::generate::valid_file;

fn compile(name: &str, text: &[u8]) -> (Diagram, Model) {
    let compiled = knitc::compile(name, text);
    let diagram = compiled
        .diagram
        .unwrap_or_else(|| panic!("{name}: {:#?}", compiled.diagnostics));
    let model = knitc::model::build(&diagram).model.unwrap();
    (diagram, model)
}

fn example(name: &str) -> (Diagram, Model) {
    let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    compile(name, &std::fs::read(path).unwrap())
}

fn undeformed(diagram: &Diagram, model: &Model) -> Geometry {
    geometry::build(
        diagram,
        model,
        &model.positions,
        &GeometryOptions::default(),
    )
}

/// Control points rounded to 4 decimals, a line per stitch.
fn snapshot(g: &Geometry) -> String {
    let point = |p: &[f64; 3]| {
        let r = |c: f64| {
            let v = (c * 1e4).round() / 1e4;
            if v == 0.0 { 0.0 } else { v }
        };
        format!("({}, {}, {})", r(p[0]), r(p[1]), r(p[2]))
    };
    let mut out = String::new();
    for row in &g.rows {
        let _ = writeln!(
            out,
            "row {} course {} yarn {} {:?}: {} points, starts {}",
            row.row + 1,
            row.course,
            g.yarns[row.yarn as usize].name,
            row.direction,
            row.control.len(),
            point(&row.control[0])
        );
        for s in &row.stitches {
            let body = &row.control[s.first as usize..(s.first + s.count) as usize];
            let after = row.control.get((s.first + s.count) as usize);
            let _ = writeln!(
                out,
                "  {} {}{}: {} then {}",
                s.shape.name(),
                s.bed.letter(),
                s.needle,
                body.iter().map(point).collect::<Vec<_>>().join(" "),
                after.map_or("end".to_owned(), point)
            );
        }
    }
    out
}

#[test]
fn control_points_of_small_patterns_are_pinned() {
    for name in ["tiny_tuck.knit", "tiny_cable.knit"] {
        let (diagram, model) = example(name);
        let g = geometry::control_points(
            &diagram,
            &model,
            &model.positions,
            &GeometryOptions::default(),
        );
        insta::assert_snapshot!(
            format!("geometry_{}", name.trim_end_matches(".knit")),
            snapshot(&g)
        );
    }
    let rib = b"pattern \"rib\"\ngating rib\nwales 4\nyarn a\nrepeat 2 { row a front \"K-K-\" back \"-K-K\" }\n";
    let (diagram, model) = compile("rib.knit", rib);
    let g = geometry::control_points(
        &diagram,
        &model,
        &model.positions,
        &GeometryOptions::default(),
    );
    insta::assert_snapshot!("geometry_rib", snapshot(&g));
}

/// Random displacements of up to `size` pitches per mass, from a seed.
fn displaced(model: &Model, seed: u64, size: f64) -> Vec<[f64; 3]> {
    let mut state = seed | 1;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    model
        .positions
        .iter()
        .map(|p| {
            [
                p[0] + size * next(),
                p[1] + size * next(),
                p[2] + size * next(),
            ]
        })
        .collect()
}

fn distances(points: &[[f64; 3]]) -> Vec<f64> {
    let mut out = Vec::new();
    for (i, a) in points.iter().enumerate() {
        for b in &points[i + 1..] {
            out.push(geometry::distance(*a, *b));
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn geometry_properties_hold_on_generated_patterns(
        (text, _, _) in valid_file(),
        seed in any::<u64>(),
        size in 0.0f64..0.6,
    ) {
        let (diagram, model) = compile("generated.knit", text.as_bytes());
        let options = GeometryOptions::default();
        let before = undeformed(&diagram, &model);

        // Zero displacement reproduces the undeformed geometry exactly.
        let same = model.positions.clone();
        prop_assert_eq!(&geometry::build(&diagram, &model, &same, &options), &before);

        let moved = displaced(&model, seed, size);
        let after = geometry::build(&diagram, &model, &moved, &options);
        prop_assert_eq!(before.rows.len(), after.rows.len());
        for (a, b) in before.rows.iter().zip(&after.rows) {
            prop_assert!(b.curve.iter().flatten().all(|c| c.is_finite()), "row {}", b.row);
            prop_assert!(b.control.iter().flatten().all(|c| c.is_finite()));
            for (s, t) in a.stitches.iter().zip(&b.stitches) {
                prop_assert_eq!(s.source, t.source);
                if s.count == 0 {
                    continue;
                }
                // The rotation moves each rigid part of a loop without changing its shape.
                for part in [&LOWER[..], &UPPER[..]] {
                    let pick = |row: &geometry::YarnRow, first: u32| -> Vec<[f64; 3]> {
                        part.iter().map(|&i| row.control[first as usize + i]).collect()
                    };
                    for (x, y) in distances(&pick(a, s.first)).iter().zip(distances(&pick(b, t.first))) {
                        prop_assert!((x - y).abs() < 1e-9, "{} vs {}", x, y);
                    }
                }
            }
        }
    }
}

#[test]
fn a_rigid_motion_of_all_masses_moves_the_geometry_with_it() {
    let (diagram, model) = example("tiny_cable.knit");
    let before = undeformed(&diagram, &model);
    let shift = [0.25, -1.5, 0.125];
    let moved: Vec<[f64; 3]> = model
        .positions
        .iter()
        .map(|p| [p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]])
        .collect();
    let after = geometry::build(&diagram, &model, &moved, &GeometryOptions::default());
    for (a, b) in before.rows.iter().zip(&after.rows) {
        for (p, q) in a.control.iter().zip(&b.control) {
            for k in 0..3 {
                assert!((p[k] + shift[k] - q[k]).abs() < 1e-12);
            }
        }
    }
}

fn temp_path(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("knitc-geometry-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn the_obj_mesh_reads_back_with_valid_indices_and_normals() {
    let (diagram, model) = example("tiny_tuck.knit");
    let g = undeformed(&diagram, &model);
    let obj = temp_path("tiny_tuck.obj");
    let mut bytes = Vec::new();
    export::write_obj(&g, Some("tiny_tuck.mtl"), &mut bytes).unwrap();
    std::fs::write(&obj, &bytes).unwrap();
    let mut mtl = Vec::new();
    export::write_mtl(&g, &mut mtl).unwrap();
    std::fs::write(obj.with_extension("mtl"), &mtl).unwrap();

    let (models, materials) = tobj::load_obj(&obj, &tobj::GPU_LOAD_OPTIONS).unwrap();
    let materials = materials.unwrap();
    assert_eq!(models.len(), g.rows.len());
    assert_eq!(materials.len(), 1);
    let kd = materials[0].diffuse.unwrap();
    let [r, gr, b] = g.yarns[0].color.map(|c| f32::from(c) / 255.0);
    assert!((kd[0] - r).abs() < 1e-3 && (kd[1] - gr).abs() < 1e-3 && (kd[2] - b).abs() < 1e-3);
    for m in &models {
        let mesh = &m.mesh;
        let vertices = mesh.positions.len() / 3;
        assert!(vertices > 0);
        assert_eq!(mesh.normals.len(), mesh.positions.len());
        assert_eq!(mesh.indices.len() % 3, 0);
        assert!(mesh.indices.iter().all(|&i| (i as usize) < vertices));
        for n in mesh.normals.chunks(3) {
            let length = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((length - 1.0).abs() < 1e-3, "normal {n:?}");
        }
        assert_eq!(mesh.material_id, Some(0));
    }
    let _ = std::fs::remove_file(obj.with_extension("mtl"));
    let _ = std::fs::remove_file(obj);
}

#[test]
fn the_ply_header_counts_match_the_data() {
    let (diagram, model) = example("tiny_cable.knit");
    let g = undeformed(&diagram, &model);
    let mut bytes = Vec::new();
    export::write_ply(&g, &mut bytes).unwrap();
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap()
        + 11;
    let header = String::from_utf8_lossy(&bytes[..end]).into_owned();
    let count = |what: &str| -> usize {
        header
            .lines()
            .find_map(|l| l.strip_prefix(what))
            .unwrap()
            .trim()
            .parse()
            .unwrap()
    };
    let (vertices, faces) = (count("element vertex "), count("element face "));
    // Every face is a quad wall or a triangle cap; 8 cap triangles per tube end.
    let mut mesh = knitc::geometry::Mesh::default();
    for row in &g.rows {
        knitc::geometry::tube(&row.curve, row.radius, export::TUBE_SIDES, &mut mesh);
    }
    assert_eq!(
        (vertices, faces),
        (
            mesh.positions.len(),
            mesh.quads.len() + mesh.triangles.len()
        )
    );
    assert_eq!(
        bytes.len() - end,
        vertices * 27 + mesh.quads.len() * 17 + mesh.triangles.len() * 13
    );
}

#[test]
fn the_svg_parses_back_and_the_png_has_the_width_asked_for() {
    let (diagram, model) = example("tuck_mesh.knit");
    let g = undeformed(&diagram, &model);
    let options = SvgOptions {
        width: 480,
        ..SvgOptions::default()
    };
    let svg = export::svg(&[&g, &g], &options);
    let tree = resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).unwrap();
    assert_eq!(tree.size().width(), 480.0);
    assert!(tree.root().has_children());
    let png = export::png(&svg).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!((width, height), (480, tree.size().height() as u32));
}

#[test]
fn json_has_every_row_and_its_points() {
    let (diagram, model) = example("tiny_tuck.knit");
    let g = undeformed(&diagram, &model);
    let mut bytes = Vec::new();
    export::write_json(&g, "undeformed", &mut bytes).unwrap();
    let value: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(value["format"], "knitc-geometry");
    assert_eq!(value["state"], "undeformed");
    let rows = value["rows"].as_array().unwrap();
    assert_eq!(rows.len(), g.rows.len());
    assert_eq!(rows[1]["stitches"][1]["shape"], "tuck");
    assert_eq!(
        rows[0]["control"].as_array().unwrap().len(),
        g.rows[0].control.len()
    );
}

fn knitc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_knitc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

#[test]
fn render_and_export_from_the_command_line() {
    let png = temp_path("tuck.png");
    let out = knitc(&[
        "render",
        "examples/tiny_tuck.knit",
        "-o",
        png.to_str().unwrap(),
        "--undeformed",
        "--size",
        "321",
        "--timings",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("control-point calculation"), "{stdout}");
    assert!(
        stdout.contains("not relaxed"),
        "--undeformed never relaxes: {stdout}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(u32::from_be_bytes(bytes[16..20].try_into().unwrap()), 321);

    let obj = temp_path("cable.obj");
    let out = knitc(&[
        "export",
        "examples/tiny_cable.knit",
        "-o",
        obj.to_str().unwrap(),
        "--undeformed",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(obj.with_extension("mtl").exists());
    for path in [png, obj.with_extension("mtl"), obj] {
        let _ = std::fs::remove_file(path);
    }

    let svg = knitc(&[
        "render",
        "examples/jersey.knit",
        "-o",
        "-",
        "--undeformed",
        "--region",
        "1-4,1-3",
    ]);
    assert_eq!(svg.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&svg.stdout).starts_with("<svg"));
}

#[test]
fn bad_arguments_are_clear_errors() {
    let outside = knitc(&[
        "render",
        "examples/jersey.knit",
        "-o",
        "-",
        "--undeformed",
        "--region",
        "1-99,",
    ]);
    assert_eq!(outside.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&outside.stderr).contains("reach past the pattern's 24 wales"));
    let malformed = knitc(&[
        "render",
        "examples/jersey.knit",
        "-o",
        "-",
        "--region",
        "1-4",
    ]);
    assert_eq!(malformed.status.code(), Some(2));
    let format = knitc(&[
        "export",
        "examples/jersey.knit",
        "-o",
        "x.stl",
        "--undeformed",
    ]);
    assert_eq!(format.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&format.stderr).contains(".obj, .ply or .json"));
    for command in ["render", "export"] {
        let help = knitc(&[command, "--help"]);
        assert!(String::from_utf8_lossy(&help.stdout).contains("Examples:"));
    }
}
