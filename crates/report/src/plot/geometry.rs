//! Pixel geometry of a chart: the plotting frame, the mapping of data to
//! pixels, and data polylines made safe to stroke — clipped to the frame,
//! thinned to a few points per pixel column and split where they turn back,
//! so that a wide stroke cannot grow spikes beyond its points (the bitmap
//! rasteriser joins wide segments with unbounded mitres).

/// A pixel position on the drawing backend, as plotters draws it.
pub(crate) type BackendCoord = (i32, i32);

/// A rectangle in pixels, x to the right and y down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PixelRect {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Right edge.
    pub right: f64,
    /// Bottom edge.
    pub bottom: f64,
}

impl PixelRect {
    /// The rectangle of `width × height` with its top-left corner at (`left`, `top`).
    pub fn at(left: f64, top: f64, width: f64, height: f64) -> Self {
        Self {
            left,
            top,
            right: left + width,
            bottom: top + height,
        }
    }

    /// Width, pixels.
    pub fn width(&self) -> f64 {
        self.right - self.left
    }

    /// Height, pixels.
    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }

    /// The rectangle grown by `by` pixels on every side.
    pub fn grown(&self, by: f64) -> Self {
        Self {
            left: self.left - by,
            top: self.top - by,
            right: self.right + by,
            bottom: self.bottom + by,
        }
    }

    /// Whether the two rectangles share interior points.
    pub fn overlaps(&self, other: &PixelRect) -> bool {
        self.left < other.right
            && other.left < self.right
            && self.top < other.bottom
            && other.top < self.bottom
    }

    /// The part of the segment `a`–`b` inside the rectangle (Liang–Barsky);
    /// an end inside the rectangle is returned unchanged.
    pub fn clip_segment(&self, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.left),
            (dx, self.right - a.0),
            (-dy, a.1 - self.top),
            (dy, self.bottom - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if t0 > t1 {
            return None;
        }
        let point = |t: f64| {
            if t == 0.0 {
                a
            } else if t == 1.0 {
                b
            } else {
                (a.0 + t * dx, a.1 + t * dy)
            }
        };
        Some((point(t0), point(t1)))
    }

    /// Whether any segment of `path` passes through the rectangle.
    pub fn crossed_by(&self, path: &[BackendCoord]) -> bool {
        let as_f64 = |p: &BackendCoord| (f64::from(p.0), f64::from(p.1));
        match path {
            [] => false,
            [only] => self.clip_segment(as_f64(only), as_f64(only)).is_some(),
            _ => path
                .windows(2)
                .any(|w| self.clip_segment(as_f64(&w[0]), as_f64(&w[1])).is_some()),
        }
    }
}

/// The linear map of a chart's data window onto its pixels, from the pixel
/// positions of two opposite corners of the window.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PixelMap {
    data: [(f64, f64); 2],
    pixels: [(f64, f64); 2],
}

impl PixelMap {
    /// `low` and `high` are the data corners (x0, y0) and (x1, y1); the
    /// pixel positions are where the chart draws them.
    pub fn new(
        low: (f64, f64),
        high: (f64, f64),
        low_px: BackendCoord,
        high_px: BackendCoord,
    ) -> Self {
        let px = |p: BackendCoord| (f64::from(p.0), f64::from(p.1));
        Self {
            data: [low, high],
            pixels: [px(low_px), px(high_px)],
        }
    }

    /// Pixel position of the data point `p` (not rounded).
    pub fn pixel_of(&self, p: (f64, f64)) -> (f64, f64) {
        let [(x0, y0), (x1, y1)] = self.data;
        let [(u0, v0), (u1, v1)] = self.pixels;
        (
            u0 + (p.0 - x0) / (x1 - x0) * (u1 - u0),
            v0 + (p.1 - y0) / (y1 - y0) * (v1 - v0),
        )
    }

    /// The plotting frame: the pixels of the data window.
    pub fn frame(&self) -> PixelRect {
        let [(u0, v0), (u1, v1)] = self.pixels;
        PixelRect {
            left: u0.min(u1),
            top: v0.min(v1),
            right: u0.max(u1),
            bottom: v0.max(v1),
        }
    }
}

fn snap(p: (f64, f64)) -> BackendCoord {
    (p.0.round() as i32, p.1.round() as i32)
}

