//! An orthographic picture of the yarns as SVG. Every row's curve is cut into short pieces of
//! nearly constant depth, and the pieces of all rows are drawn back to front, so a yarn passes
//! over or under another as it does in space. Each piece is three strokes — a dark one of the
//! yarn's full width, the yarn's colour narrower, a light thin one offset towards the upper
//! left — which makes the yarn read as round, and its colour is darkened with depth so the back
//! layer reads as behind the front.

use std::fmt::Write as _;

use super::push_decimal;
use crate::geometry::Geometry;

/// The face the picture is seen from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// Looking at the front face (down the -z axis).
    Front,
    /// Looking at the back face: x mirrored, depth reversed.
    Back,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SvgOptions {
    /// Picture width in pixels; the height follows from the geometry.
    pub width: u32,
    pub view: View,
    pub background: [u8; 3],
}

impl Default for SvgOptions {
    fn default() -> SvgOptions {
        SvgOptions {
            width: 1200,
            view: View::Front,
            background: [0x5b, 0x60, 0x66],
        }
    }
}

/// One geometry drawn in the picture; several are laid side by side at one scale.
pub type Panel<'a> = &'a Geometry;

/// Shades of depth: a piece's colour is one of these steps between the back and the front.
const LEVELS: usize = 8;
/// Points of one SVG path, about.
const PATH_POINTS: usize = 150;

/// A run of one row's curve of nearly constant depth.
struct Piece {
    /// Mean depth in steps of a yarn radius from the back of the panel.
    bucket: i64,
    level: usize,
    yarn: usize,
    /// Range in the shared screen points.
    start: u32,
    end: u32,
}

/// The picture of `panels` side by side (undeformed beside relaxed, for instance).
pub fn svg(panels: &[Panel], options: &SvgOptions) -> String {
    let flip = match options.view {
        View::Front => 1.0,
        View::Back => -1.0,
    };
    let Layout {
        radius,
        boxes,
        widths,
        gap,
        world_height,
        margin,
        scale,
        width,
        height,
    } = layout(panels, options);
    // A piece spans at most 1.5 yarn diameters in depth, so a leg (2r in front of its layer)
    // and the head it passes over (2r behind) never share one; pieces are drawn in order of
    // their mean depth, in steps of a radius.
    let span = 3.0 * radius;
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut left = margin;
    for (panel, (geometry, (lo, hi))) in panels.iter().zip(&boxes).enumerate() {
        let top = margin + 0.5 * (world_height - (hi[1] - lo[1])) * scale;
        let (near, far) = if flip > 0.0 {
            (hi[2], lo[2])
        } else {
            (-lo[2], -hi[2])
        };
        // A single layer is only lightly shaded through its thickness; a back layer is darker.
        let shading_depth = (near - far).max(12.0 * radius);
        let screen = |p: &[f64; 3]| {
            let x = if flip > 0.0 {
                p[0] - lo[0]
            } else {
                hi[0] - p[0]
            };
            [left + x * scale, top + (hi[1] - p[1]) * scale]
        };
        let mut close = |start: usize, end: usize, depth_sum: f64, yarn: u32| {
            let depth = depth_sum / (end - start) as f64;
            let t = 1.0 - ((near - depth) / shading_depth).clamp(0.0, 1.0);
            pieces.push(Piece {
                bucket: ((depth - far) / radius).floor() as i64,
                level: (t * (LEVELS - 1) as f64).round() as usize,
                yarn: yarn as usize,
                start: start as u32,
                end: end as u32,
            });
        };
        for row in &geometry.rows {
            let Some(first) = row.curve.first() else {
                continue;
            };
            let mut start = points.len();
            let mut depth_sum = 0.0;
            let (mut low, mut high) = (flip * first[2], flip * first[2]);
            for (i, p) in row.curve.iter().enumerate() {
                let depth = flip * p[2];
                if depth.max(high) - depth.min(low) > span {
                    // Cut in the middle of the segment, so both butt ends are square to the same
                    // direction and meet without a wedge.
                    let previous = screen(&row.curve[i - 1]);
                    let here = screen(p);
                    let middle_depth = 0.5 * (flip * row.curve[i - 1][2] + depth);
                    points.push([0.5 * (previous[0] + here[0]), 0.5 * (previous[1] + here[1])]);
                    close(start, points.len(), depth_sum + middle_depth, row.yarn);
                    start = points.len() - 1;
                    depth_sum = middle_depth;
                    (low, high) = (middle_depth, middle_depth);
                }
                points.push(screen(p));
                depth_sum += depth;
                (low, high) = (low.min(depth), high.max(depth));
            }
            if points.len() - start >= 2 {
                close(start, points.len(), depth_sum, row.yarn);
            } else {
                points.truncate(start);
            }
        }
        left += (widths[panel] + gap) * scale;
    }
    // Back to front.
    pieces.sort_by_key(|p| (p.bucket, p.level, p.yarn));

    let mut out = Vec::with_capacity(points.len() * 40 + 4096);
    let _ = write!(
        Text(&mut out),
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\">\n<style>path{{fill:none;stroke-linecap:butt;stroke-linejoin:round}}\n"
    );
    let looks = panels.first().map(|g| g.yarns.as_slice()).unwrap_or(&[]);
    for (yarn, look) in looks.iter().enumerate() {
        let full = 2.0 * look.radius * scale;
        for level in 0..LEVELS {
            let light = 0.55 + 0.45 * level as f64 / (LEVELS - 1) as f64;
            let base = shade(look.color, light);
            let dark = shade(look.color, light * 0.45);
            let bright = mix(base, [255, 255, 255], 0.5);
            let _ = writeln!(
                Text(&mut out),
                ".y{yarn}l{level}o{{stroke:{};stroke-width:{:.2}}}.y{yarn}l{level}b{{stroke:{};stroke-width:{:.2}}}.y{yarn}l{level}h{{stroke:{};stroke-width:{:.2}}}",
                hex(dark),
                full,
                hex(base),
                full * 0.72,
                hex(bright),
                full * 0.22
            );
        }
    }
    let [r, g, b] = options.background;
    let _ = writeln!(
        Text(&mut out),
        "</style>\n<rect width=\"{width}\" height=\"{height}\" fill=\"#{r:02x}{g:02x}{b:02x}\"/>"
    );
    // One path per stroke for a run of pieces of one band, shade and yarn, cut at about
    // PATH_POINTS points: fewer paths save the rasterizer's per-path work, and shorter ones its
    // edge sorting.
    let mut groups: Vec<&[Piece]> = Vec::new();
    for same in pieces.chunk_by(|a, b| (a.bucket, a.level, a.yarn) == (b.bucket, b.level, b.yarn)) {
        let mut from = 0;
        let mut count = 0;
        for (i, piece) in same.iter().enumerate() {
            count += (piece.end - piece.start) as usize;
            if count >= PATH_POINTS {
                groups.push(&same[from..=i]);
                from = i + 1;
                count = 0;
            }
        }
        if from < same.len() {
            groups.push(&same[from..]);
        }
    }
    for group in groups {
        let (yarn, level) = (group[0].yarn, group[0].level);
        let radius_px = looks.get(yarn).map_or(0.0, |l| l.radius * scale);
        // Below three pixels across, the highlight would only blur the yarn.
        let strokes: &[(char, f64, f64)] = if radius_px < 1.5 {
            &[('o', 0.0, 0.0), ('b', 0.0, 0.0)]
        } else {
            &[
                ('o', 0.0, 0.0),
                ('b', 0.0, 0.0),
                ('h', -0.2 * radius_px, -0.24 * radius_px),
            ]
        };
        for &(kind, dx, dy) in strokes {
            let _ = write!(Text(&mut out), "<path class=\"y{yarn}l{level}{kind}\" d=\"");
            for piece in group {
                let run = &points[piece.start as usize..piece.end as usize];
                for (i, p) in run.iter().enumerate() {
                    out.push(if i == 0 { b'M' } else { b'L' });
                    push_decimal(&mut out, p[0] + dx, 1);
                    out.push(b' ');
                    push_decimal(&mut out, p[1] + dy, 1);
                }
            }
            out.extend_from_slice(b"\"/>\n");
        }
    }
    out.extend_from_slice(b"</svg>\n");
    String::from_utf8(out).unwrap_or_default()
}

