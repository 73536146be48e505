//! `knitc export FILE -o OUT.(obj|json|ply) [--undeformed] [--region WALES,ROWS] [--timings]`

use std::io::Write;
use std::time::Instant;

use super::render::report;
use super::scene::{self, SceneArgs, Timings};
use super::{EXIT_ERRORS, EXIT_OK, Output};
use crate::export::{self, ExportError, Format, WriteOptions};
use crate::geometry::{self, GeometryOptions};

#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The file: .obj (with .mtl beside it), .ply or .json; `-` writes JSON to standard output.
    #[arg(short, long, value_name = "OUT.obj|OUT.ply|OUT.json")]
    pub output: String,
}

pub fn run<O: Write, E: Write>(args: &ExportArgs, output: &mut Output<O, E>) -> u8 {
    match export_file(args, output) {
        Ok(()) => EXIT_OK,
        Err(code) => code,
    }
}

fn export_file<O: Write, E: Write>(args: &ExportArgs, output: &mut Output<O, E>) -> Result<(), u8> {
    let format = match args.output.as_str() {
        "-" => Some(Format::Json),
        path => Format::from_path(path).filter(|format| !format.is_picture()),
    };
    let format = match format {
        Some(format) => format,
        None => {
            let _ = writeln!(
                output.err,
                "error: cannot tell the file format of {}: name it .obj, .ply or .json (or - for JSON on standard output)",
                args.output
            );
            return Err(EXIT_ERRORS);
        }
    };
    let (scene, region, relaxation) = scene::prepare(&args.scene, output)?;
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
    let state = if args.scene.undeformed {
        "undeformed"
    } else {
        "relaxed"
    };
    let mtl_path = std::path::Path::new(&args.output).with_extension("mtl");
    let mtl_name = mtl_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let write_options = WriteOptions {
        state,
        library_name: Some(&mtl_name),
        ..WriteOptions::default()
    };
    let panels = [&geometry];
    // The materials are one line per yarn: held until the OBJ that names them is written.
    let mut library = Vec::new();
    let written = write_to(&args.output, output, |out| {
        let library = format
            .has_library()
            .then_some(&mut library as &mut dyn Write);
        export::write(format, &panels, &write_options, out, library)
    })
    .and_then(|()| match format.has_library() {
        true => write_to(&mtl_path.to_string_lossy(), output, |out| {
            Ok(out.write_all(&library)?)
        }),
        false => Ok(()),
    });
    let mesh_time = clock.elapsed();
    if let Err((path, error)) = written {
        let _ = writeln!(output.err, "error: cannot write {path}: {error}");
        return Err(EXIT_ERRORS);
    }
    if args.scene.timings {
        let what = match format {
            Format::Obj | Format::Ply => format!("tubes and {}", format.name()),
            _ => format.name().to_owned(),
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
    write: impl FnOnce(&mut dyn Write) -> Result<(), ExportError>,
) -> Result<(), (String, ExportError)> {
    let result = if path == "-" {
        write(&mut output.out).and_then(|()| Ok(output.out.flush()?))
    } else {
        std::fs::File::create(path)
            .map_err(ExportError::from)
            .and_then(|file| {
                let mut writer = std::io::BufWriter::with_capacity(1 << 20, file);
                write(&mut writer)?;
                Ok(writer.flush()?)
            })
    };
    result.map_err(|error| (path.to_owned(), error))
}
