//! The geometry as JSON, for other tools: per row its yarn, the control points, which of them
//! belong to which stitch, and the sampled curve. Floats at full precision.

use std::io::Write;

use serde::Serialize;

use crate::geometry::{Direction, Geometry, Shape, StitchPoints};

#[derive(Serialize)]
struct Header<'a> {
    format: &'static str,
    version: u32,
    pattern: &'a str,
    /// `"undeformed"` or `"relaxed"`.
    state: &'a str,
    yarns: Vec<Yarn<'a>>,
}

#[derive(Serialize)]
struct Yarn<'a> {
    name: &'a str,
    color: String,
    radius: f64,
}

#[derive(Serialize)]
struct Row<'a> {
    /// 1-based knitting row, as `knitc diagram` numbers them.
    row: u32,
    course: u32,
    yarn: &'a str,
    direction: &'static str,
    radius: f64,
    stitches: Vec<Stitch>,
    control: &'a [[f64; 3]],
    curve: &'a [[f64; 3]],
}

#[derive(Serialize)]
struct Stitch {
    /// Index of the loop or tuck in the diagram.
    source: u32,
    shape: Shape,
    bed: &'static str,
    needle: u32,
    /// Index of its first body point in `control`, and how many (0 when hidden).
    first: u32,
    count: u32,
}

impl From<&StitchPoints> for Stitch {
    fn from(s: &StitchPoints) -> Stitch {
        Stitch {
            source: s.source,
            shape: s.shape,
            bed: s.bed.name(),
            needle: s.needle,
            first: s.first,
            count: s.count,
        }
    }
}

/// Writes `{"format": "knitc-geometry", "version": 1, "pattern", "state", "yarns", "rows"}`,
/// one row at a time.
pub fn write_json(geometry: &Geometry, state: &str, out: &mut dyn Write) -> std::io::Result<()> {
    let header = Header {
        format: "knitc-geometry",
        version: 1,
        pattern: &geometry.name,
        state,
        yarns: geometry
            .yarns
            .iter()
            .map(|y| Yarn {
                name: &y.name,
                color: {
                    let [r, g, b] = y.color;
                    format!("#{r:02x}{g:02x}{b:02x}")
                },
                radius: y.radius,
            })
            .collect(),
    };
    let mut text = serde_json::to_vec(&header)?;
    // Reopen the object to stream the rows into it.
    text.pop();
    text.extend_from_slice(b",\"rows\":[");
    out.write_all(&text)?;
    for (i, row) in geometry.rows.iter().enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        let row = Row {
            row: row.row + 1,
            course: row.course,
            yarn: geometry
                .yarns
                .get(row.yarn as usize)
                .map_or("", |y| y.name.as_str()),
            direction: match row.direction {
                Direction::Right => "right",
                Direction::Left => "left",
            },
            radius: row.radius,
            stitches: row.stitches.iter().map(Stitch::from).collect(),
            control: &row.control,
            curve: &row.curve,
        };
        serde_json::to_writer(&mut *out, &row)?;
    }
    out.write_all(b"]}\n")
}
