//! The yarns the preview draws: the geometry stage's curves of every row in the relaxed state,
//! seen from one side (the other layer's hidden stitches left out), projected on the fabric
//! plane and cut into segments sorted far to near, so the near yarn's colour wins a cell. The
//! curves are sampled to the resolution of the screen they are drawn on (about half a Braille
//! dot) and rasterised into its Braille cells, on the worker thread: the preview only copies
//! the cells, so a large pattern costs the UI thread the pane's cells, not its stitches.

use crate::diagram::Diagram;
use crate::geometry::{self, GeometryOptions, Side};
use crate::model::Model;

/// One straight piece of yarn on the picture plane (x mirrored for the back).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub from: [f32; 2],
    pub to: [f32; 2],
    /// Index into the diagram's yarns.
    pub yarn: u32,
    /// How near it is, 0 (the far side of the fabric) to [`DEPTH_LEVELS`] − 1 (the near side).
    pub shade: u8,
}

/// Depth levels of the segments: the far ones are drawn darker, so which yarn passes over
/// which (a cable's cross, a back-bed loop behind a front one) shows in the colour.
pub const DEPTH_LEVELS: u8 = 4;

/// The yarns from one side, rasterised.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct YarnPicture {
    /// The box holding every segment.
    pub low: [f64; 2],
    pub high: [f64; 2],
    pub raster: Raster,
}

/// The segments of one side, far first, and the box holding them.
struct Projection {
    segments: Vec<Segment>,
    low: [f64; 2],
    high: [f64; 2],
}

/// A picture rasterised into Braille cells, so drawing it costs the cells, not the segments
/// (a 300 × 300 pattern has half a million).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Raster {
    /// Columns and lines.
    pub cells: (u16, u16),
    /// Per cell, row by row: its dots as the bits of a Braille character (U+2800 + bits).
    pub dots: Vec<u8>,
    /// Per cell: the yarn and depth level of the nearest segment in it.
    pub color: Vec<(u32, u8)>,
}

/// The bit of each dot of a Braille cell, by line (0–3) and column (0–1).
const BRAILLE: [[u8; 2]; 4] = [[0x01, 0x08], [0x02, 0x10], [0x04, 0x20], [0x40, 0x80]];

impl Raster {
    /// The segments (far first) drawn into `cells` over the world box `x` × `y`.
    fn draw(segments: &[Segment], cells: (u16, u16), x: [f64; 2], y: [f64; 2]) -> Raster {
        let (columns, lines) = (usize::from(cells.0), usize::from(cells.1));
        let mut raster = Raster {
            cells,
            dots: vec![0; columns * lines],
            color: vec![(0, 0); columns * lines],
        };
        let (width, height) = (2 * columns, 4 * lines);
        if width == 0 || height == 0 {
            return raster;
        }
        let scale = [width as f64 / (x[1] - x[0]), height as f64 / (y[1] - y[0])];
        let to_dots = |p: [f32; 2]| {
            [
                (f64::from(p[0]) - x[0]) * scale[0],
                (y[1] - f64::from(p[1])) * scale[1],
            ]
        };
        for segment in segments {
            let (a, b) = (to_dots(segment.from), to_dots(segment.to));
            let steps = (b[0] - a[0]).abs().max((b[1] - a[1]).abs()).ceil().max(1.0);
            for k in 0..=steps as usize {
                let t = k as f64 / steps;
                let (dx, dy) = (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t);
                if !(0.0..width as f64).contains(&dx) || !(0.0..height as f64).contains(&dy) {
                    continue;
                }
                let (dx, dy) = (dx as usize, dy as usize);
                let cell = (dy / 4) * columns + dx / 2;
                raster.dots[cell] |= BRAILLE[dy % 4][dx % 2];
                raster.color[cell] = (segment.yarn, segment.shade);
            }
        }
        raster
    }
}

