//! A compressed-sparse-column matrix, the layout HiGHS and Clarabel both take.

/// CSC matrix: column `j` holds entries `col_ptr[j]..col_ptr[j+1]` of `row_idx` / `values`,
/// with row indices strictly increasing inside a column.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct CscMatrix {
    /// Number of rows.
    pub nrows: usize,
    /// Number of columns.
    pub ncols: usize,
    /// Column start offsets, length `ncols + 1`.
    pub col_ptr: Vec<usize>,
    /// Row index of each stored entry.
    pub row_idx: Vec<usize>,
    /// Value of each stored entry.
    pub values: Vec<f64>,
}

impl CscMatrix {
    /// Builds from `(row, col, value)` triplets; duplicates are summed, explicit zeros dropped
    /// unless `keep_zeros` (structural zeros matter for in-place updates of a solver's data).
    pub fn from_triplets(
        nrows: usize,
        ncols: usize,
        triplets: &[(usize, usize, f64)],
        keep_zeros: bool,
    ) -> Self {
        let mut t: Vec<(usize, usize, f64)> = triplets.to_vec();
        t.sort_by_key(|&(i, j, _)| (j, i));
        let mut col_ptr = vec![0usize; ncols + 1];
        let mut row_idx = Vec::with_capacity(t.len());
        let mut values: Vec<f64> = Vec::with_capacity(t.len());
        let mut cols: Vec<usize> = Vec::with_capacity(t.len());
        for (i, j, v) in t {
            if let (Some(&li), Some(&lj)) = (row_idx.last(), cols.last()) {
                if li == i && lj == j {
                    if let Some(last) = values.last_mut() {
                        *last += v;
                    }
                    continue;
                }
            }
            row_idx.push(i);
            cols.push(j);
            values.push(v);
        }
        let mut keep_row = Vec::with_capacity(row_idx.len());
        let mut keep_val = Vec::with_capacity(values.len());
        for k in 0..row_idx.len() {
            if keep_zeros || values[k] != 0.0 {
                keep_row.push(row_idx[k]);
                keep_val.push(values[k]);
                col_ptr[cols[k] + 1] += 1;
            }
        }
        for j in 0..ncols {
            col_ptr[j + 1] += col_ptr[j];
        }
        CscMatrix {
            nrows,
            ncols,
            col_ptr,
            row_idx: keep_row,
            values: keep_val,
        }
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// `(row, col, value)` of every stored entry, column by column.
    pub fn triplets(&self) -> Vec<(usize, usize, f64)> {
        let mut out = Vec::with_capacity(self.nnz());
        for j in 0..self.ncols {
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                out.push((self.row_idx[k], j, self.values[k]));
            }
        }
        out
    }

    /// `y = A x`.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.nrows];
        for j in 0..self.ncols {
            let xj = x.get(j).copied().unwrap_or(0.0);
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                y[self.row_idx[k]] += self.values[k] * xj;
            }
        }
        y
    }

    /// Row-wise view: the `(column, value)` entries of every row, in column order.
    pub fn rows(&self) -> Vec<Vec<(usize, f64)>> {
        let mut rows = vec![Vec::new(); self.nrows];
        for (i, j, v) in self.triplets() {
            rows[i].push((j, v));
        }
        rows
    }
}
