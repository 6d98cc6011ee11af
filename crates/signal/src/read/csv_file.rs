//! CSV signals: one column chosen by header name or index; a header row is
//! recognised when the chosen field of the first row is not a number. A
//! column named `time`, `t` or `time_s` (seconds, uniform spacing) gives the
//! sampling rate.

use super::{Column, LoadedSignal, rate_from_times, read_error};
use crate::error::SignalError;

const TIME_NAMES: [&str; 3] = ["time", "t", "time_s"];

/// Parses CSV text and returns the chosen column.
pub fn read_csv_bytes(
    bytes: &[u8],
    column: &Column,
    source: &str,
) -> Result<LoadedSignal, SignalError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(bytes);
    let mut records = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| read_error(source, format!("line {}: {e}", line + 1)))?;
        if !record.iter().all(str::is_empty) {
            records.push(record);
        }
    }
    let first = records
        .first()
        .ok_or_else(|| read_error(source, "no rows in the CSV file"))?;
    let first_is_header = first.iter().any(|field| field.parse::<f64>().is_err());
    let header: Vec<String> = if first_is_header {
        first.iter().map(str::to_string).collect()
    } else {
        Vec::new()
    };
    let index = match column {
        Column::First => {
            // Skip a leading time column if the header names one.
            match header.first() {
                Some(name)
                    if TIME_NAMES.contains(&name.to_ascii_lowercase().as_str())
                        && header.len() > 1 =>
                {
                    1
                }
                _ => 0,
            }
        }
        Column::Index(i) => *i,
        Column::Name(name) => header.iter().position(|h| h == name).ok_or_else(|| {
            SignalError::out_of_range(
                "column",
                name,
                if header.is_empty() {
                    "a column index (the file has no header row)".to_string()
                } else {
                    format!("one of the header names {header:?}")
                },
            )
        })?,
    };
    let body = &records[usize::from(first_is_header)..];
    let parse = |column_index: usize| -> Result<Vec<f64>, SignalError> {
        body.iter()
            .enumerate()
            .map(|(row, record)| {
                let line = row + 1 + usize::from(first_is_header);
                let field = record.get(column_index).ok_or_else(|| {
                    read_error(source, format!("line {line} has no column {column_index}"))
                })?;
                field.parse::<f64>().map_err(|_| {
                    read_error(
                        source,
                        format!("line {line}, column {column_index}: '{field}' is not a number"),
                    )
                })
            })
            .collect()
    };
    let samples = parse(index)?;
    let time_column = header
        .iter()
        .position(|h| TIME_NAMES.contains(&h.to_ascii_lowercase().as_str()));
    let sampling_rate_hz = match time_column {
        Some(t) if t != index && samples.len() >= 2 => Some(rate_from_times(&parse(t)?, source)?),
        _ => None,
    };
    Ok(LoadedSignal {
        samples,
        sampling_rate_hz,
    })
}
