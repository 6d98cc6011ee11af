use super::*;
use epicyclic_gear::Material;
use epicyclic_ring::RingModel;
use epicyclic_ring::mesh::PlainRingSpec;
use epicyclic_ring::support::{SupportKind, SupportSpec};
use std::collections::BTreeMap;

/// A Matrix Market coordinate file as read by [`parse`].
struct Parsed {
    banner: String,
    comments: Vec<String>,
    rows: usize,
    columns: usize,
    declared_entries: usize,
    /// (row, column) 1-based → value, as in the file.
    entries: BTreeMap<(usize, usize), f64>,
    /// Entry lines read (duplicates would make this exceed `entries.len()`).
    lines: usize,
}

/// A reader of the coordinate format written from the format description
/// alone, sharing nothing with the writer: banner, `%` comments, the size
/// line, then whitespace-separated `row column value` triples.
fn parse(text: &str) -> Parsed {
    let mut lines = text.lines();
    let banner = lines.next().expect("a banner line").to_string();
    let mut comments = Vec::new();
    let size = loop {
        let line = lines.next().expect("a size line");
        match line.strip_prefix('%') {
            Some(comment) => comments.push(comment.trim().to_string()),
            None => break line,
        }
    };
    let numbers: Vec<usize> = size
        .split_whitespace()
        .map(|t| t.parse().expect("an integer in the size line"))
        .collect();
    assert_eq!(numbers.len(), 3, "size line {size:?}");
    let mut entries = BTreeMap::new();
    let mut count = 0;
    for line in lines {
        let fields: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(fields.len(), 3, "entry line {line:?}");
        let row: usize = fields[0].parse().expect("row index");
        let column: usize = fields[1].parse().expect("column index");
        let value: f64 = fields[2].parse().expect("value");
        entries.insert((row, column), value);
        count += 1;
    }
    Parsed {
        banner,
        comments,
        rows: numbers[0],
        columns: numbers[1],
        declared_entries: numbers[2],
        entries,
        lines: count,
    }
}

/// Writes `matrix` through a run folder and reads the file back.
fn round_trip(matrix: &CscMatrix, comment: &str) -> Parsed {
    let dir = tempfile::tempdir().expect("temporary directory");
    let out = OutputDir::create(dir.path()).expect("run folder");
    write_symmetric(&out, "matrix.mtx", matrix, comment).expect("written");
    out.finish(&serde_json::json!({})).expect("finished");
    parse(&std::fs::read_to_string(dir.path().join("matrix.mtx")).expect("readable"))
}

/// Every check of a read-back file against the matrix it came from: the
/// banner and size, one line per stored entry of the lower triangle
/// (explicit zeros too) with the same bits, nothing above the diagonal,
/// and the mirrored file equal to the stored upper triangle within
/// `upper_tolerance` times the largest entry (0: the same bits).
fn assert_same_matrix(parsed: &Parsed, matrix: &CscMatrix, upper_tolerance: f64) {
    assert_eq!(
        parsed.banner,
        "%%MatrixMarket matrix coordinate real symmetric"
    );
    assert_eq!((parsed.rows, parsed.columns), (matrix.n, matrix.n));
    let lower_stored = (0..matrix.n)
        .flat_map(|c| (matrix.col_ptr[c]..matrix.col_ptr[c + 1]).map(move |p| (c, p)))
        .filter(|&(c, p)| matrix.row_idx[p] >= c)
        .count();
    assert_eq!(parsed.declared_entries, lower_stored);
    assert_eq!(parsed.lines, lower_stored, "one line per entry");
    assert_eq!(parsed.entries.len(), lower_stored, "no duplicate entries");
    for (&(row, column), &value) in &parsed.entries {
        assert!(row >= column, "({row}, {column}) is above the diagonal");
        assert!((1..=matrix.n).contains(&row) && (1..=matrix.n).contains(&column));
        let stored = matrix
            .position(row - 1, column - 1)
            .map(|p| matrix.values[p])
            .unwrap_or_else(|| panic!("({row}, {column}) is not in the pattern"));
        assert_eq!(value.to_bits(), stored.to_bits(), "({row}, {column})");
    }
    let largest = matrix.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for c in 0..matrix.n {
        for p in matrix.col_ptr[c]..matrix.col_ptr[c + 1] {
            let r = matrix.row_idx[p];
            let from_file = parsed.entries[&(r.max(c) + 1, r.min(c) + 1)];
            let stored = matrix.values[p];
            let agree = if r >= c || upper_tolerance == 0.0 {
                from_file.to_bits() == stored.to_bits()
            } else {
                (from_file - stored).abs() <= upper_tolerance * largest
            };
            assert!(
                agree,
                "entry ({}, {}) of the symmetric reading: {from_file:e} for {stored:e}",
                r + 1,
                c + 1
            );
        }
    }
}

