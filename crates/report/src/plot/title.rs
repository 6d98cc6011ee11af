//! Figure titles: drawn centred at the top, on two lines when one is too
//! wide, and the operating point added to the title text.

use super::FONT_FAMILY;
use super::ticks::number_label;
use epicyclic::config::Config;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Smallest title font size tried before a title is left too wide.
const SMALLEST_TITLE: u32 = 16;

/// `title` followed by the operating point, where known: input speed in
/// r/min and input torque in N·m ("Root strain at ring tooth 1 — 600 r/min,
/// 500 N·m"); `title` unchanged when neither is known.
pub fn with_operating_point(title: &str, speed_rpm: Option<f64>, torque_nm: Option<f64>) -> String {
    let parts: Vec<String> = [
        speed_rpm.map(|s| format!("{} r/min", number_label(s, 1))),
        torque_nm.map(|t| format!("{} N·m", number_label(t, 1))),
    ]
    .into_iter()
    .flatten()
    .collect();
    if parts.is_empty() {
        title.to_string()
    } else {
        format!("{title} — {}", parts.join(", "))
    }
}

/// `title` followed by the operating point of `config`'s `[operating]`
/// section, when it has one.
pub fn with_config_operating_point(title: &str, config: &Config) -> String {
    let operating = config.operating.as_ref();
    with_operating_point(
        title,
        operating.map(|o| o.input_speed_rpm),
        operating.map(|o| o.input_torque_nm),
    )
}

/// The ways to write `title` on one line or two, best first: whole, then
/// broken after a dash or comma (or else a space) so the longer line is as
/// short as possible.
fn title_lines(title: &str, width_of: &dyn Fn(&str) -> f64) -> Vec<Vec<String>> {
    // (separator, bytes of it kept on the first line, bytes dropped)
    let separators = [
        (" — ", 0, " — ".len()),
        (", ", 1, 2),
        (": ", 1, 2),
        (" (", 0, 1),
    ];
    let mut breaks: Vec<(usize, usize)> = Vec::new();
    for (separator, kept, dropped) in separators {
        for (at, _) in title.match_indices(separator) {
            breaks.push((at + kept, at + dropped));
        }
    }
    if breaks.is_empty() {
        breaks = title
            .match_indices(' ')
            .map(|(at, _)| (at, at + 1))
            .collect();
    }
    let mut splits: Vec<(f64, Vec<String>)> = breaks
        .into_iter()
        .map(|(end, start)| {
            let lines = vec![title[..end].to_string(), title[start..].to_string()];
            let longest = lines.iter().map(|l| width_of(l)).fold(0.0, f64::max);
            (longest, lines)
        })
        .collect();
    splits.sort_by(|a, b| a.0.total_cmp(&b.0));
    std::iter::once(vec![title.to_string()])
        .chain(splits.into_iter().map(|(_, lines)| lines))
        .collect()
}

/// Draws `title` centred at the top of `area` with font size `size` — on
/// two lines, or smaller, when it does not fit on one — and returns the
/// area below it.
pub(crate) fn draw_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    size: u32,
) -> Result<DrawingArea<DB, Shift>, String> {
    if title.is_empty() {
        return Ok(area.clone());
    }
    let room = f64::from(area.dim_in_pixel().0) - 20.0;
    let mut font_size = size;
    let lines = loop {
        let font = TextStyle::from((FONT_FAMILY, font_size).into_font());
        let width_of = |text: &str| {
            area.estimate_text_size(text, &font)
                .map_or(f64::INFINITY, |(w, _)| f64::from(w))
        };
        let candidates = title_lines(title, &width_of);
        let fitting = candidates
            .iter()
            .find(|lines| lines.iter().all(|line| width_of(line) <= room));
        match fitting {
            Some(lines) => break lines.clone(),
            None if font_size > SMALLEST_TITLE => font_size -= 2,
            None => break candidates.get(1).unwrap_or(&candidates[0]).clone(),
        }
    };
    let mut below = area.clone();
    for line in &lines {
        below = below
            .titled(line, (FONT_FAMILY, font_size))
            .map_err(|e| e.to_string())?;
    }
    Ok(below)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_operating_point_is_appended_when_known() {
        assert_eq!(
            with_operating_point("Root strain", Some(600.0), Some(500.0)),
            "Root strain — 600 r/min, 500 N·m"
        );
        assert_eq!(
            with_operating_point("Spectrum", Some(52.2), None),
            "Spectrum — 52.2 r/min"
        );
        assert_eq!(with_operating_point("Spectrum", None, None), "Spectrum");
    }

    #[test]
    fn long_titles_break_at_the_most_even_separator() {
        let width = |text: &str| text.chars().count() as f64;
        let lines = title_lines("Mesh force spectrum, planet 1 — 600 r/min, 500 N·m", &width);
        assert_eq!(lines[0].len(), 1);
        assert_eq!(
            lines[1],
            vec!["Mesh force spectrum, planet 1", "600 r/min, 500 N·m"]
        );
    }
}
