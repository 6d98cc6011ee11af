use super::svg_check::{
    self, Box, Polyline, circles, frame, inside, overlap, pixels_outside, polylines, polylines_in,
    rects, render, texts,
};
use super::*;

const BLUE: &str = "#1F77B4";
const RED: &str = "#D62728";

/// Points every pixel along the polyline's segments.
fn traced(line: &Polyline) -> Vec<(f64, f64)> {
    let mut out = line.points.clone();
    for w in line.points.windows(2) {
        let steps = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1).ceil() as usize;
        out.extend((1..steps).map(|k| {
            let t = k as f64 / steps as f64;
            (
                w[0].0 + t * (w[1].0 - w[0].0),
                w[0].1 + t * (w[1].1 - w[0].1),
            )
        }));
    }
    out
}

/// The legend box: the translucent white rectangle holding `label`.
fn legend_box(svg: &str, label: &str) -> Box {
    let text = texts(svg)
        .into_iter()
        .find(|t| t.content == label)
        .unwrap_or_else(|| panic!("no legend text {label:?}"));
    let anchor = (text.bounds.0 + 1.0, text.bounds.1 + 1.0);
    rects(svg)
        .into_iter()
        .filter(|(b, fill)| fill == "#FFFFFF" && inside(anchor, *b, 0.0) && b.2 - b.0 < 900.0)
        .map(|(b, _)| b)
        .next()
        .unwrap_or_else(|| panic!("no legend box around {label:?}"))
}

#[test]
fn line_chart_writes_a_decodable_png_and_an_svg_with_its_text() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().join("run");
    let out = OutputDir::create(&root).unwrap();
    let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.01).collect();
    let chart = LineChart {
        title: "sine check".into(),
        x_label: "time (s)".into(),
        y_label: "value".into(),
        series: vec![Series {
            label: "sin".into(),
            y: x.iter().map(|t| (6.0 * t).sin()).collect(),
            x,
        }],
        markers: vec![VerticalMarker {
            x: 1.0,
            label: "marker".into(),
        }],
        ..LineChart::default()
    };
    save_figure(&out, "check", &chart).unwrap();
    out.finish(&serde_json::json!({})).unwrap();
    let png = image::open(root.join("check.png")).unwrap();
    assert_eq!((png.width(), png.height()), FIGURE_SIZE);
    let rgb = png.to_rgb8();
    let coloured = rgb.pixels().filter(|p| p.0 == [31, 119, 180]).count();
    assert!(coloured > 100, "the series colour should appear in the PNG");
    let svg = std::fs::read_to_string(root.join("check.svg")).unwrap();
    assert!(svg.contains("sine check") && svg.contains("time (s)"));
}

#[test]
fn a_point_marker_is_a_filled_circle_in_the_plot_and_in_the_legend() {
    let depth = vec![0.0, 1.0, 2.0, 3.0];
    let chart = LineChart {
        title: "index vs depth".into(),
        series: vec![Series {
            label: "calibration mean".into(),
            x: depth.clone(),
            y: depth.iter().map(|d| 0.1 + 0.05 * d).collect(),
        }],
        points: vec![PointMarker {
            x: 1.4,
            y: 0.2,
            label: "this signal (0.2000)".into(),
        }],
        ..LineChart::default()
    };
    let (svg, _) = render(&chart);
    let f = frame(&svg);
    let filled: Vec<_> = circles(&svg)
        .into_iter()
        .filter(|(_, r, fill)| *r >= 4.0 && fill != "none")
        .collect();
    assert!(
        filled.iter().any(|(c, _, _)| inside(*c, f, 0.0)),
        "no visible marker in the plot: {filled:?}"
    );
    let legend = legend_box(&svg, "this signal (0.2000)");
    assert!(filled.iter().any(|(c, _, _)| inside(*c, legend, 0.0)));
}

