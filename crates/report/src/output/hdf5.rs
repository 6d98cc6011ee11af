//! `results.h5`: every array of a run in one HDF5 file (read by h5py and
//! MATLAB `h5read`), written with the pure-Rust `hdf5-pure` crate. Each
//! dataset carries the attributes of its [`ArrayInfo`](super::ArrayInfo):
//! `units`, `description`, `dimensions` (comma-separated, outermost first)
//! and, for a signal, `sampling_rate_hz` and `time_axis`. Integers are
//! `int64`; a complex array is a compound of two `float64` fields `r` and
//! `i` (h5py's default names, read back as `complex128`).

use super::{ArrayData, StoredArray};
use crate::error::Error;
use hdf5_pure::{AttrValue, CompoundTypeBuilder};

/// Serialises the arrays into the bytes of one HDF5 file.
pub(super) fn encode(arrays: &[StoredArray]) -> Result<Vec<u8>, Error> {
    let failed = |message: String| Error::Encode {
        name: "results.h5".to_string(),
        message,
    };
    let mut builder = hdf5_pure::FileBuilder::new();
    for array in arrays {
        let info = &array.info;
        let shape: Vec<u64> = array.shape.iter().map(|&d| d as u64).collect();
        let dataset = builder.create_dataset(&info.name);
        match &array.data {
            ArrayData::Real(values) => dataset.with_f64_data(values),
            ArrayData::Integer(values) => dataset.with_i64_data(values),
            ArrayData::Complex(interleaved) => {
                let complex = CompoundTypeBuilder::new()
                    .f64_field("r")
                    .f64_field("i")
                    .build()
                    .map_err(|e| failed(e.to_string()))?;
                let values = (interleaved.len() / 2) as u64;
                dataset.with_compound_data(complex, array.data.le_bytes(), values)
            }
        };
        dataset
            .with_shape(&shape)
            .set_attr("units", AttrValue::String(info.units.clone()))
            .set_attr("description", AttrValue::String(info.description.clone()))
            .set_attr("dimensions", AttrValue::String(info.dimensions.join(",")));
        if let Some(sampling) = &info.sampling {
            dataset
                .set_attr(
                    "sampling_rate_hz",
                    AttrValue::F64(sampling.sampling_rate_hz),
                )
                .set_attr("time_axis", AttrValue::String(sampling.time_axis.clone()));
        }
    }
    builder.finish().map_err(|e| failed(e.to_string()))
}
