//! NumPy `.npy` format version 1.0 encoder (little-endian `<f8`, `<i8` and
//! `<c16`, C order), following the format description in NumPy's
//! `numpy.lib.format`.

/// Encodes a real array as `.npy` bytes.
pub(super) fn encode_f64(shape: &[usize], data: &[f64]) -> Vec<u8> {
    let mut bytes = header("<f8", shape);
    bytes.reserve(data.len() * 8);
    for value in data {
        bytes.extend_from_slice(&value.to_le_bytes());
    }
    bytes
}

/// Encodes an integer array as `.npy` bytes (`int64`).
pub(super) fn encode_i64(shape: &[usize], data: &[i64]) -> Vec<u8> {
    let mut bytes = header("<i8", shape);
    bytes.reserve(data.len() * 8);
    for value in data {
        bytes.extend_from_slice(&value.to_le_bytes());
    }
    bytes
}

/// Encodes a complex array given as interleaved (re, im) pairs as `.npy` bytes.
pub(super) fn encode_c128(shape: &[usize], interleaved: &[f64]) -> Vec<u8> {
    let mut bytes = header("<c16", shape);
    bytes.reserve(interleaved.len() * 8);
    for value in interleaved {
        bytes.extend_from_slice(&value.to_le_bytes());
    }
    bytes
}

fn header(descr: &str, shape: &[usize]) -> Vec<u8> {
    let shape_text = match shape {
        [single] => format!("({single},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut dict =
        format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape_text}, }}");
    // Magic (6) + version (2) + header length (2) + dict + '\n' must be a multiple of 64.
    let unpadded = 10 + dict.len() + 1;
    let padding = (64 - unpadded % 64) % 64;
    dict.push_str(&" ".repeat(padding));
    dict.push('\n');
    let mut bytes = Vec::with_capacity(10 + dict.len());
    bytes.extend_from_slice(b"\x93NUMPY\x01\x00");
    bytes.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    bytes.extend_from_slice(dict.as_bytes());
    bytes
}