/// A 4 × 4 symmetric matrix with both triangles stored, an explicit zero,
/// values that need all 17 digits and extreme magnitudes.
fn small_matrix() -> CscMatrix {
    let upper = [
        (0, 0, 0.1),
        (0, 1, -1.0 / 3.0),
        (1, 1, 2.0e300),
        (0, 3, 0.0),
        (2, 2, 5e-324),
        (1, 3, -std::f64::consts::PI),
        (3, 3, 1.0 + f64::EPSILON),
    ];
    let mut pattern = Vec::new();
    for &(r, c, _) in &upper {
        pattern.push((r, c));
        pattern.push((c, r));
    }
    let mut matrix = CscMatrix::from_pattern(4, pattern);
    for &(r, c, v) in &upper {
        for (i, j) in [(r, c), (c, r)] {
            let p = matrix.position(i, j).expect("in the pattern");
            matrix.values[p] = v;
        }
    }
    matrix
}

#[test]
fn a_small_matrix_reads_back_bit_for_bit_from_its_lower_triangle() {
    let matrix = small_matrix();
    let parsed = round_trip(&matrix, "first line\nsecond line");
    assert_same_matrix(&parsed, &matrix, 0.0);
    assert_eq!(parsed.comments, ["first line", "second line"]);
    assert_eq!(parsed.declared_entries, 7);
    assert_eq!(parsed.entries[&(4, 1)], 0.0, "the explicit zero is kept");
}

#[test]
fn an_empty_matrix_has_a_size_line_and_no_entries() {
    let matrix = CscMatrix::from_pattern(3, Vec::new());
    let parsed = round_trip(&matrix, "");
    assert_same_matrix(&parsed, &matrix, 0.0);
    assert!(parsed.comments.is_empty());
    assert_eq!(parsed.declared_entries, 0);
}

/// The stiffness and mass of a supported ring model (springs on the rim and
/// two eliminated DOFs), as the eigensolver takes them: the lower triangle
/// (what the Cholesky factorisation of K − σM reads) bit for bit; the
/// assembled upper triangle is the same to round-off only (an entry of an
/// element matrix and its mirror are products of the same factors taken in
/// another order).
#[test]
fn ring_stiffness_and_mass_read_back_as_assembled() {
    let mesh = PlainRingSpec {
        inner_radius_m: 0.15,
        outer_radius_m: 0.17,
        circumferential_elements: 24,
        radial_elements: 2,
    }
    .mesh()
    .expect("mesh");
    let supports = SupportSpec::evenly_spaced(
        4,
        0.0,
        0.0,
        SupportKind::Springs {
            radial_stiffness_n_per_m: 2e9,
            tangential_stiffness_n_per_m: 1e9,
        },
    );
    let material = Material {
        youngs_modulus_pa: 206e9,
        poisson_ratio: 0.3,
        density_kg_m3: 7850.0,
    };
    let model =
        RingModel::new(mesh, material, 0.05, 0.17, Some(&supports), &[0, 1]).expect("model");
    let system = &model.system;
    assert!(system.dofs.free_count < model.mesh.dof_count());
    for (matrix, what) in [(&system.stiffness, "stiffness"), (&system.mass, "mass")] {
        assert_eq!(matrix.n, system.dofs.free_count);
        let parsed = round_trip(matrix, what);
        assert_same_matrix(&parsed, matrix, 16.0 * f64::EPSILON);
        assert_eq!(parsed.comments, [what]);
    }
}
