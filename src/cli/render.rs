//! `knitc render FILE -o OUT.(svg|png) [--undeformed] [--side front|back] [--size W]
//! [--region WALES,ROWS] [--compare] [--timings]`

use std::io::Write;
use std::time::{Duration, Instant};

use clap::ValueEnum;

use super::scene::{self, RegionArg, Scene, Timings};
use super::{EXIT_ERRORS, EXIT_OK, Output};
use crate::export::{self, SvgOptions, View};
use crate::geometry::{self, Geometry, GeometryOptions, Side};

/// The face a picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Face {
    Front,
    Back,
}

pub struct RenderArgs {
    pub file: String,
    pub output: String,
    pub undeformed: bool,
    pub side: Face,
    pub size: u32,
    pub region: Option<RegionArg>,
    pub compare: bool,
    pub timings: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

pub fn run<O: Write, E: Write>(args: &RenderArgs, output: &mut Output<O, E>) -> u8 {
    match render(args, output) {
        Ok(()) => EXIT_OK,
        Err(code) => code,
    }
}

fn render<O: Write, E: Write>(args: &RenderArgs, output: &mut Output<O, E>) -> Result<(), u8> {
    let format = match (
        args.output.as_str(),
        scene::extension(&args.output).as_str(),
    ) {
        ("-", _) | (_, "svg") => Format::Svg,
        (_, "png") => Format::Png,
        _ => {
            let _ = writeln!(
                output.err,
                "error: cannot tell the picture format of {}: name it .svg or .png (or - for SVG on standard output)",
                args.output
            );
            return Err(EXIT_ERRORS);
        }
    };
    let (scene, region, relaxation) =
        scene::prepare(&args.file, args.region.as_ref(), args.undeformed, output)?;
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
    if args.undeformed || args.compare {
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
    let svg = export::svg(&refs, &svg_options);
    let svg_time = clock.elapsed();
    let mut raster_time = Duration::ZERO;
    let mut raster_parts = String::new();
    let bytes = match format {
        Format::Svg => svg.into_bytes(),
        Format::Png => {
            let clock = Instant::now();
            let pixmap = export::rasterize(&svg).map_err(|error| {
                let _ = writeln!(output.err, "error: {error}");
                EXIT_ERRORS
            })?;
            let rendered = clock.elapsed();
            let clock = Instant::now();
            let png = export::encode(&pixmap).map_err(|error| {
                let _ = writeln!(output.err, "error: {error}");
                EXIT_ERRORS
            })?;
            let encoded = clock.elapsed();
            raster_time = rendered + encoded;
            raster_parts = format!(
                ", raster {} ({}×{} px), PNG {}",
                scene::seconds(rendered),
                pixmap.width(),
                pixmap.height(),
                scene::seconds(encoded)
            );
            png
        }
    };
    let drawing = curves_time + svg_time + raster_time;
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
    if args.timings {
        let timings = Timings {
            model: scene.model_time,
            relaxation: relaxation.as_ref().map(|r| (r.time, r.steps, r.solver)),
            control_points: control_time,
            drawing,
            drawing_parts: format!(
                "curves {}, SVG {}{raster_parts}",
                scene::seconds(curves_time),
                scene::seconds(svg_time)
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
