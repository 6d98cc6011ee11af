//! NumPy `.npy` format (NEP 1, versions 1.0–3.0): magic, header dictionary
//! (`descr`, `fortran_order`, `shape`), then raw little- or big-endian data.

use super::{Column, LoadedSignal, read_error};
use crate::error::SignalError;

#[derive(Debug, Clone, Copy)]
enum Dtype {
    F8,
    F4,
    I2,
    I4,
    I8,
}

impl Dtype {
    fn size(self) -> usize {
        match self {
            Self::F8 | Self::I8 => 8,
            Self::F4 | Self::I4 => 4,
            Self::I2 => 2,
        }
    }

    fn decode(self, bytes: &[u8], little: bool) -> f64 {
        macro_rules! number {
            ($t:ty, $n:expr) => {{
                let mut raw = [0u8; $n];
                raw.copy_from_slice(bytes);
                if little {
                    <$t>::from_le_bytes(raw) as f64
                } else {
                    <$t>::from_be_bytes(raw) as f64
                }
            }};
        }
        match self {
            Self::F8 => number!(f64, 8),
            Self::F4 => number!(f32, 4),
            Self::I2 => number!(i16, 2),
            Self::I4 => number!(i32, 4),
            Self::I8 => number!(i64, 8),
        }
    }
}

fn dictionary_value<'a>(header: &'a str, key: &str) -> Option<&'a str> {
    let quoted = format!("'{key}'");
    let after = &header[header.find(&quoted)? + quoted.len()..];
    let after = after.trim_start().strip_prefix(':')?.trim_start();
    Some(after)
}

/// A parsed `.npy` array of one or two dimensions over its raw data.
struct NpyArray<'a> {
    dtype: Dtype,
    little: bool,
    fortran: bool,
    shape: Vec<usize>,
    rows: usize,
    columns: usize,
    data: &'a [u8],
}

impl NpyArray<'_> {
    /// Element (`row`, `column`) as `f64`.
    fn element(&self, row: usize, column: usize) -> f64 {
        let index = if self.fortran {
            column * self.rows + row
        } else {
            row * self.columns + column
        };
        let size = self.dtype.size();
        self.dtype
            .decode(&self.data[index * size..(index + 1) * size], self.little)
    }
}

/// Parses the header of a `.npy` file and checks that the data is complete.
fn parse<'a>(bytes: &'a [u8], source: &str) -> Result<NpyArray<'a>, SignalError> {
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(read_error(source, "not a NumPy .npy file (bad magic)"));
    }
    let (header_len, header_start): (usize, usize) = match bytes[6] {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        version => {
            return Err(read_error(
                source,
                format!("unsupported .npy version {version}"),
            ));
        }
    };
    let data_start = header_start
        .checked_add(header_len)
        .filter(|&end| end <= bytes.len())
        .ok_or_else(|| read_error(source, "truncated .npy header"))?;
    let header = std::str::from_utf8(&bytes[header_start..data_start])
        .map_err(|_| read_error(source, ".npy header is not text"))?;
    let descr = dictionary_value(header, "descr")
        .and_then(|v| v.strip_prefix('\''))
        .and_then(|v| v.split('\'').next())
        .ok_or_else(|| read_error(source, ".npy header has no 'descr'"))?;
    let (little, code) = match descr.chars().next() {
        Some('<') | Some('|') | Some('=') => (true, &descr[1..]),
        Some('>') => (false, &descr[1..]),
        _ => (true, descr),
    };
    let dtype = match code {
        "f8" => Dtype::F8,
        "f4" => Dtype::F4,
        "i2" => Dtype::I2,
        "i4" => Dtype::I4,
        "i8" => Dtype::I8,
        other => {
            return Err(read_error(
                source,
                format!(
                    "dtype '{other}' is not supported; use float64, float32, int16, int32 or int64"
                ),
            ));
        }
    };
    let fortran = dictionary_value(header, "fortran_order")
        .map(|v| v.starts_with("True"))
        .ok_or_else(|| read_error(source, ".npy header has no 'fortran_order'"))?;
    let shape_text = dictionary_value(header, "shape")
        .and_then(|v| v.strip_prefix('('))
        .and_then(|v| v.split(')').next())
        .ok_or_else(|| read_error(source, ".npy header has no 'shape'"))?;
    let shape: Vec<usize> = shape_text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.trim_end_matches('L').parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|_| read_error(source, format!("bad .npy shape '({shape_text})'")))?;
    let (rows, columns) = match shape.as_slice() {
        [n] => (*n, 1),
        [n, m] => (*n, *m),
        _ => {
            return Err(read_error(
                source,
                format!("array of shape {shape:?}: only 1-D or 2-D arrays are signals"),
            ));
        }
    };
    let size = dtype.size();
    let needed = rows
        .checked_mul(columns)
        .and_then(|count| count.checked_mul(size))
        .ok_or_else(|| read_error(source, format!("shape {shape:?} is too large")))?;
    let data = &bytes[data_start..];
    if data.len() < needed {
        return Err(read_error(
            source,
            format!(
                "data truncated: shape {shape:?} needs {needed} bytes, file has {}",
                data.len()
            ),
        ));
    }
    Ok(NpyArray {
        dtype,
        little,
        fortran,
        shape,
        rows,
        columns,
        data,
    })
}

/// Parses a `.npy` file and returns the chosen column as `f64`.
pub fn read_npy_bytes(
    bytes: &[u8],
    column: &Column,
    source: &str,
) -> Result<LoadedSignal, SignalError> {
    let array = parse(bytes, source)?;
    let (rows, columns, shape) = (array.rows, array.columns, &array.shape);
    if columns > rows && *column == Column::First {
        return Err(read_error(
            source,
            format!(
                "array of shape {shape:?} has more columns than rows: a signal is read as \
                 rows = samples, columns = channels, so this would be {rows} samples; \
                 name the column to read, or store the array transposed (a run folder's \
                 strain.npy is gauges × samples)"
            ),
        ));
    }
    let chosen = match column {
        Column::First => 0,
        Column::Index(i) => *i,
        Column::Name(name) => {
            return Err(SignalError::out_of_range(
                "column",
                name,
                "a column index for .npy files (they have no column names)",
            ));
        }
    };
    if chosen >= columns {
        return Err(SignalError::out_of_range(
            "column",
            chosen,
            format!("0 <= column < {columns} (the array has {columns} columns)"),
        ));
    }
    Ok(LoadedSignal {
        samples: (0..rows).map(|r| array.element(r, chosen)).collect(),
        sampling_rate_hz: None,
    })
}

/// Parses a `.npy` file of channels × samples (a run folder's
/// `strain.npy`, one gauge per row) and returns row `row` as `f64`; a 1-D
/// array is one row.
pub fn read_npy_row(bytes: &[u8], row: usize, source: &str) -> Result<Vec<f64>, SignalError> {
    let array = parse(bytes, source)?;
    let (channels, length, one_dimensional) = match array.shape.as_slice() {
        [n] => (1, *n, true),
        _ => (array.rows, array.columns, false),
    };
    if row >= channels {
        return Err(SignalError::out_of_range(
            "row",
            row,
            format!("0 <= row < {channels} (the array has {channels} rows)"),
        ));
    }
    Ok((0..length)
        .map(|k| {
            if one_dimensional {
                array.element(k, 0)
            } else {
                array.element(row, k)
            }
        })
        .collect())
}
