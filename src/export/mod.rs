//! Stage 6: pictures and files from the geometry — SVG and PNG (through resvg), OBJ tube
//! meshes with an MTL colour per yarn, binary PLY, and JSON of control points and curves.
//! Writers take any `io::Write`; only the CLI opens files.

mod format;
mod json;
mod mesh;
mod png;
mod svg;

pub use format::{Format, WriteOptions, write};
pub use json::write_json;
pub use mesh::{TUBE_SIDES, write_mtl, write_obj, write_ply};
pub use png::{encode, png, rasterize};
pub use svg::{Panel, SvgOptions, View, picture_tolerance, svg};

/// Why a picture or file could not be made.
#[derive(Debug)]
pub enum ExportError {
    Io(std::io::Error),
    /// The picture is larger than the rasterizer can hold.
    TooLarge {
        width: u32,
        height: u32,
    },
    /// The SVG could not be read back (a bug: knitc writes it).
    Svg(String),
    Png(String),
}

impl std::fmt::Display for ExportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExportError::Io(error) => write!(f, "{error}"),
            ExportError::TooLarge { width, height } => write!(
                f,
                "a {width} × {height} pixel picture is too large to rasterize (at most {} pixels a side)",
                png::MAX_SIDE
            ),
            ExportError::Svg(message) => write!(f, "cannot read the SVG back: {message}"),
            ExportError::Png(message) => write!(f, "cannot encode the PNG: {message}"),
        }
    }
}

impl std::error::Error for ExportError {}

impl From<std::io::Error> for ExportError {
    fn from(error: std::io::Error) -> ExportError {
        ExportError::Io(error)
    }
}

/// Appends `value` with `decimals` digits after the point (trailing zeros dropped): a fast,
/// locale-free form for the large text files (SVG, OBJ).
fn push_decimal(out: &mut Vec<u8>, value: f64, decimals: u32) {
    const SCALES: [f64; 10] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];
    let decimals = decimals.min(9);
    let scale = SCALES[decimals as usize];
    let scaled = (value * scale).round();
    if !scaled.is_finite() || scaled.abs() >= 9e15 {
        out.extend_from_slice(format!("{value}").as_bytes());
        return;
    }
    let mut n = scaled as i64;
    if n < 0 {
        out.push(b'-');
        n = -n;
    }
    let unit = scale as i64;
    let whole = n / unit;
    let mut fraction = n % unit;
    push_integer(out, whole as u64);
    if fraction == 0 {
        return;
    }
    let mut digits = decimals;
    while fraction % 10 == 0 {
        fraction /= 10;
        digits -= 1;
    }
    out.push(b'.');
    let mut buffer = [b'0'; 20];
    for slot in buffer[..digits as usize].iter_mut().rev() {
        *slot = b'0' + (fraction % 10) as u8;
        fraction /= 10;
    }
    out.extend_from_slice(&buffer[..digits as usize]);
}

/// Appends the decimal digits of `value`.
fn push_integer(out: &mut Vec<u8>, mut value: u64) {
    let mut buffer = [0u8; 20];
    let mut at = buffer.len();
    loop {
        at -= 1;
        buffer[at] = b'0' + (value % 10) as u8;
        value /= 10;
        if value == 0 {
            break;
        }
    }
    out.extend_from_slice(&buffer[at..]);
}

#[cfg(test)]
mod tests {
    use super::push_decimal;

    #[test]
    fn decimals_are_short_and_exact() {
        let cases = [
            (0.0, "0"),
            (1.5, "1.5"),
            (-0.25, "-0.25"),
            (12.3456, "12.346"),
            (0.0004, "0"),
            (0.0005, "0.001"),
            (-3.05, "-3.05"),
            (1.01, "1.01"),
        ];
        for (value, text) in cases {
            let mut out = Vec::new();
            push_decimal(&mut out, value, 3);
            assert_eq!(String::from_utf8(out).unwrap(), text, "{value}");
        }
    }
}
