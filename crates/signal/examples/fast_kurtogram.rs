//! Fast kurtogram of a signal file, for scripting and timing:
//! `fast_kurtogram INPUT.npy FS_HZ NLEVEL keep-mean|remove-mean [MATRIX_OUT.f64]`.
//! Prints the optimum, the matrix shape and the compute time (file reading
//! excluded) as JSON; writes the matrix as raw little-endian float64 in row
//! order when an output path is given (NumPy:
//! `np.fromfile(path, "<f8").reshape(rows, columns)`).

use epicyclic_signal::read::{Column, read_signal};
use epicyclic_signal::{FastKurtogram, KurtogramOptions};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 5 {
        return Err(
            "usage: fast_kurtogram INPUT.npy FS_HZ NLEVEL keep-mean|remove-mean [MATRIX_OUT.f64]"
                .into(),
        );
    }
    let signal = read_signal(args[1].as_ref(), &Column::First)?;
    let sampling_rate_hz: f64 = args[2].parse()?;
    let nlevel: usize = args[3].parse()?;
    let remove_mean = match args[4].as_str() {
        "keep-mean" => false,
        "remove-mean" => true,
        other => return Err(format!("expected keep-mean or remove-mean, got '{other}'").into()),
    };
    let plan = FastKurtogram::new(KurtogramOptions {
        nlevel,
        remove_mean,
        ar_prewhitening_order: None,
    })?;
    let start = Instant::now();
    let kurtogram = plan.compute(&signal.samples, sampling_rate_hz)?;
    let seconds = start.elapsed().as_secs_f64();
    let optimum = kurtogram.optimum;
    println!(
        "{{\"seconds\": {seconds}, \"kmax\": {}, \"level\": {}, \"center_frequency_hz\": {}, \"bandwidth_hz\": {}, \"row\": {}, \"column\": {}, \"rows\": {}, \"columns\": {}}}",
        optimum.kmax,
        optimum.band.level,
        optimum.band.center_frequency_hz,
        optimum.band.bandwidth_hz,
        optimum.band.row,
        optimum.column,
        kurtogram.rows(),
        kurtogram.columns()
    );
    if let Some(path) = args.get(5) {
        let bytes: Vec<u8> = kurtogram
            .matrix
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        std::fs::write(path, bytes)?;
    }
    Ok(())
}