#[test]
fn marker_labels_are_laid_out_without_overlapping() {
    let f_gs = 7.81;
    let mut markers: Vec<VerticalMarker> = (1..=4)
        .map(|k| VerticalMarker {
            x: k as f64 * f_gs,
            label: format!("{k} f_gs"),
        })
        .collect();
    for k in 1..=3 {
        markers.push(VerticalMarker {
            x: k as f64 * 31.25,
            label: format!("{} f_c", 4 * k),
        });
    }
    markers.push(VerticalMarker {
        x: 8.2,
        label: "f_c".into(),
    });
    let x: Vec<f64> = (0..2000).map(|k| k as f64 * 0.05).collect();
    let chart = LineChart {
        title: "envelope".into(),
        series: vec![Series {
            label: String::new(),
            y: x.iter().map(|f| (f * 0.7).sin().abs()).collect(),
            x,
        }],
        markers,
        x_range: Some((0.0, 100.0)),
        ..LineChart::default()
    };
    let (svg, _) = render(&chart);
    let f = frame(&svg);
    let labels: Vec<_> = texts(&svg)
        .into_iter()
        .filter(|t| t.fill == "#787878")
        .collect();
    assert!(labels.len() >= 6, "labels drawn: {labels:?}");
    for (i, a) in labels.iter().enumerate() {
        assert!(
            inside((a.bounds.0, a.bounds.1), f, 0.5) && inside((a.bounds.2, a.bounds.3), f, 0.5)
        );
        for b in &labels[i + 1..] {
            assert!(
                !overlap(a.bounds, b.bounds),
                "{:?} overlaps {:?}",
                a.content,
                b.content
            );
        }
    }
}

#[test]
fn the_legend_covers_no_data() {
    let x: Vec<f64> = (0..=400).map(|k| k as f64 * 0.01).collect();
    let flat_middle = LineChart {
        series: vec![
            Series {
                label: "level".into(),
                x: x.clone(),
                y: vec![0.0; x.len()],
            },
            Series {
                label: "ends".into(),
                x: vec![0.0, 0.2, 3.8, 4.0],
                y: vec![-1.0, 0.0, 0.0, 1.0],
            },
        ],
        ..LineChart::default()
    };
    let everywhere = LineChart {
        series: vec![Series {
            label: "noise".into(),
            x: x.clone(),
            y: x.iter().map(|t| (t * 97.0).sin()).collect(),
        }],
        ..LineChart::default()
    };
    for (chart, label, free_spot) in [(flat_middle, "level", true), (everywhere, "noise", false)] {
        let (svg, _) = render(&chart);
        let legend = legend_box(&svg, label);
        let f = frame(&svg);
        if free_spot {
            // a free spot inside the plot is taken
            assert!(
                inside((legend.0, legend.1), f, 0.0) && inside((legend.2, legend.3), f, 0.0),
                "the {label:?} legend {legend:?} is not inside the frame {f:?}"
            );
        } else {
            // with data everywhere, the legend goes in a band above the plot
            assert!(
                legend.3 <= f.1,
                "the {label:?} legend {legend:?} is not above {f:?}"
            );
        }
        for line in polylines_in(&svg, BLUE)
            .iter()
            .chain(&polylines_in(&svg, RED))
        {
            if line.points.len() == 2 && inside(line.points[0], legend, 0.0) {
                continue; // the legend's own line sample
            }
            let covered = traced(line).into_iter().find(|&p| inside(p, legend, 0.0));
            assert_eq!(covered, None, "the {label:?} legend {legend:?} covers data");
        }
    }
}

#[test]
fn tick_labels_of_whole_number_axes_have_no_decimals() {
    let teeth: Vec<f64> = (1..=25).map(f64::from).collect();
    let chart = LineChart {
        x_label: "ring tooth".into(),
        y_label: "strain (µε)".into(),
        series: vec![Series {
            label: String::new(),
            y: teeth.iter().map(|t| 5.6 * (t * 0.4).sin() - 1.0).collect(),
            x: teeth,
        }],
        ..LineChart::default()
    };
    let (svg, _) = render(&chart);
    let f = frame(&svg);
    let ticks: Vec<String> = texts(&svg)
        .into_iter()
        .filter(|t| t.bounds.1 > f.3 || t.bounds.2 < f.0)
        .map(|t| t.content)
        .filter(|c| c.parse::<f64>().is_ok())
        .collect();
    assert!(ticks.len() >= 8, "tick labels: {ticks:?}");
    for tick in &ticks {
        assert!(!tick.ends_with(".0"), "tick label {tick:?} in {ticks:?}");
    }
    let x_ticks: Vec<f64> = texts(&svg)
        .into_iter()
        .filter(|t| t.bounds.1 > f.3)
        .filter_map(|t| t.content.parse().ok())
        .collect();
    assert!(
        x_ticks.iter().all(|t| t.fract() == 0.0 && *t >= 1.0),
        "{x_ticks:?}"
    );
}

