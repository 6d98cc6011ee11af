//! Row chunks of a set of equally long columns, so that work on them can be
//! split over rows and run in parallel: chunk i holds rows
//! [i·rows, (i + 1)·rows) of every column.

/// The `rows`-long pieces of each of `columns` (each `length` long),
/// grouped by chunk: entry i lists piece i of every column in order (the
/// last chunk may be shorter).
pub fn row_chunks<'a>(
    columns: impl IntoIterator<Item = &'a mut [f64]>,
    length: usize,
    rows: usize,
) -> Vec<Vec<&'a mut [f64]>> {
    let rows = rows.max(1);
    let mut chunks: Vec<Vec<&'a mut [f64]>> =
        (0..length.div_ceil(rows)).map(|_| Vec::new()).collect();
    for column in columns {
        for (chunk, piece) in chunks.iter_mut().zip(column.chunks_mut(rows)) {
            chunk.push(piece);
        }
    }
    chunks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_hold_the_same_rows_of_every_column() {
        let mut a: Vec<f64> = (0..7).map(f64::from).collect();
        let mut b: Vec<f64> = (10..17).map(f64::from).collect();
        let chunks = row_chunks([a.as_mut_slice(), b.as_mut_slice()], 7, 3);
        let seen: Vec<Vec<Vec<f64>>> = chunks
            .iter()
            .map(|chunk| chunk.iter().map(|piece| piece.to_vec()).collect())
            .collect();
        assert_eq!(
            seen,
            vec![
                vec![vec![0.0, 1.0, 2.0], vec![10.0, 11.0, 12.0]],
                vec![vec![3.0, 4.0, 5.0], vec![13.0, 14.0, 15.0]],
                vec![vec![6.0], vec![16.0]],
            ]
        );
    }
}
