//! Line charts: several (x, y) series with a legend, optional vertical
//! markers (e.g. fault frequencies), labelled points and an optional
//! reference curve drawn on top.
//!
//! Everything is laid out in pixels before it is drawn: the curves are
//! clipped to the plotting frame, the marker labels are stacked so that
//! none overlaps another, and the legend goes where it covers no data (in a
//! band above the plot when every spot inside is taken).

use super::geometry::{BackendCoord, PixelMap, PixelRect, clipped_runs, split_at_sharp_turns};
use super::layout::{Obstacles, place_legend, stack_labels};
use super::ticks::TickLabels;
use super::title::draw_title;
use super::{FONT_FAMILY, Figure};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// One curve of a [`LineChart`].
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates (same length as `x`).
    pub y: Vec<f64>,
}

/// A labelled vertical line across the plot.
#[derive(Debug, Clone)]
pub struct VerticalMarker {
    /// Position on the x axis.
    pub x: f64,
    /// Text drawn next to the line.
    pub label: String,
}

/// A labelled data point, drawn as a filled circle over the curves and
/// listed in the legend.
#[derive(Debug, Clone)]
pub struct PointMarker {
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
    /// Legend text.
    pub label: String,
}

/// A line chart of one or more series.
#[derive(Debug, Clone, Default)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// The curves, drawn in order with a fixed palette.
    pub series: Vec<Series>,
    /// Vertical marker lines.
    pub markers: Vec<VerticalMarker>,
    /// Labelled points drawn over the curves.
    pub points: Vec<PointMarker>,
    /// Index into `series` of the reference curve (e.g. the healthy one
    /// among cracked ones): drawn last, on top, as a thin black line, with
    /// the other curves wider beneath it, so that a curve lying on it
    /// cannot hide it. Ignored when it is the only curve (or not one).
    pub reference_series: Option<usize>,
    /// Explicit x range; the data range when `None`.
    pub x_range: Option<(f64, f64)>,
    /// Explicit y range; the data range (padded 5 %) when `None`.
    pub y_range: Option<(f64, f64)>,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

const REFERENCE_COLOUR: RGBColor = RGBColor(0, 0, 0);
const MARKER_COLOUR: RGBColor = RGBColor(120, 120, 120);
const POINT_RADIUS: i32 = 6;
const LEGEND_FONT: u32 = 15;
const MARKER_FONT: u32 = 14;
/// Inner padding of the legend box, pixels.
const LEGEND_PAD: f64 = 8.0;
/// Length of a legend line sample, pixels.
const SWATCH: f64 = 24.0;

/// How a legend entry shows its curve or point.
#[derive(Debug, Clone, Copy)]
enum Swatch {
    Line(RGBColor, u32),
    Dot(RGBColor),
}

/// A legend entry with the measured size of its text.
struct Entry {
    label: String,
    swatch: Swatch,
    text: (f64, f64),
}

/// Where everything of the chart lies in pixels.
struct Scene {
    frame: PixelRect,
    /// Per series, its parts inside the frame.
    runs: Vec<Vec<Vec<BackendCoord>>>,
    /// Per point marker, its pixel when inside the frame.
    points: Vec<Option<BackendCoord>>,
    /// Per vertical marker inside the frame: its pixel x, label and label box.
    markers: Vec<(f64, String, Option<PixelRect>)>,
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

impl LineChart {
    fn data_ranges(&self) -> ((f64, f64), (f64, f64)) {
        let finite = |v: &f64| v.is_finite();
        let bounds = |values: &mut dyn Iterator<Item = f64>| {
            values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
        };
        let (x_lo, x_hi) = bounds(&mut self.x_values().filter(finite));
        let (y_lo, y_hi) = bounds(&mut self.y_values().filter(finite));
        let widen = |lo: f64, hi: f64, pad: f64| {
            if !lo.is_finite() {
                (0.0, 1.0)
            } else if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
                (
                    lo - 0.5 * lo.abs().max(1e-12),
                    hi + 0.5 * hi.abs().max(1e-12),
                )
            } else {
                let margin = pad * (hi - lo);
                (lo - margin, hi + margin)
            }
        };
        (
            self.x_range.unwrap_or_else(|| widen(x_lo, x_hi, 0.0)),
            self.y_range.unwrap_or_else(|| widen(y_lo, y_hi, 0.05)),
        )
    }