#[test]
fn the_reference_curve_is_drawn_last_thin_and_in_its_own_colour() {
    let t: Vec<f64> = (0..3000).map(|k| k as f64 * 1e-3).collect();
    let healthy: Vec<f64> = t.iter().map(|t| (40.0 * t).sin()).collect();
    let cracked: Vec<f64> = healthy
        .iter()
        .zip(&t)
        .map(|(h, t)| if (1.0..1.05).contains(t) { h - 0.4 } else { *h })
        .collect();
    let chart = LineChart {
        series: vec![
            Series {
                label: "normal".into(),
                x: t.clone(),
                y: healthy,
            },
            Series {
                label: "cracked".into(),
                x: t,
                y: cracked,
            },
        ],
        reference_series: Some(0),
        ..LineChart::default()
    };
    let (svg, png) = render(&chart);
    let f = frame(&svg);
    let data: Vec<(usize, Polyline)> = polylines(&svg)
        .into_iter()
        .enumerate()
        .filter(|(_, p)| p.points.len() > 2 && p.points.iter().all(|&q| inside(q, f, 0.0)))
        .collect();
    let last_cracked = data
        .iter()
        .filter(|(_, p)| p.stroke == RED)
        .map(|d| d.0)
        .max();
    let reference: Vec<&(usize, Polyline)> = data.iter().filter(|(_, p)| p.stroke != RED).collect();
    assert!(!reference.is_empty() && last_cracked.is_some());
    assert!(reference.iter().all(|(k, _)| Some(*k) > last_cracked));
    assert!(
        reference
            .iter()
            .all(|(_, p)| p.width < data[0].1.width.max(2.0))
    );
    // The reference's own colour shows in the PNG along the shared stretch:
    // black pixels inside the frame (shrunk past the axes and ticks) and
    // away from the legend's black text and border.
    let legend = legend_box(&svg, "normal");
    let interior = (f.0 + 2.0, f.1 + 2.0, f.2 - 2.0, f.3 - 2.0);
    let black = png
        .enumerate_pixels()
        .filter(|(x, y, p)| {
            let at = (f64::from(*x), f64::from(*y));
            p.0 == [0, 0, 0] && inside(at, interior, 0.0) && !inside(at, legend, 1.0)
        })
        .count();
    assert!(black > 2000, "{black} black pixels of the reference curve");
}

#[test]
fn curves_are_clipped_to_the_frame() {
    let x: Vec<f64> = (0..27000).map(|k| k as f64 * 1.14e-4).collect();
    let spiky: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(k, _)| match k % 997 {
            0 => 5.0,
            1 => -3.5,
            _ => 0.3 * ((k as f64) * 1.7).sin(),
        })
        .collect();
    let ranged = LineChart {
        series: vec![Series {
            label: String::new(),
            x: x.clone(),
            y: spiky.clone(),
        }],
        y_range: Some((-1.0, 1.0)),
        ..LineChart::default()
    };
    let (svg, _) = render(&ranged);
    let f = frame(&svg);
    let data = polylines_in(&svg, BLUE);
    assert!(!data.is_empty());
    for line in &data {
        for &p in &line.points {
            assert!(inside(p, f, 0.0), "{p:?} outside the frame {f:?}");
        }
    }
    let dense = LineChart {
        series: vec![Series {
            label: String::new(),
            x,
            y: spiky,
        }],
        ..LineChart::default()
    };
    let (svg, png) = render(&dense);
    let outside = pixels_outside(&png, svg_check::frame(&svg), 1.0, [31, 119, 180]);
    assert_eq!(outside, 0, "pixels of the curve outside the frame");
}

#[test]
fn long_titles_are_broken_into_lines_that_fit() {
    let chart = LineChart {
        title: "Squared-envelope spectrum of the 328 Hz band at 815 Hz (sun-fault lines 12.3 dB) — 600 r/min, 500 N·m".into(),
        series: vec![Series {
            label: String::new(),
            x: vec![0.0, 1.0],
            y: vec![0.0, 1.0],
        }],
        ..LineChart::default()
    };
    let (svg, _) = render(&chart);
    let title: Vec<_> = texts(&svg).into_iter().filter(|t| t.size > 15.0).collect();
    assert_eq!(title.len(), 2, "{title:?}");
    for line in &title {
        assert!(line.bounds.0 >= 0.0 && line.bounds.2 <= f64::from(FIGURE_SIZE.0));
    }
}