/// Where the panels go in the picture, at one scale.
struct Layout {
    /// The largest yarn radius.
    radius: f64,
    /// Each panel's box, widened by the radius.
    boxes: Vec<([f64; 3], [f64; 3])>,
    widths: Vec<f64>,
    gap: f64,
    world_height: f64,
    margin: f64,
    /// Pixels per unit.
    scale: f64,
    width: u32,
    height: u32,
}

fn layout(panels: &[Panel], options: &SvgOptions) -> Layout {
    let radius = panels
        .iter()
        .flat_map(|g| g.yarns.iter().map(|y| y.radius))
        .fold(1e-9, f64::max);
    let boxes: Vec<([f64; 3], [f64; 3])> = panels
        .iter()
        .map(|g| {
            let (lo, hi) = g.bounds().unwrap_or(([0.0; 3], [1.0; 3]));
            (lo.map(|c| c - radius), hi.map(|c| c + radius))
        })
        .collect();
    let widths: Vec<f64> = boxes.iter().map(|(lo, hi)| hi[0] - lo[0]).collect();
    let total: f64 = widths.iter().sum();
    let gap = if panels.len() > 1 { 0.06 * total } else { 0.0 };
    let world_width = (total + gap * panels.len().saturating_sub(1) as f64).max(1e-9);
    let world_height = boxes
        .iter()
        .map(|(lo, hi)| hi[1] - lo[1])
        .fold(1e-9, f64::max);
    let margin = (options.width as f64 * 0.02).max(4.0);
    let scale = ((options.width as f64 - 2.0 * margin).max(1.0)) / world_width;
    let height = (world_height * scale + 2.0 * margin).round().max(1.0) as u32;
    Layout {
        radius,
        boxes,
        widths,
        gap,
        world_height,
        margin,
        scale,
        width: options.width,
        height,
    }
}

/// The curve sampling tolerance (a fraction of the yarn radius, as
/// [`crate::geometry::sample_curves`] takes it) that keeps the picture's curves within a
/// quarter pixel of the spline: coarse pictures of large patterns need far fewer samples.
pub fn picture_tolerance(panels: &[Panel], options: &SvgOptions) -> f64 {
    let layout = layout(panels, options);
    (0.5 / (layout.scale * layout.radius)).clamp(0.02, 0.5)
}

fn shade(color: [u8; 3], factor: f64) -> [u8; 3] {
    color.map(|c| (f64::from(c) * factor).round().clamp(0.0, 255.0) as u8)
}

fn mix(a: [u8; 3], b: [u8; 3], t: f64) -> [u8; 3] {
    std::array::from_fn(|k| (f64::from(a[k]) * (1.0 - t) + f64::from(b[k]) * t).round() as u8)
}

fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// `fmt::Write` into the byte buffer.
struct Text<'a>(&'a mut Vec<u8>);

impl std::fmt::Write for Text<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.0.extend_from_slice(s.as_bytes());
        Ok(())
    }
}
