//! Tick labels of numeric axes: every label of an axis with the same number
//! of decimals, as many as its tick step needs (so "5", "10", not "5.0",
//! "10.0"), and only whole-number ticks on an axis of whole numbers (tooth
//! numbers, nodal diameters, levels, counts).

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;

/// Labelled ticks asked of plotters on a numeric axis (an upper bound).
const TICK_COUNT: usize = 10;

/// Most decimals a tick label gets.
const MAX_DECIMALS: usize = 6;

/// How the ticks of one numeric axis are chosen and labelled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickLabels {
    /// Number of ticks to ask plotters for (`x_labels` / `y_labels`).
    pub count: usize,
    decimals: usize,
    whole: bool,
}

impl TickLabels {
    /// Ticks of an axis over `range`. With `whole` (the axis values are
    /// whole numbers) the tick step is at least 1 and only whole-number
    /// ticks are labelled.
    pub fn new(range: (f64, f64), whole: bool) -> Self {
        let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
        let count = if whole {
            ((hi - lo).floor() as usize + 1).clamp(2, TICK_COUNT)
        } else {
            TICK_COUNT
        };
        let ticks = if hi > lo && lo.is_finite() && hi.is_finite() {
            RangedCoordf64::from(lo..hi).key_points(count)
        } else {
            Vec::new()
        };
        let decimals = if whole {
            0
        } else {
            (0..=MAX_DECIMALS)
                .find(|&d| ticks.iter().all(|&t| has_decimals(t, d)))
                .unwrap_or(MAX_DECIMALS)
        };
        Self {
            count,
            decimals,
            whole,
        }
    }

    /// Ticks of an axis showing `values` over `range`: whole-number ticks
    /// when every finite value is a whole number.
    pub fn for_values(range: (f64, f64), values: impl IntoIterator<Item = f64>) -> Self {
        Self::new(range, all_whole(values))
    }

    /// The label of the tick at `value` (empty for a fractional tick of a
    /// whole-number axis).
    pub fn format(&self, value: f64) -> String {
        if self.whole && (value - value.round()).abs() > 1e-9 * value.abs().max(1.0) {
            return String::new();
        }
        fixed(value, self.decimals)
    }
}

/// Whether `value` is written exactly with `decimals` decimals.
fn has_decimals(value: f64, decimals: usize) -> bool {
    let scaled = value * 10f64.powi(decimals as i32);
    (scaled - scaled.round()).abs() <= 1e-6 * scaled.abs().max(1.0)
}

/// True when there is at least one finite value and every finite value is
/// a whole number.
fn all_whole(values: impl IntoIterator<Item = f64>) -> bool {
    let mut any = false;
    for value in values.into_iter().filter(|v| v.is_finite()) {
        if value.fract() != 0.0 {
            return false;
        }
        any = true;
    }
    any
}

/// `value` with `decimals` decimals, or none when it is a whole number
/// (`1.6`, `2`, not `2.0`); never `-0`.
pub fn number_label(value: f64, decimals: usize) -> String {
    fixed(value, if value.fract() == 0.0 { 0 } else { decimals })
}

/// `value` with `decimals` decimals, never `-0`.
fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        text[1..].to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_number_axes_get_whole_ticks_without_decimals() {
        let ticks = TickLabels::new((0.5, 25.5), true);
        let points = RangedCoordf64::from(0.5..25.5).key_points(ticks.count);
        let labelled: Vec<f64> = points
            .into_iter()
            .filter(|&p| !ticks.format(p).is_empty())
            .collect();
        assert!(labelled.len() >= 5, "{labelled:?}");
        assert!(labelled.iter().all(|p| p.fract() == 0.0), "{labelled:?}");
        assert_eq!(ticks.format(5.0), "5");
        assert_eq!(ticks.format(10.0), "10");
        assert_eq!(ticks.format(2.5), "");
        let narrow = TickLabels::new((0.0, 3.0), true);
        assert_eq!(narrow.count, 4);
        let points = RangedCoordf64::from(0.0..3.0).key_points(narrow.count);
        assert!(points.iter().all(|p| p.fract() == 0.0), "{points:?}");
    }

    #[test]
    fn decimals_follow_the_tick_step() {
        assert_eq!(TickLabels::new((0.0, 3.07), false).format(2.5), "2.5");
        assert_eq!(TickLabels::new((0.0, 3.07), false).format(2.0), "2.0");
        assert_eq!(TickLabels::new((-3.7, 5.6), false).format(5.0), "5");
        assert_eq!(TickLabels::new((-3.7, 5.6), false).format(-0.0), "0");
        assert_eq!(TickLabels::new((0.0, 0.03), false).format(0.015), "0.015");
    }

    #[test]
    fn number_labels_drop_the_decimals_of_whole_numbers() {
        assert_eq!(number_label(2.0, 1), "2");
        assert_eq!(number_label(1.585, 1), "1.6");
        assert_eq!(number_label(-0.0001, 2), "0.00");
        assert!(all_whole([1.0, 2.0, f64::NAN]));
        assert!(!all_whole([1.0, 2.5]));
        assert!(!all_whole([f64::NAN]));
    }
}