    fn x_values(&self) -> impl Iterator<Item = f64> + '_ {
        let series = self.series.iter().flat_map(|s| s.x.iter().copied());
        series.chain(self.points.iter().map(|p| p.x))
    }

    fn y_values(&self) -> impl Iterator<Item = f64> + '_ {
        let series = self.series.iter().flat_map(|s| s.y.iter().copied());
        series.chain(self.points.iter().map(|p| p.y))
    }

    /// The reference curve, when there are others to draw beneath it.
    fn reference(&self) -> Option<usize> {
        self.reference_series
            .filter(|&r| r < self.series.len() && self.series.len() > 1)
    }

    /// Colour and stroke width of series `index`.
    fn series_style(&self, index: usize) -> (RGBColor, u32) {
        match self.reference() {
            Some(reference) if reference == index => (REFERENCE_COLOUR, 1),
            Some(_) => (PALETTE[index % PALETTE.len()], 3),
            None => (PALETTE[index % PALETTE.len()], 2),
        }
    }

    fn point_colour(&self, index: usize) -> RGBColor {
        PALETTE[(self.series.len() + index) % PALETTE.len()]
    }

    /// Series indices in drawing order: the reference last.
    fn drawing_order(&self) -> Vec<usize> {
        let reference = self.reference();
        let mut order: Vec<usize> = (0..self.series.len())
            .filter(|&i| Some(i) != reference)
            .collect();
        order.extend(reference);
        order
    }

    fn legend_entries<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<Vec<Entry>, String> {
        let curves = self.series.iter().enumerate().map(|(i, s)| {
            let (colour, width) = self.series_style(i);
            (s.label.clone(), Swatch::Line(colour, width))
        });
        let points = self
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| (p.label.clone(), Swatch::Dot(self.point_colour(i))));
        curves
            .chain(points)
            .filter(|(label, _)| !label.is_empty())
            .map(|(label, swatch)| {
                let text = text_size(area, &label, LEGEND_FONT)?;
                Ok(Entry {
                    label,
                    swatch,
                    text,
                })
            })
            .collect()
    }

    /// The pixels of everything on `chart`, whose data window is `ranges`.
    fn scene<DB: DrawingBackend>(
        &self,
        chart: &Chart<DB>,
        ranges: ((f64, f64), (f64, f64)),
        label_sizes: &[(f64, f64)],
    ) -> Scene {
        let ((x0, x1), (y0, y1)) = ranges;
        let map = PixelMap::new(
            (x0, y0),
            (x1, y1),
            chart.backend_coord(&(x0, y0)),
            chart.backend_coord(&(x1, y1)),
        );
        let frame = map.frame();
        let runs = self
            .series
            .iter()
            .map(|s| {
                let points = s.x.iter().zip(&s.y).map(|(&x, &y)| map.pixel_of((x, y)));
                clipped_runs(points, &frame)
            })
            .collect();
        let points = self
            .points
            .iter()
            .map(|p| {
                let (px, py) = map.pixel_of((p.x, p.y));
                let inside =
                    px >= frame.left && px <= frame.right && py >= frame.top && py <= frame.bottom;
                inside.then(|| (px.round() as i32, py.round() as i32))
            })
            .collect();
        let inside: Vec<(f64, &VerticalMarker, (f64, f64))> = self
            .markers
            .iter()
            .zip(label_sizes)
            .map(|(m, &size)| (map.pixel_of((m.x, y0)).0, m, size))
            .filter(|(px, _, _)| px.is_finite() && *px >= frame.left && *px <= frame.right)
            .collect();
        let anchors: Vec<f64> = inside.iter().map(|m| m.0).collect();
        let sizes: Vec<(f64, f64)> = inside.iter().map(|m| m.2).collect();
        let boxes = stack_labels(&anchors, &sizes, &frame);
        let markers = inside
            .iter()
            .zip(boxes)
            .map(|((px, m, _), rect)| (*px, m.label.clone(), rect))
            .collect();
        Scene {
            frame,
            runs,
            points,
            markers,
        }
    }

    fn obstacles(&self, scene: &Scene) -> Obstacles {
        let lines = scene
            .runs
            .iter()
            .enumerate()
            .flat_map(|(i, runs)| {
                let half = 0.5 * f64::from(self.series_style(i).1);
                runs.iter().map(move |run| (run.clone(), half))
            })
            .collect();
        let r = f64::from(POINT_RADIUS) + 1.0;
        let marks = scene
            .points
            .iter()
            .flatten()
            .map(|&(x, y)| PixelRect::at(f64::from(x) - r, f64::from(y) - r, 2.0 * r, 2.0 * r))
            .collect();
        let soft = scene
            .markers
            .iter()
            .flat_map(|(px, _, label)| {
                let line = PixelRect {
                    left: px - 1.0,
                    top: scene.frame.top,
                    right: px + 1.0,
                    bottom: scene.frame.bottom,
                };
                std::iter::once(line).chain(*label)
            })
            .collect();
        Obstacles { lines, marks, soft }
    }
}

