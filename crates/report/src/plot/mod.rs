//! Figures written as PNG and SVG with an embedded DejaVu Sans font, so they
//! look the same on every machine.
//!
//! A figure is any type implementing [`Figure`]; [`save_figure`] draws it on
//! both backends and writes `STEM.png` and `STEM.svg` atomically.
//!
//! Every figure keeps its drawing inside its plotting frame, labels numeric
//! axes with [`TickLabels`] (no ".0" on an axis of whole numbers) and
//! breaks a title too wide for one line over two.

mod font;
mod geometry;
mod heatmap;
mod layout;
mod line;
mod mesh;
mod ticks;
mod title;

pub use font::FONT_FAMILY;
pub use heatmap::{Heatmap, HighlightedCells};
pub use line::{LineChart, PointMarker, Series, VerticalMarker};
pub use mesh::DeformedMeshFigure;
pub use ticks::{TickLabels, number_label};
pub use title::{with_config_operating_point, with_operating_point};

use crate::error::Error;
use crate::output::OutputDir;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Default figure size in pixels (width, height).
pub const FIGURE_SIZE: (u32, u32) = (1000, 600);

/// Something that can draw itself on any plotters backend.
pub trait Figure {
    /// Draws the figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;

    /// Size in pixels; [`FIGURE_SIZE`] unless overridden.
    fn size(&self) -> (u32, u32) {
        FIGURE_SIZE
    }
}

/// Draws `figure` and writes `STEM.png` and `STEM.svg` into the run folder.
pub fn save_figure<F: Figure>(out: &OutputDir, stem: &str, figure: &F) -> Result<(), Error> {
    font::register();
    let size = figure.size();
    let figure_error = |message: String| Error::Figure {
        name: stem.to_string(),
        message,
    };
    let mut pixels = vec![0u8; (size.0 * size.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| figure_error(e.to_string()))?;
        figure.draw(&root).map_err(figure_error)?;
        root.present().map_err(|e| figure_error(e.to_string()))?;
    }
    let png = encode_png(&pixels, size).map_err(figure_error)?;
    out.write_bytes(&format!("{stem}.png"), &png)?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| figure_error(e.to_string()))?;
        figure.draw(&root).map_err(figure_error)?;
        root.present().map_err(|e| figure_error(e.to_string()))?;
    }
    out.write_bytes(&format!("{stem}.svg"), svg.as_bytes())?;
    Ok(())
}

fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>, String> {
    use image::ImageEncoder;
    let mut bytes = Vec::new();
    image::codecs::png::PngEncoder::new(&mut bytes)
        .write_image(rgb, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| e.to_string())?;
    Ok(bytes)
}

#[cfg(test)]
pub(crate) mod svg_check;
#[cfg(test)]
mod tests;
