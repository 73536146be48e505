//! PNG pictures: the SVG of [`super::svg`] rendered by resvg (tiny-skia), encoded as 8-bit RGB
//! (the picture is opaque, so the alpha channel would only add a quarter to the file).

use resvg::{tiny_skia, usvg};

use super::ExportError;

/// Largest picture side the rasterizer is asked for.
pub(crate) const MAX_SIDE: u32 = 16384;

/// Renders SVG text into a pixmap of its own size.
pub fn rasterize(svg: &str) -> Result<tiny_skia::Pixmap, ExportError> {
    let tree = usvg::Tree::from_str(svg, &usvg::Options::default())
        .map_err(|e| ExportError::Svg(e.to_string()))?;
    let size = tree.size().to_int_size();
    let (width, height) = (size.width(), size.height());
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(ExportError::TooLarge { width, height });
    }
    let mut pixmap =
        tiny_skia::Pixmap::new(width, height).ok_or(ExportError::TooLarge { width, height })?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    Ok(pixmap)
}

/// Encodes an opaque pixmap as an RGB PNG.
pub fn encode(pixmap: &tiny_skia::Pixmap) -> Result<Vec<u8>, ExportError> {
    let rgb: Vec<u8> = pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue()]
        })
        .collect();
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, pixmap.width(), pixmap.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let error = |e: png::EncodingError| ExportError::Png(e.to_string());
    let mut writer = encoder.write_header().map_err(error)?;
    writer.write_image_data(&rgb).map_err(error)?;
    writer.finish().map_err(error)?;
    Ok(bytes)
}

/// Renders SVG text and encodes it as PNG.
pub fn png(svg: &str) -> Result<Vec<u8>, ExportError> {
    encode(&rasterize(svg)?)
}