fn text_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: u32,
) -> Result<(f64, f64), String> {
    area.estimate_text_size(text, &TextStyle::from((FONT_FAMILY, size).into_font()))
        .map(|(w, h)| (f64::from(w), f64::from(h)))
        .map_err(|e| e.to_string())
}

fn build_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    ranges: ((f64, f64), (f64, f64)),
) -> Result<Chart<'a, DB>, String> {
    let ((x0, x1), (y0, y1)) = ranges;
    ChartBuilder::on(area)
        .x_label_area_size(50)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())
}

/// Height of one legend entry, pixels.
fn entry_height(entries: &[Entry]) -> f64 {
    entries.iter().map(|e| e.text.1).fold(12.0, f64::max) + 6.0
}

/// Size of the boxed legend listing `entries` one below the other.
fn column_size(entries: &[Entry]) -> (f64, f64) {
    let text = entries.iter().map(|e| e.text.0).fold(0.0, f64::max);
    (
        2.0 * LEGEND_PAD + SWATCH + LEGEND_PAD + text,
        LEGEND_PAD + entries.len() as f64 * entry_height(entries),
    )
}

/// Top-left corners of `entries` laid out in rows across `width`, each
/// relative to the first, and the size of the box around them.
fn row_layout(entries: &[Entry], width: f64) -> (Vec<(f64, f64)>, (f64, f64)) {
    let height = entry_height(entries);
    let mut corners = Vec::new();
    let (mut x, mut y, mut widest) = (0.0f64, 0.0f64, 0.0f64);
    for entry in entries {
        let w = SWATCH + LEGEND_PAD + entry.text.0;
        if x > 0.0 && x + w > width - 2.0 * LEGEND_PAD {
            x = 0.0;
            y += height;
        }
        corners.push((x, y));
        widest = widest.max(x + w);
        x += w + 2.0 * LEGEND_PAD;
    }
    (
        corners,
        (widest + 2.0 * LEGEND_PAD, y + height + LEGEND_PAD),
    )
}

fn draw_entry<DB: DrawingBackend>(
    screen: &DrawingArea<DB, Shift>,
    entry: &Entry,
    corner: (f64, f64),
    height: f64,
) -> Result<(), String> {
    let (x, y) = corner;
    let middle = (y + 0.5 * height).round() as i32;
    match entry.swatch {
        Swatch::Line(colour, width) => screen.draw(&PathElement::new(
            [
                (x.round() as i32, middle),
                ((x + SWATCH).round() as i32, middle),
            ],
            colour.stroke_width(width),
        )),
        Swatch::Dot(colour) => {
            let centre = ((x + 0.5 * SWATCH).round() as i32, middle);
            screen
                .draw(&Circle::new(centre, POINT_RADIUS - 1, colour.filled()))
                .and_then(|()| screen.draw(&Circle::new(centre, POINT_RADIUS - 1, BLACK)))
        }
    }
    .map_err(|e| e.to_string())?;
    let text_top = y + 0.5 * (height - entry.text.1);
    screen
        .draw(&Text::new(
            entry.label.clone(),
            (
                (x + SWATCH + LEGEND_PAD).round() as i32,
                text_top.round() as i32,
            ),
            (FONT_FAMILY, LEGEND_FONT).into_font(),
        ))
        .map_err(|e| e.to_string())
}

fn draw_legend_box<DB: DrawingBackend>(
    screen: &DrawingArea<DB, Shift>,
    rect: &PixelRect,
) -> Result<(), String> {
    let corners = [
        (rect.left.round() as i32, rect.top.round() as i32),
        (rect.right.round() as i32, rect.bottom.round() as i32),
    ];
    screen
        .draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))
        .and_then(|()| screen.draw(&Rectangle::new(corners, BLACK)))
        .map_err(|e| e.to_string())
}

