//! `knitc export FILE -o OUT.(obj|json|ply) [--undeformed] [--region WALES,ROWS] [--timings]`

use std::io::Write;
use std::time::Instant;

use super::render::report;
use super::scene::{self, RegionArg, Timings};
use super::{EXIT_ERRORS, EXIT_OK, Output};
use crate::export;
use crate::geometry::{self, GeometryOptions};

pub struct ExportArgs {
    pub file: String,
    pub output: String,
    pub undeformed: bool,
    pub region: Option<RegionArg>,
    pub timings: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Obj,
    Json,
    Ply,
}

pub fn run<O: Write, E: Write>(args: &ExportArgs, output: &mut Output<O, E>) -> u8 {
    match export_file(args, output) {
        Ok(()) => EXIT_OK,
        Err(code) => code,
    }
}

fn export_file<O: Write, E: Write>(args: &ExportArgs, output: &mut Output<O, E>) -> Result<(), u8> {
    let format = match (
        args.output.as_str(),
        scene::extension(&args.output).as_str(),
    ) {
        ("-", _) | (_, "json") => Format::Json,
        (_, "obj") => Format::Obj,
        (_, "ply") => Format::Ply,
        _ => {
            let _ = writeln!(
                output.err,
                "error: cannot tell the file format of {}: name it .obj, .ply or .json (or - for JSON on standard output)",
                args.output
            );
            return Err(EXIT_ERRORS);
        }
    };
    let (scene, region, relaxation) =
        scene::prepare(&args.file, args.region.as_ref(), args.undeformed, output)?;
    let positions = relaxation
        .as_ref()
        .map_or(&scene.model.positions, |r| &r.positions);
    let options = GeometryOptions {
        region,
        ..GeometryOptions::default()
    };
    let clock = Instant::now();
    let mut geometry = geometry::control_points(&scene.diagram, &scene.model, positions, &options);
    let control_time = clock.elapsed();
    let clock = Instant::now();
    geometry::sample_curves(&mut geometry, options.tolerance);
    let curves_time = clock.elapsed();

    let clock = Instant::now();
    let state = if args.undeformed {
        "undeformed"
    } else {
        "relaxed"
    };
    let mtl_path = std::path::Path::new(&args.output).with_extension("mtl");
    let mtl_name = mtl_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let written = write_to(&args.output, output, |out| match format {
        Format::Json => export::write_json(&geometry, state, out),
        Format::Ply => export::write_ply(&geometry, out),
        Format::Obj => export::write_obj(&geometry, Some(&mtl_name), out),
    })
    .and_then(|()| match format {
        Format::Obj => write_to(&mtl_path.to_string_lossy(), output, |out| {
            export::write_mtl(&geometry, out)
        }),
        _ => Ok(()),
    });
    let mesh_time = clock.elapsed();
    if let Err((path, error)) = written {
        let _ = writeln!(output.err, "error: cannot write {path}: {error}");
        return Err(EXIT_ERRORS);
    }
    if args.timings {
        let what = match format {
            Format::Json => "JSON",
            Format::Obj => "tubes and OBJ",
            Format::Ply => "tubes and PLY",
        };
        let timings = Timings {
            model: scene.model_time,
            relaxation: relaxation.as_ref().map(|r| (r.time, r.steps, r.solver)),
            control_points: control_time,
            drawing: curves_time + mesh_time,
            drawing_parts: format!(
                "curves {}, {what} {}",
                scene::seconds(curves_time),
                scene::seconds(mesh_time)
            ),
        };
        report(&timings.report(&scene), &args.output, output);
    }
    Ok(())
}

/// Streams `write` into a file (buffered), or standard output for `-`.
fn write_to<O: Write, E: Write>(
    path: &str,
    output: &mut Output<O, E>,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), (String, std::io::Error)> {
    let result = if path == "-" {
        write(&mut output.out).and_then(|()| output.out.flush())
    } else {
        std::fs::File::create(path).and_then(|file| {
            let mut writer = std::io::BufWriter::with_capacity(1 << 20, file);
            write(&mut writer)?;
            writer.flush()
        })
    };
    result.map_err(|error| (path.to_owned(), error))
}
