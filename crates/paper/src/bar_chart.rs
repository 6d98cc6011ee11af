//! Bar charts of a few labelled values (the paper's Figs. 26 and 27: one
//! index for the normal, shallow-crack and deep-crack states), drawn through
//! the crate's [`Figure`] trait so they get the embedded font and PNG + SVG.

use epicyclic_report::plot::{FONT_FAMILY, Figure, TickLabels};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One bar per labelled value, with the value printed above it.
#[derive(Debug, Clone, Default)]
pub struct BarChart {
    /// Title above the plot.
    pub title: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// (label, value) of each bar, left to right.
    pub bars: Vec<(String, f64)>,
    /// Decimal places of the printed values.
    pub decimals: usize,
}

const BAR_COLOURS: [RGBColor; 3] = [
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(214, 39, 40),
];

impl BarChart {
    /// y range from 0 (or the lowest negative value) to 15 % above the highest bar.
    fn y_range(&self) -> (f64, f64) {
        let finite = self.bars.iter().map(|b| b.1).filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let span = (hi - lo).max(f64::MIN_POSITIVE.sqrt());
        (
            if lo < 0.0 { lo - 0.15 * span } else { 0.0 },
            hi + 0.15 * span,
        )
    }
}

impl Figure for BarChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let count = self.bars.len();
        if count == 0 {
            return Err("a bar chart needs at least one bar".to_string());
        }
        let (y0, y1) = self.y_range();
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FONT_FAMILY, 24))
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(-0.5..(count as f64 - 0.5), y0..y1)
            .map_err(|e| e.to_string())?;
        let labels: Vec<String> = self.bars.iter().map(|b| b.0.clone()).collect();
        let y_ticks = TickLabels::new((y0, y1), false);
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(count.max(2))
            .x_label_formatter(&|x: &f64| {
                let nearest = x.round();
                if (x - nearest).abs() > 1e-6 || nearest < 0.0 {
                    return String::new();
                }
                labels.get(nearest as usize).cloned().unwrap_or_default()
            })
            .y_desc(&self.y_label)
            .y_labels(y_ticks.count)
            .y_label_formatter(&|y: &f64| y_ticks.format(*y))
            .label_style((FONT_FAMILY, 16))
            .axis_desc_style((FONT_FAMILY, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        for (index, (_, value)) in self.bars.iter().enumerate() {
            if !value.is_finite() {
                continue;
            }
            let x = index as f64;
            let colour = BAR_COLOURS[index % BAR_COLOURS.len()];
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.3, 0.0), (x + 0.3, *value)],
                    colour.filled(),
                )))
                .map_err(|e| e.to_string())?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{value:.*}", self.decimals),
                    (x - 0.12, value.max(0.0) + 0.04 * (y1 - y0)),
                    (FONT_FAMILY, 17).into_font(),
                )))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}