/// World bounds for a picture of `cells` holding the box `low`–`high` with `pad` around it,
/// keeping its aspect ratio (a cell is about twice as tall as wide, its dots square).
pub fn bounds(cells: (u16, u16), low: [f64; 2], high: [f64; 2], pad: f64) -> ([f64; 2], [f64; 2]) {
    let (mut width, mut height) = (high[0] - low[0] + 2.0 * pad, high[1] - low[1] + 2.0 * pad);
    let aspect = f64::from(cells.0.max(1)) / (2.0 * f64::from(cells.1.max(1)));
    if width / height < aspect {
        width = height * aspect;
    } else {
        height = width / aspect;
    }
    let centre = [(low[0] + high[0]) / 2.0, (low[1] + high[1]) / 2.0];
    (
        [centre[0] - width / 2.0, centre[0] + width / 2.0],
        [centre[1] - height / 2.0, centre[1] + height / 2.0],
    )
}

/// The pictures from the front and from the back.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Yarns {
    pub front: YarnPicture,
    pub back: YarnPicture,
    /// The Braille dots they were sampled for.
    pub dots: (u32, u32),
}

/// Braille dots of the preview the pictures are sampled for, when no frame was drawn yet.
pub const DEFAULT_DOTS: (u32, u32) = (240, 120);

/// Both sides' pictures of a state, sampled for a picture of `dots` Braille dots.
pub fn yarns(diagram: &Diagram, model: &Model, positions: &[[f64; 3]], dots: (u32, u32)) -> Yarns {
    Yarns {
        front: picture(diagram, model, positions, Side::Front, dots),
        back: picture(diagram, model, positions, Side::Back, dots),
        dots,
    }
}

/// The picture from one side (`Side::Back`: mirrored left to right, the back layer near),
/// rasterised into the cells of `dots`.
pub fn picture(
    diagram: &Diagram,
    model: &Model,
    positions: &[[f64; 3]],
    side: Side,
    dots: (u32, u32),
) -> YarnPicture {
    let Projection {
        segments,
        low,
        high,
    } = project(diagram, model, positions, side, dots);
    let cells = (
        u16::try_from(dots.0 / 2).unwrap_or(u16::MAX),
        u16::try_from(dots.1 / 4).unwrap_or(u16::MAX),
    );
    let (x, y) = bounds(cells, low, high, 0.25 * model.params.wale_pitch);
    YarnPicture {
        raster: Raster::draw(&segments, cells, x, y),
        low,
        high,
    }
}

