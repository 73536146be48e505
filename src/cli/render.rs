//! `knitc render FILE -o OUT.(svg|png) [--undeformed] [--side front|back] [--size W]
//! [--region WALES,ROWS] [--compare] [--timings]`

use std::io::Write;
use std::time::Instant;

use clap::ValueEnum;

use super::scene::{self, Scene, SceneArgs, Timings};
use super::{EXIT_ERRORS, EXIT_OK, Output};
use crate::export::{self, ExportError, Format, SvgOptions, View, WriteOptions};
use crate::geometry::{self, Geometry, GeometryOptions, Side};

/// The face a picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Face {
    Front,
    Back,
}

#[derive(clap::Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The picture: .svg or .png; `-` writes SVG to standard output.
    #[arg(short, long, value_name = "OUT.svg|OUT.png")]
    pub output: String,
    /// The face to look at; stitches of the other layer hidden behind it are not built.
    #[arg(long, value_enum, default_value_t = Face::Front)]
    pub side: Face,
    /// Picture width in pixels (the height follows).
    #[arg(long, value_name = "W", default_value_t = 1200, value_parser = clap::value_parser!(u32).range(16..=16384))]
    pub size: u32,
    /// Undeformed on the left, relaxed on the right, at one scale.
    #[arg(long, conflicts_with = "undeformed")]
    pub compare: bool,
}

pub fn run<O: Write, E: Write>(args: &RenderArgs, output: &mut Output<O, E>) -> u8 {
    match render(args, output) {
        Ok(()) => EXIT_OK,
        Err(code) => code,
    }
}

fn render<O: Write, E: Write>(args: &RenderArgs, output: &mut Output<O, E>) -> Result<(), u8> {
    let format = match args.output.as_str() {
        "-" => Some(Format::Svg),
        path => Format::from_path(path).filter(|format| format.is_picture()),
    };
    let format = match format {
        Some(format) => format,
        None => {
            let _ = writeln!(
                output.err,
                "error: cannot tell the picture format of {}: name it .svg or .png (or - for SVG on standard output)",
                args.output
            );
            return Err(EXIT_ERRORS);
        }
    };
    let (scene, region, relaxation) = scene::prepare(&args.scene, output)?;
    let (side, view) = match args.side {
        Face::Front => (Side::Front, View::Front),
        Face::Back => (Side::Back, View::Back),
    };
    let options = GeometryOptions {
        region,
        side,
        ..GeometryOptions::default()
    };
    let clock = Instant::now();
    let mut panels: Vec<Geometry> = Vec::new();
    if args.scene.undeformed || args.compare {
        panels.push(control_points(&scene, &scene.model.positions, &options));
    }
    if let Some(relaxed) = &relaxation {
        panels.push(control_points(&scene, &relaxed.positions, &options));
    }
    let control_time = clock.elapsed();

    let clock = Instant::now();
    let svg_options = SvgOptions {
        width: args.size,
        view,
        ..SvgOptions::default()
    };
    let tolerance = {
        let refs: Vec<&Geometry> = panels.iter().collect();
        export::picture_tolerance(&refs, &svg_options)
    };
    for geometry in &mut panels {
        geometry::sample_curves(geometry, tolerance);
    }
    let curves_time = clock.elapsed();
    let clock = Instant::now();
    let refs: Vec<&Geometry> = panels.iter().collect();
    let write_options = WriteOptions {
        svg: svg_options,
        ..WriteOptions::default()
    };
    let mut bytes = Vec::new();
    export::write(format, &refs, &write_options, &mut bytes, None).map_err(|error| {
        let advice = match error {
            ExportError::TooLarge { .. } => "; ask for a smaller --size",
            _ => "",
        };
        let _ = writeln!(output.err, "error: {error}{advice}");
        EXIT_ERRORS
    })?;
    let picture_time = clock.elapsed();
    let drawing = curves_time + picture_time;
    scene::write_output(&args.output, &bytes, output)?;
    let state = relaxation.as_ref().map_or_else(
        || "undeformed (not relaxed)".to_owned(),
        |r| r.summary.trim_end().to_owned(),
    );
    let summary = format!(
        "wrote {}: \"{}\", {} loops, {} masses, {} springs; {state}\n",
        args.output,
        scene.diagram.name,
        scene.diagram.loops.len(),
        scene.model.masses.len(),
        scene.model.springs.len()
    );
    report(&summary, &args.output, output);
    if args.scene.timings {
        let timings = Timings {
            model: scene.model_time,
            relaxation: relaxation.as_ref().map(|r| (r.time, r.steps, r.solver)),
            control_points: control_time,
            drawing,
            drawing_parts: format!(
                "curves {}, {} {}",
                scene::seconds(curves_time),
                format.name(),
                scene::seconds(picture_time)
            ),
        };
        report(&timings.report(&scene), &args.output, output);
    }
    Ok(())
}

fn control_points(scene: &Scene, positions: &[[f64; 3]], options: &GeometryOptions) -> Geometry {
    geometry::control_points(&scene.diagram, &scene.model, positions, options)
}

/// Timings go to standard output, or standard error when the picture does.
pub fn report<O: Write, E: Write>(text: &str, path: &str, output: &mut Output<O, E>) {
    let _ = if path == "-" {
        output.err.write_all(text.as_bytes())
    } else {
        output.out.write_all(text.as_bytes())
    };
}
