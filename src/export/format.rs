//! The formats knitc writes and the one write path that `knitc render`, `knitc export` and the
//! editor share, so a file is the same bytes whichever of them wrote it.

use std::io::Write;
use std::path::Path;

use super::{ExportError, Panel, SvgOptions, json, mesh, png, svg};

/// A picture (SVG, PNG) or a file of the geometry (OBJ tube meshes, binary PLY, JSON).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Svg,
    Png,
    Obj,
    Ply,
    Json,
}

impl Format {
    /// The format a file name's extension (in any case) names.
    pub fn from_path(path: impl AsRef<Path>) -> Option<Format> {
        let extension = path.as_ref().extension()?.to_str()?.to_ascii_lowercase();
        Some(match extension.as_str() {
            "svg" => Format::Svg,
            "png" => Format::Png,
            "obj" => Format::Obj,
            "ply" => Format::Ply,
            "json" => Format::Json,
            _ => return None,
        })
    }

    /// Pictures show the front (or back) face; files hold the geometry of both beds.
    pub fn is_picture(self) -> bool {
        matches!(self, Format::Svg | Format::Png)
    }

    /// An OBJ names a second file, its materials (one colour per yarn).
    pub fn has_library(self) -> bool {
        self == Format::Obj
    }

    /// The format's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Svg => "SVG",
            Format::Png => "PNG",
            Format::Obj => "OBJ",
            Format::Ply => "PLY",
            Format::Json => "JSON",
        }
    }
}

/// What [`write`] needs besides the geometry.
#[derive(Clone, Debug, Default)]
pub struct WriteOptions<'a> {
    /// The picture's size and face.
    pub svg: SvgOptions,
    /// The JSON's `state` field ("relaxed" or "undeformed").
    pub state: &'a str,
    /// The materials file an OBJ names (`mtllib`), written to `write`'s `library`.
    pub library_name: Option<&'a str>,
}

/// Writes `panels` as `format` to `out`: a picture shows them side by side, a file holds the
/// first. An OBJ's materials go to `library` when there is one.
pub fn write(
    format: Format,
    panels: &[Panel],
    options: &WriteOptions,
    out: &mut dyn Write,
    library: Option<&mut dyn Write>,
) -> Result<(), ExportError> {
    let Some(first) = panels.first() else {
        return Ok(());
    };
    match format {
        Format::Svg => out.write_all(svg::svg(panels, &options.svg).as_bytes())?,
        Format::Png => out.write_all(&png::png(&svg::svg(panels, &options.svg))?)?,
        Format::Obj => {
            if let Some(library) = library {
                mesh::write_mtl(first, library)?;
            }
            mesh::write_obj(first, options.library_name, out)?;
        }
        Format::Ply => mesh::write_ply(first, out)?,
        Format::Json => json::write_json(first, options.state, out)?,
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extension_names_the_format_in_any_case() {
        assert_eq!(Format::from_path("a/b.OBJ"), Some(Format::Obj));
        assert_eq!(Format::from_path("b.png"), Some(Format::Png));
        assert_eq!(Format::from_path("b.Json"), Some(Format::Json));
        assert_eq!(Format::from_path("b"), None);
        assert_eq!(Format::from_path("b.stl"), None);
        assert!(Format::Svg.is_picture() && !Format::Ply.is_picture());
    }
}