/// The segments from one side, sampled for `dots`.
fn project(
    diagram: &Diagram,
    model: &Model,
    positions: &[[f64; 3]],
    side: Side,
    dots: (u32, u32),
) -> Projection {
    let options = GeometryOptions {
        side,
        ..GeometryOptions::default()
    };
    let geometry = geometry::control_points(diagram, model, positions, &options);
    let Some((low, high)) = geometry.bounds() else {
        return Projection {
            segments: Vec::new(),
            low: [0.0; 2],
            high: [0.0; 2],
        };
    };
    // World length of one dot when the fabric fills the picture.
    let dot = ((high[0] - low[0]) / f64::from(dots.0.max(1)))
        .max((high[1] - low[1]) / f64::from(dots.1.max(1)))
        .max(1e-9 * model.params.wale_pitch);
    let flip = if side == Side::Back { -1.0 } else { 1.0 };
    let radius = geometry
        .yarns
        .iter()
        .map(|y| y.radius)
        .fold(model.params.yarn_radius, f64::max);
    let mut pieces: Vec<(i64, f64, Segment)> = Vec::new();
    let mut curve = Vec::new();
    for row in &geometry.rows {
        // Control points closer than a quarter dot are merged, the curve kept within half one.
        geometry::sample(&row.control, 0.5 * dot, 0.25 * dot, &mut curve);
        let mut last: Option<[f64; 3]> = None;
        for (i, &p) in curve.iter().enumerate() {
            let Some(from) = last else {
                last = Some(p);
                continue;
            };
            let end = i + 1 == curve.len();
            if !end && (p[0] - from[0]).hypot(p[1] - from[1]) < 0.5 * dot {
                continue;
            }
            let depth = flip * 0.5 * (from[2] + p[2]);
            pieces.push((
                (depth / radius).floor() as i64,
                depth,
                Segment {
                    from: [(flip * from[0]) as f32, from[1] as f32],
                    to: [(flip * p[0]) as f32, p[1] as f32],
                    yarn: row.yarn,
                    shade: 0,
                },
            ));
            last = Some(p);
        }
    }
    // Far to near, and in row order within one depth; shaded over at least 12 radii, so a
    // single layer is only lightly shaded through its thickness (as the SVG pictures are).
    pieces.sort_by_key(|&(bucket, _, _)| bucket);
    let (far, near) = pieces.iter().fold(
        (f64::INFINITY, f64::NEG_INFINITY),
        |(lo, hi), &(_, d, _)| (lo.min(d), hi.max(d)),
    );
    let thickness = (near - far).max(12.0 * radius);
    for (_, depth, segment) in &mut pieces {
        let t = (1.0 - (near - *depth) / thickness).clamp(0.0, 1.0);
        segment.shade = (t * f64::from(DEPTH_LEVELS - 1)).round() as u8;
    }
    let (x0, x1) = if flip > 0.0 {
        (low[0], high[0])
    } else {
        (-high[0], -low[0])
    };
    Projection {
        segments: pieces.into_iter().map(|(_, _, s)| s).collect(),
        low: [x0, low[1]],
        high: [x1, high[1]],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(text: &str) -> (Diagram, Model) {
        let diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
        let model = crate::model::build(&diagram).model.unwrap();
        (diagram, model)
    }

    #[test]
    fn the_back_is_the_front_mirrored_and_the_work_follows_the_dots() {
        let (diagram, model) = state(include_str!("../../examples/tiny_tuck.knit"));
        let coarse = project(&diagram, &model, &model.positions, Side::Front, (40, 20));
        let fine = project(&diagram, &model, &model.positions, Side::Front, (400, 200));
        assert!(!coarse.segments.is_empty());
        assert!(
            fine.segments.len() > 3 * coarse.segments.len(),
            "{} then {}",
            coarse.segments.len(),
            fine.segments.len()
        );
        // A single-bed fabric shows every stitch from the back too: the same segments,
        // mirrored, in another order (the far side is now near).
        let back = project(&diagram, &model, &model.positions, Side::Back, (40, 20));
        assert_eq!(
            (back.low[0], back.high[0]),
            (-coarse.high[0], -coarse.low[0])
        );
        let key = |s: &Segment| [s.from[0], s.from[1], s.to[0], s.to[1]].map(f32::to_bits);
        let mut mirrored: Vec<_> = coarse
            .segments
            .iter()
            .map(|s| {
                key(&Segment {
                    from: [-s.from[0], s.from[1]],
                    to: [-s.to[0], s.to[1]],
                    ..*s
                })
            })
            .collect();
        let mut seen: Vec<_> = back.segments.iter().map(key).collect();
        mirrored.sort_unstable();
        seen.sort_unstable();
        assert_eq!(mirrored, seen);
        for s in &coarse.segments {
            for p in [s.from, s.to] {
                let x = f64::from(p[0]);
                assert!(
                    x >= coarse.low[0] - 1e-6 && x <= coarse.high[0] + 1e-6,
                    "{x}"
                );
            }
        }
    }

    #[test]
    fn the_raster_has_each_dot_a_segment_passes_and_the_nearest_colour() {
        let segment = |from: [f32; 2], to: [f32; 2], yarn| Segment {
            from,
            to,
            yarn,
            shade: 0,
        };
        // A box of 4 × 2 dots per cell over 2 × 1 cells: a line along the top dots, then a
        // nearer one across the second cell.
        let segments = [
            segment([0.0, 3.9], [4.0, 3.9], 0),
            segment([2.5, 0.1], [3.5, 3.9], 1),
        ];
        let raster = Raster::draw(&segments, (2, 1), [0.0, 4.0], [0.0, 4.0]);
        assert_eq!(
            raster.dots[0],
            0x01 | 0x08,
            "the top dots of the first cell"
        );
        assert_eq!(raster.dots[1] & 0x09, 0x09, "and of the second");
        assert!(raster.dots[1].count_ones() >= 4, "{:08b}", raster.dots[1]);
        assert_eq!(raster.color, vec![(0, 0), (1, 0)]);
        let (x, y) = bounds((2, 1), [0.0, 0.0], [4.0, 1.0], 0.0);
        assert_eq!(
            (x, y),
            ([0.0, 4.0], [-1.5, 2.5]),
            "square dots: 4 wide, 4 tall"
        );
    }
}