/// The parts of the pixel polyline `points` inside `frame`, each thinned
/// to its first, lowest, highest and last point per pixel column.
pub(crate) fn clipped_runs(
    points: impl IntoIterator<Item = (f64, f64)>,
    frame: &PixelRect,
) -> Vec<Vec<BackendCoord>> {
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut open = false;
    let mut previous: Option<(f64, f64)> = None;
    for p in points {
        if !(p.0.is_finite() && p.1.is_finite()) {
            previous = None;
            open = false;
            continue;
        }
        if let Some(a) = previous {
            match frame.clip_segment(a, p) {
                Some((from, to)) => {
                    if !open || from != a {
                        runs.push(vec![from]);
                    }
                    if let Some(run) = runs.last_mut() {
                        run.push(to);
                    }
                    open = to == p;
                }
                None => open = false,
            }
        }
        previous = Some(p);
    }
    runs.iter().map(|run| thin(run)).collect()
}

/// The snapped points of `run`, keeping per pixel column only the first,
/// lowest, highest and last, in their order along the run.
fn thin(run: &[(f64, f64)]) -> Vec<BackendCoord> {
    let snapped: Vec<BackendCoord> = run.iter().copied().map(snap).collect();
    let mut out: Vec<BackendCoord> = Vec::with_capacity(snapped.len().min(4096));
    let mut start = 0;
    while start < snapped.len() {
        let column = snapped[start].0;
        let end = start
            + snapped[start..]
                .iter()
                .take_while(|p| p.0 == column)
                .count();
        let group = &snapped[start..end];
        let lowest = (0..group.len()).min_by_key(|&k| group[k].1).unwrap_or(0);
        let highest = (0..group.len()).max_by_key(|&k| group[k].1).unwrap_or(0);
        let mut keep = [0, lowest, highest, group.len() - 1];
        keep.sort_unstable();
        for k in keep {
            if out.last() != Some(&group[k]) {
                out.push(group[k]);
            }
        }
        start = end;
    }
    out
}

/// `path` cut at every vertex where it turns by more than a right angle:
/// pieces a wide stroke can join without spikes.
pub(crate) fn split_at_sharp_turns(path: &[BackendCoord]) -> Vec<Vec<BackendCoord>> {
    let mut pieces = vec![Vec::new()];
    for (k, &p) in path.iter().enumerate() {
        if let Some(piece) = pieces.last_mut() {
            piece.push(p);
        }
        if k > 0 && k + 1 < path.len() {
            let (a, c) = (path[k - 1], path[k + 1]);
            let dot = i64::from(p.0 - a.0) * i64::from(c.0 - p.0)
                + i64::from(p.1 - a.1) * i64::from(c.1 - p.1);
            if dot < 0 {
                pieces.push(vec![p]);
            }
        }
    }
    pieces.retain(|piece| piece.len() > 1);
    pieces
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAME: PixelRect = PixelRect {
        left: 0.0,
        top: 0.0,
        right: 100.0,
        bottom: 50.0,
    };

    #[test]
    fn runs_are_cut_where_the_line_leaves_the_frame() {
        let runs = clipped_runs(
            [(10.0, 25.0), (20.0, -25.0), (30.0, 25.0), (40.0, 25.0)],
            &FRAME,
        );
        assert_eq!(
            runs,
            vec![vec![(10, 25), (15, 0)], vec![(25, 0), (30, 25), (40, 25)]]
        );
        assert!(clipped_runs([(-5.0, -5.0), (-1.0, 60.0)], &FRAME).is_empty());
    }

    #[test]
    fn dense_columns_keep_their_extremes_in_order() {
        let points: Vec<(f64, f64)> = (0..40)
            .map(|k| (10.0 + k as f64 * 0.01, if k % 2 == 0 { 5.0 } else { 45.0 }))
            .collect();
        let runs = clipped_runs(points, &FRAME);
        assert_eq!(runs, vec![vec![(10, 5), (10, 45)]]);
    }

    #[test]
    fn paths_are_split_where_they_turn_back() {
        let pieces = split_at_sharp_turns(&[(0, 0), (10, 0), (20, 5), (21, -30), (22, 5)]);
        assert_eq!(
            pieces,
            vec![
                vec![(0, 0), (10, 0), (20, 5)],
                vec![(20, 5), (21, -30)],
                vec![(21, -30), (22, 5)]
            ]
        );
    }
}
