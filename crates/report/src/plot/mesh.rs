//! Deformed finite element mesh: element edges before (grey) and after
//! (blue) deformation, the displacement magnified, in an equal-aspect window —
//! the style of the seed paper's Figs. 15 and 20.

use super::geometry::{PixelMap, clipped_runs};
use super::ticks::TickLabels;
use super::title::draw_title;
use super::{FONT_FAMILY, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Polylines of element edges, undeformed and deformed, in metres.
#[derive(Debug, Clone, Default)]
pub struct DeformedMeshFigure {
    /// Title above the plot.
    pub title: String,
    /// Undeformed edges.
    pub undeformed: Vec<Vec<(f64, f64)>>,
    /// Deformed (magnified) edges.
    pub deformed: Vec<Vec<(f64, f64)>>,
    /// Window (x0, x1, y0, y1) in metres; square pixels are kept by the caller's choice.
    pub window: (f64, f64, f64, f64),
}

impl Figure for DeformedMeshFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (x0, x1, y0, y1) = self.window;
        let to_mm = |p: &(f64, f64)| (p.0 * 1e3, p.1 * 1e3);
        let body = draw_title(&root.margin(15, 15, 15, 15), &self.title, 22)?;
        let mut chart = ChartBuilder::on(&body)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0 * 1e3..x1 * 1e3, y0 * 1e3..y1 * 1e3)
            .map_err(|e| e.to_string())?;
        let x_ticks = TickLabels::new((x0 * 1e3, x1 * 1e3), false);
        let y_ticks = TickLabels::new((y0 * 1e3, y1 * 1e3), false);
        chart
            .configure_mesh()
            .x_desc("x (mm)")
            .y_desc("y (mm)")
            .x_labels(x_ticks.count)
            .y_labels(y_ticks.count)
            .x_label_formatter(&|x: &f64| x_ticks.format(*x))
            .y_label_formatter(&|y: &f64| y_ticks.format(*y))
            .label_style((FONT_FAMILY, 14))
            .axis_desc_style((FONT_FAMILY, 16))
            .disable_mesh()
            .draw()
            .map_err(|e| e.to_string())?;
        let (low, high) = ((x0 * 1e3, y0 * 1e3), (x1 * 1e3, y1 * 1e3));
        let map = PixelMap::new(
            low,
            high,
            chart.backend_coord(&low),
            chart.backend_coord(&high),
        );
        let frame = map.frame();
        let screen = root.use_screen_coord();
        let grey = RGBColor(190, 190, 190);
        let blue = RGBColor(31, 119, 180);
        for (lines, colour) in [(&self.undeformed, grey), (&self.deformed, blue)] {
            for line in lines {
                let pixels = line.iter().map(|p| map.pixel_of(to_mm(p)));
                for run in clipped_runs(pixels, &frame) {
                    screen
                        .draw(&PathElement::new(run, colour.stroke_width(1)))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
        Ok(())
    }

    fn size(&self) -> (u32, u32) {
        let (x0, x1, y0, y1) = self.window;
        let aspect = ((y1 - y0) / (x1 - x0)).clamp(0.3, 3.0);
        (900, (900.0 * aspect) as u32 + 40)
    }
}
