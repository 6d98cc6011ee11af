//! Reading back what a figure drew, from its SVG: polylines, circles,
//! rectangles, texts and the plotting frame, in pixels.

use super::{Figure, save_figure};
use crate::output::OutputDir;

/// Draws `figure` into a fresh run folder; returns its SVG and PNG.
pub fn render<F: Figure>(figure: &F) -> (String, image::RgbImage) {
    let dir = tempfile::tempdir().unwrap();
    let out = OutputDir::create(dir.path().join("run")).unwrap();
    save_figure(&out, "figure", figure).unwrap();
    let svg = std::fs::read_to_string(out.file("figure.svg").unwrap()).unwrap();
    let png = image::open(out.file("figure.png").unwrap())
        .unwrap()
        .to_rgb8();
    (svg, png)
}

/// The value of attribute `name` in the element `tag`.
pub fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let end = start + tag[start..].find('"')?;
    Some(&tag[start..end])
}

fn number(tag: &str, name: &str) -> f64 {
    attribute(tag, name).map_or(f64::NAN, |v| v.parse().unwrap_or(f64::NAN))
}

/// The opening tags of every `<name …>` element, in document order.
pub fn elements<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(at, _)| &svg[at..at + svg[at..].find('>').map_or(0, |e| e + 1)])
        .collect()
}

/// A drawn polyline.
#[derive(Debug, Clone)]
pub struct Polyline {
    /// Stroke colour, `#RRGGBB`.
    pub stroke: String,
    /// Stroke width, pixels.
    pub width: f64,
    /// Vertices, pixels.
    pub points: Vec<(f64, f64)>,
}

/// Every polyline, in document order.
pub fn polylines(svg: &str) -> Vec<Polyline> {
    elements(svg, "polyline")
        .into_iter()
        .map(|tag| Polyline {
            stroke: attribute(tag, "stroke").unwrap_or_default().to_string(),
            width: number(tag, "stroke-width"),
            points: attribute(tag, "points")
                .unwrap_or_default()
                .split_whitespace()
                .filter_map(|p| {
                    let (x, y) = p.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect(),
        })
        .collect()
}

/// The polylines stroked in `colour` (`#RRGGBB`).
pub fn polylines_in(svg: &str, colour: &str) -> Vec<Polyline> {
    polylines(svg)
        .into_iter()
        .filter(|p| p.stroke == colour)
        .collect()
}

/// A box in pixels: (left, top, right, bottom).
pub type Box = (f64, f64, f64, f64);

/// Whether two boxes share interior points.
pub fn overlap(a: Box, b: Box) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Whether `p` lies in `b` (edges included, with a tolerance of `slack`).
pub fn inside(p: (f64, f64), b: Box, slack: f64) -> bool {
    p.0 >= b.0 - slack && p.0 <= b.2 + slack && p.1 >= b.1 - slack && p.1 <= b.3 + slack
}

/// Every `<rect>`: its box and `fill` attribute.
pub fn rects(svg: &str) -> Vec<(Box, String)> {
    elements(svg, "rect")
        .into_iter()
        .map(|tag| {
            let (x, y) = (number(tag, "x"), number(tag, "y"));
            let b = (x, y, x + number(tag, "width"), y + number(tag, "height"));
            (b, attribute(tag, "fill").unwrap_or_default().to_string())
        })
        .collect()
}

/// Every `<circle>`: centre, radius and fill.
pub fn circles(svg: &str) -> Vec<((f64, f64), f64, String)> {
    elements(svg, "circle")
        .into_iter()
        .map(|tag| {
            (
                (number(tag, "cx"), number(tag, "cy")),
                number(tag, "r"),
                attribute(tag, "fill").unwrap_or_default().to_string(),
            )
        })
        .collect()
}

/// A drawn text.
#[derive(Debug, Clone)]
pub struct Text {
    /// Its characters.
    pub content: String,
    /// Fill colour.
    pub fill: String,
    /// Font size, pixels.
    pub size: f64,
    /// Estimated box: 0.6 × font size per character wide, one font size
    /// high, from its anchor as the SVG places it.
    pub bounds: Box,
}

/// Every `<text>`, with its box estimated from font size × characters.
pub fn texts(svg: &str) -> Vec<Text> {
    svg.match_indices("<text ")
        .map(|(at, _)| {
            let tag_end = at + svg[at..].find('>').unwrap_or(0);
            let tag = &svg[at..=tag_end];
            let close = tag_end + svg[tag_end..].find("</text>").unwrap_or(1);
            let content = svg[tag_end + 1..close].trim().to_string();
            let size = number(tag, "font-size");
            let width = 0.6 * size * content.chars().count() as f64;
            let (x, y) = (number(tag, "x"), number(tag, "y"));
            let left = match attribute(tag, "text-anchor") {
                Some("middle") => x - 0.5 * width,
                Some("end") => x - width,
                _ => x,
            };
            // plotters writes dy="0.76em" for text hanging from its top and
            // none for text standing on its baseline.
            let top = if attribute(tag, "dy").is_some() {
                y
            } else {
                y - size
            };
            Text {
                fill: attribute(tag, "fill").unwrap_or_default().to_string(),
                content,
                size,
                bounds: (left, top, left + width, top + size),
            }
        })
        .collect()
}

/// The plotting frame, from the light grid lines that span it.
pub fn frame(svg: &str) -> Box {
    let lines: Vec<Box> = elements(svg, "line")
        .into_iter()
        .filter(|tag| attribute(tag, "stroke") == Some("#EBEBEB"))
        .map(|tag| {
            (
                number(tag, "x1"),
                number(tag, "y1"),
                number(tag, "x2"),
                number(tag, "y2"),
            )
        })
        .collect();
    assert!(!lines.is_empty(), "no grid lines to find the frame by");
    lines.iter().fold(
        (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ),
        |f, l| {
            (
                f.0.min(l.0.min(l.2)),
                f.1.min(l.1.min(l.3)),
                f.2.max(l.0.max(l.2)),
                f.3.max(l.1.max(l.3)),
            )
        },
    )
}

/// Number of the PNG's pixels of colour `rgb` outside `frame` grown by
/// `slack` pixels.
pub fn pixels_outside(png: &image::RgbImage, frame: Box, slack: f64, rgb: [u8; 3]) -> usize {
    png.enumerate_pixels()
        .filter(|(x, y, p)| p.0 == rgb && !inside((f64::from(*x), f64::from(*y)), frame, slack))
        .count()
}
