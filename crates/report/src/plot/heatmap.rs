//! Heat maps of a row-major matrix over a uniform x axis with labelled rows
//! (row 0 at the top), a colour bar and an optional highlighted cell range —
//! the layout of Antoni's kurtogram plot (levels vs frequency).

use super::ticks::TickLabels;
use super::title::draw_title;
use super::{FONT_FAMILY, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A range of cells of one row drawn with a frame and a label.
#[derive(Debug, Clone)]
pub struct HighlightedCells {
    /// Row (0 = top).
    pub row: usize,
    /// First column.
    pub first_column: usize,
    /// One past the last column.
    pub end_column: usize,
    /// Text drawn above the frame.
    pub label: String,
}

/// A heat map: `values[row·columns + column]`, columns spread uniformly over
/// `x_range`, rows of equal height labelled by `row_labels`.
#[derive(Debug, Clone, Default)]
pub struct Heatmap {
    /// Title above the plot.
    pub title: String,
    /// x-axis label, with unit.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Colour-bar label.
    pub value_label: String,
    /// x extent of the columns.
    pub x_range: (f64, f64),
    /// One label per row.
    pub row_labels: Vec<String>,
    /// Number of columns.
    pub columns: usize,
    /// Row-major values, `row_labels.len() × columns`.
    pub values: Vec<f64>,
    /// Optional highlighted cells (e.g. the kurtogram optimum).
    pub highlight: Option<HighlightedCells>,
}

impl Heatmap {
    fn value_range(&self) -> (f64, f64) {
        let (lo, hi) = self
            .values
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
            (lo, lo + 1.0)
        } else {
            (lo, hi)
        }
    }

    /// Runs of equal consecutive values of `row`: (first column, end column, value).
    fn runs(&self, row: usize) -> Vec<(usize, usize, f64)> {
        let cells = &self.values[row * self.columns..(row + 1) * self.columns];
        let mut runs: Vec<(usize, usize, f64)> = Vec::new();
        for (column, &value) in cells.iter().enumerate() {
            match runs.last_mut() {
                Some(last) if last.2 == value => last.1 = column + 1,
                _ => runs.push((column, column + 1, value)),
            }
        }
        runs
    }
}

impl Figure for Heatmap {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let rows = self.row_labels.len();
        if rows == 0 || self.columns == 0 || self.values.len() != rows * self.columns {
            return Err(format!(
                "heat map needs {} × {} values, got {}",
                rows,
                self.columns,
                self.values.len()
            ));
        }
        let (width, _) = root.dim_in_pixel();
        let (map_area, bar_area) = root.split_horizontally(width * 7 / 8);
        let (v0, v1) = self.value_range();
        let colour = |v: f64| ViridisRGB.get_color_normalized(v, v0, v1);
        let (x0, x1) = self.x_range;
        let column_width = (x1 - x0) / self.columns as f64;
        // Row r (0 = top) is centred on y = rows − 1 − r, so the integer ticks
        // sit at row centres.
        let top = rows as f64 - 0.5;
        let centre = |row: usize| (rows - 1 - row) as f64;
        let map_body = draw_title(&map_area.margin(15, 15, 15, 15), &self.title, 22)?;
        let mut chart = ChartBuilder::on(&map_body)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, -0.5..top)
            .map_err(|e| e.to_string())?;
        let labels = self.row_labels.clone();
        let x_ticks = TickLabels::new((x0, x1), false);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_labels(x_ticks.count)
            .x_label_formatter(&|x: &f64| x_ticks.format(*x))
            .y_labels(rows + 1)
            .y_label_formatter(&move |y: &f64| {
                let nearest = y.round();
                if (y - nearest).abs() > 1e-6 || nearest < 0.0 || nearest >= rows as f64 {
                    return String::new();
                }
                labels
                    .get(rows - 1 - nearest as usize)
                    .cloned()
                    .unwrap_or_default()
            })
            .label_style((FONT_FAMILY, 14))
            .axis_desc_style((FONT_FAMILY, 17))
            .draw()
            .map_err(|e| e.to_string())?;
        for row in 0..rows {
            let y = centre(row);
            chart
                .draw_series(self.runs(row).into_iter().map(|(first, end, value)| {
                    Rectangle::new(
                        [
                            (x0 + first as f64 * column_width, y - 0.5),
                            (x0 + end as f64 * column_width, y + 0.5),
                        ],
                        colour(value).filled(),
                    )
                }))
                .map_err(|e| e.to_string())?;
        }
        if let Some(cells) = &self.highlight {
            let y = centre(cells.row);
            let left = x0 + cells.first_column as f64 * column_width;
            let right = x0 + cells.end_column as f64 * column_width;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(left, y - 0.5), (right, y + 0.5)],
                    RED.stroke_width(3),
                )))
                .map_err(|e| e.to_string())?;
            let anchor_x = if left > 0.5 * (x0 + x1) {
                x0 + 0.02 * (x1 - x0)
            } else {
                right + 0.01 * (x1 - x0)
            };
            chart
                .draw_series(std::iter::once(Text::new(
                    cells.label.clone(),
                    (anchor_x, y + 0.3),
                    (FONT_FAMILY, 15).into_font().color(&WHITE),
                )))
                .map_err(|e| e.to_string())?;
        }
        let steps = 64;
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(50)
            .margin_bottom(65)
            .margin_right(10)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, v0..v1)
            .map_err(|e| e.to_string())?;
        let value_ticks = TickLabels::new((v0, v1), false);
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.value_label)
            .y_labels(value_ticks.count)
            .y_label_formatter(&|v: &f64| value_ticks.format(*v))
            .label_style((FONT_FAMILY, 13))
            .axis_desc_style((FONT_FAMILY, 15))
            .draw()
            .map_err(|e| e.to_string())?;
        bar.draw_series((0..steps).map(|i| {
            let a = v0 + (v1 - v0) * i as f64 / steps as f64;
            let b = v0 + (v1 - v0) * (i + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b)).filled())
        }))
        .map_err(|e| e.to_string())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::OutputDir;
    use crate::plot::save_figure;

    #[test]
    fn heatmap_draws_its_cells_and_highlight() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("run");
        let out = OutputDir::create(&root).unwrap();
        let columns = 12;
        let values: Vec<f64> = (0..3 * columns).map(|i| (i % 7) as f64).collect();
        let map = Heatmap {
            title: "heat check".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "level".into(),
            value_label: "K".into(),
            x_range: (0.0, 50.0),
            row_labels: vec!["0".into(), "1".into(), "1.6".into()],
            columns,
            values,
            highlight: Some(HighlightedCells {
                row: 1,
                first_column: 6,
                end_column: 12,
                label: "max".into(),
            }),
        };
        save_figure(&out, "heat", &map).unwrap();
        let png = image::open(out.file("heat.png").unwrap())
            .unwrap()
            .to_rgb8();
        // The top of the viridis map (value 6) and the red frame both appear.
        assert!(png.pixels().any(|p| p.0 == [254, 232, 37]));
        assert!(png.pixels().filter(|p| p.0 == [255, 0, 0]).count() > 50);
        let svg = std::fs::read_to_string(out.file("heat.svg").unwrap()).unwrap();
        assert!(svg.contains("heat check") && svg.contains("1.6"));
        let bad = Heatmap { columns: 5, ..map };
        assert!(save_figure(&out, "bad", &bad).is_err());
    }
}