impl Figure for LineChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let ranges = self.data_ranges();
        let ((x0, x1), (y0, y1)) = ranges;
        let screen = root.use_screen_coord();
        let body = draw_title(&root.margin(15, 15, 15, 15), &self.title, 24)?;
        let entries = self.legend_entries(root)?;
        let label_sizes = self
            .markers
            .iter()
            .map(|m| text_size(root, &m.label, MARKER_FONT))
            .collect::<Result<Vec<_>, _>>()?;
        // declared before the first chart, which the drawn chart may be
        let split;
        let first = build_chart(&body, ranges)?;
        let first_scene = self.scene(&first, ranges, &label_sizes);
        let inside = if entries.is_empty() {
            None
        } else {
            place_legend(
                column_size(&entries),
                &first_scene.frame,
                &self.obstacles(&first_scene),
            )
        };
        // With no room inside, the legend takes a band above the plot, and
        // the chart is laid out again on what is left; otherwise the first
        // layout is the one drawn.
        let band_layout = (inside.is_none() && !entries.is_empty())
            .then(|| row_layout(&entries, f64::from(body.dim_in_pixel().0)));
        split = band_layout
            .as_ref()
            .map(|(_, size)| body.split_vertically(size.1.ceil() as i32 + 10));
        let (mut chart, scene) = match &split {
            Some((_, plot)) => {
                let chart = build_chart(plot, ranges)?;
                let scene = self.scene(&chart, ranges, &label_sizes);
                (chart, scene)
            }
            None => (first, first_scene),
        };
        let x_ticks = TickLabels::for_values((x0, x1), self.x_values());
        let y_ticks = TickLabels::for_values((y0, y1), self.y_values());
        let x_format = |v: &f64| x_ticks.format(*v);
        let y_format = |v: &f64| y_ticks.format(*v);
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_labels(x_ticks.count)
            .y_labels(y_ticks.count)
            .x_label_formatter(&x_format)
            .y_label_formatter(&y_format)
            .label_style((FONT_FAMILY, 15))
            .axis_desc_style((FONT_FAMILY, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        let frame = scene.frame;
        for (px, _, _) in &scene.markers {
            let x = px.round() as i32;
            screen
                .draw(&PathElement::new(
                    [(x, frame.top as i32), (x, frame.bottom as i32)],
                    MARKER_COLOUR.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?;
        }
        for index in self.drawing_order() {
            let (colour, width) = self.series_style(index);
            for run in &scene.runs[index] {
                let pieces = if width > 1 {
                    split_at_sharp_turns(run)
                } else {
                    vec![run.clone()]
                };
                for piece in pieces {
                    screen
                        .draw(&PathElement::new(piece, colour.stroke_width(width)))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
        for (label, rect) in scene
            .markers
            .iter()
            .filter_map(|(_, label, rect)| rect.map(|r| (label, r)))
        {
            let corner = (rect.left.round() as i32, rect.top.round() as i32);
            screen
                .draw(&Rectangle::new(
                    [
                        corner,
                        (rect.right.round() as i32, rect.bottom.round() as i32),
                    ],
                    WHITE.mix(0.75).filled(),
                ))
                .and_then(|()| {
                    screen.draw(&Text::new(
                        label.clone(),
                        corner,
                        (FONT_FAMILY, MARKER_FONT).into_font().color(&MARKER_COLOUR),
                    ))
                })
                .map_err(|e| e.to_string())?;
        }
        for (index, centre) in scene.points.iter().enumerate() {
            if let Some(centre) = *centre {
                screen
                    .draw(&Circle::new(
                        centre,
                        POINT_RADIUS,
                        self.point_colour(index).filled(),
                    ))
                    .and_then(|()| {
                        screen.draw(&Circle::new(centre, POINT_RADIUS, BLACK.stroke_width(1)))
                    })
                    .map_err(|e| e.to_string())?;
            }
        }
        let height = entry_height(&entries);
        match (inside, split.as_ref().zip(band_layout.as_ref())) {
            (Some(rect), _) => {
                // The legend spot was chosen on the frame drawn.
                draw_legend_box(&screen, &rect)?;
                for (k, entry) in entries.iter().enumerate() {
                    let corner = (
                        rect.left + LEGEND_PAD,
                        rect.top + 0.5 * LEGEND_PAD + k as f64 * height,
                    );
                    draw_entry(&screen, entry, corner, height)?;
                }
            }
            (None, Some(((band, _), (corners, band_size)))) => {
                let (base_x, base_y) = band.get_base_pixel();
                let (width, _) = band.dim_in_pixel();
                let left = f64::from(base_x) + 0.5 * (f64::from(width) - band_size.0);
                let rect = PixelRect::at(left, f64::from(base_y), band_size.0, band_size.1);
                draw_legend_box(&screen, &rect)?;
                for (entry, (dx, dy)) in entries.iter().zip(corners) {
                    let corner = (
                        rect.left + LEGEND_PAD + dx,
                        rect.top + 0.5 * LEGEND_PAD + dy,
                    );
                    draw_entry(&screen, entry, corner, height)?;
                }
            }
            (None, None) => {}
        }
        Ok(())
    }
}
