//! Placement of the text boxes of a chart in pixels: marker labels stacked
//! in rows so that no two overlap, and the legend put where it covers no
//! data.

use super::geometry::{BackendCoord, PixelRect};

/// Horizontal gap kept between two labels of the same row and between a
/// label and its marker line, pixels.
const LABEL_GAP: f64 = 6.0;

/// Most rows of marker labels; a label that fits in none is left out.
const LABEL_ROWS: usize = 4;

/// Boxes for labels of `sizes` (width, height) belonging to vertical lines
/// at pixel x `anchors`, in rows from the top of `frame` down. Going from
/// left to right, each label takes the first row where it overlaps no label
/// placed before, right of its line (left of it when it would leave the
/// frame there); `None` for a label that fits in no row.
pub(crate) fn stack_labels(
    anchors: &[f64],
    sizes: &[(f64, f64)],
    frame: &PixelRect,
) -> Vec<Option<PixelRect>> {
    let row_height = sizes.iter().map(|s| s.1).fold(0.0, f64::max) + 4.0;
    let mut order: Vec<usize> = (0..anchors.len()).collect();
    order.sort_by(|&a, &b| anchors[a].total_cmp(&anchors[b]));
    let mut placed: Vec<Option<PixelRect>> = vec![None; anchors.len()];
    let mut taken: Vec<PixelRect> = Vec::new();
    for index in order {
        let (width, height) = sizes[index];
        let x = anchors[index];
        let left = if x + LABEL_GAP + width <= frame.right {
            x + LABEL_GAP * 0.5
        } else {
            x - LABEL_GAP * 0.5 - width
        };
        let spot = (0..LABEL_ROWS)
            .map(|row| {
                PixelRect::at(
                    left,
                    frame.top + 4.0 + row as f64 * row_height,
                    width,
                    height,
                )
            })
            .filter(|rect| rect.left >= frame.left && rect.bottom <= frame.bottom)
            .find(|rect| {
                taken
                    .iter()
                    .all(|other| !rect.grown(LABEL_GAP * 0.5).overlaps(other))
            });
        if let Some(rect) = spot {
            taken.push(rect);
            placed[index] = Some(rect);
        }
    }
    placed
}

/// What a legend should not cover.
#[derive(Debug, Clone, Default)]
pub(crate) struct Obstacles {
    /// Data polylines with the half width of their stroke, pixels.
    pub lines: Vec<(Vec<BackendCoord>, f64)>,
    /// Data drawn as marks, as boxes.
    pub marks: Vec<PixelRect>,
    /// What a legend may cover when nothing else is free: marker lines and
    /// their labels.
    pub soft: Vec<PixelRect>,
}

impl Obstacles {
    /// Number of data lines and marks `rect` covers.
    pub fn data_hits(&self, rect: &PixelRect) -> usize {
        let lines = self
            .lines
            .iter()
            .filter(|(path, half)| rect.grown(half + 1.0).crossed_by(path))
            .count();
        lines + self.marks.iter().filter(|m| m.overlaps(rect)).count()
    }

    /// Number of soft obstacles `rect` covers.
    pub fn soft_hits(&self, rect: &PixelRect) -> usize {
        self.soft.iter().filter(|s| s.overlaps(rect)).count()
    }
}

/// Distance of a legend inside the frame from the frame's edges, pixels.
const LEGEND_INSET: f64 = 10.0;

/// The box of a legend of `size` inside `frame` that covers no data, the
/// fewest marker lines and labels among those, and comes first in the
/// order upper right, upper left, lower right, lower left, top centre,
/// bottom centre, right middle, left middle; `None` when every one covers
/// data or the legend does not fit in the frame.
pub(crate) fn place_legend(
    size: (f64, f64),
    frame: &PixelRect,
    obstacles: &Obstacles,
) -> Option<PixelRect> {
    let (width, height) = size;
    if width + 2.0 * LEGEND_INSET > frame.width() || height + 2.0 * LEGEND_INSET > frame.height() {
        return None;
    }
    let left = frame.left + LEGEND_INSET;
    let right = frame.right - LEGEND_INSET - width;
    let centre = 0.5 * (frame.left + frame.right - width);
    let top = frame.top + LEGEND_INSET;
    let bottom = frame.bottom - LEGEND_INSET - height;
    let middle = 0.5 * (frame.top + frame.bottom - height);
    [
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (centre, top),
        (centre, bottom),
        (right, middle),
        (left, middle),
    ]
    .into_iter()
    .map(|(x, y)| PixelRect::at(x, y, width, height))
    .filter(|rect| obstacles.data_hits(rect) == 0)
    .enumerate()
    .min_by_key(|(order, rect)| (obstacles.soft_hits(rect), *order))
    .map(|(_, rect)| rect)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAME: PixelRect = PixelRect {
        left: 0.0,
        top: 0.0,
        right: 400.0,
        bottom: 300.0,
    };

    #[test]
    fn close_labels_go_to_lower_rows_and_never_overlap() {
        let anchors = [100.0, 104.0, 108.0, 300.0, 398.0];
        let sizes = [(40.0, 12.0); 5];
        let boxes = stack_labels(&anchors, &sizes, &FRAME);
        let placed: Vec<PixelRect> = boxes.iter().flatten().copied().collect();
        assert_eq!(placed.len(), 5);
        for (i, a) in placed.iter().enumerate() {
            assert!(a.right <= FRAME.right && a.left >= FRAME.left);
            for b in &placed[i + 1..] {
                assert!(!a.overlaps(b), "{a:?} overlaps {b:?}");
            }
        }
        assert!(boxes[1].unwrap().top > boxes[0].unwrap().top);
        assert_eq!(boxes[3].unwrap().top, boxes[0].unwrap().top);
        let crowded = stack_labels(&[50.0; 6], &[(40.0, 12.0); 6], &FRAME);
        assert_eq!(crowded.iter().flatten().count(), LABEL_ROWS);
    }

    #[test]
    fn the_legend_avoids_data_and_gives_up_when_all_is_covered() {
        let across_the_top = Obstacles {
            lines: vec![(vec![(0, 20), (400, 20)], 1.0)],
            ..Obstacles::default()
        };
        let rect = place_legend((100.0, 40.0), &FRAME, &across_the_top).unwrap();
        assert_eq!((rect.left, rect.top), (290.0, 250.0));
        let everywhere = Obstacles {
            lines: vec![(
                (0..=40)
                    .map(|k| (k * 10, if k % 2 == 0 { 0 } else { 300 }))
                    .collect(),
                1.0,
            )],
            ..Obstacles::default()
        };
        assert_eq!(place_legend((100.0, 40.0), &FRAME, &everywhere), None);
    }
}
