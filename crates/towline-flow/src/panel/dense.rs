//! The dense solve of the panel equations: LU in single precision refined in double.
//!
//! The influence matrix of a source-panel method discretises a Fredholm equation of the second
//! kind (½I + K), whose condition number stays of order ten to a hundred however fine the mesh.
//! For such a matrix an LU factorisation in f32 (half the memory traffic and twice the SIMD
//! width of f64, so about twice as fast) followed by classical iterative refinement (Wilkinson;
//! Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §12.1) reaches the f64
//! solution: each step multiplies the error by about κ(A)·2⁻²⁴, and the residual is computed with
//! the f64 matrix. Should the refinement stall (κ too large for single precision), the matrix is
//! factorised again in f64, so the answer never depends on the shortcut.

use super::error::PanelError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

/// Relative residual ‖b − A x‖∞ / ‖b‖∞ at which refinement stops (the panel discretisation
/// error is some 1e-3: this is nine orders below it).
const TOLERANCE: f64 = 1e-12;
/// Most refinement steps before falling back to an f64 factorisation.
const MAX_STEPS: usize = 12;

/// How a dense solve went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseSolveReport {
    /// Refinement steps taken after the first f32 solve.
    pub refinement_steps: usize,
    /// Whether the f32 refinement stalled and the system was solved by an f64 LU instead.
    pub fell_back: bool,
    /// Final relative residual ‖b − A x‖∞ / ‖b‖∞.
    pub residual: f64,
}

/// Solves A X = B for the n × n matrix `a` (column-major) and the right-hand sides `b`, on rayon's
/// threads. Errors with [`PanelError::Singular`] on a zero or non-finite pivot or solution.
pub fn solve_dense(a: &[f64], n: usize, b: &Mat<f64>) -> Result<(Mat<f64>, DenseSolveReport), PanelError> {
    let par = Par::rayon(0);
    let a64 = MatRef::from_column_major_slice(a, n, n);
    let mut lu: Vec<f32> = a.iter().map(|&v| v as f32).collect();
    let mut lu32 = MatMut::from_column_major_slice_mut(&mut lu, n, n);
    let mut perm = vec![0usize; n];
    let mut perm_inv = vec![0usize; n];
    let mut buf = MemBuffer::new(factor::lu_in_place_scratch::<usize, f32>(n, n, par, Default::default()));
    let (_, p) = factor::lu_in_place(lu32.as_mut(), &mut perm, &mut perm_inv, par, MemStack::new(&mut buf), Default::default());
    let pivots_fine = (0..n).all(|i| {
        let d = lu32[(i, i)];
        d.is_finite() && d.abs() > 1e-6
    });
    let rhs = b.ncols();
    let b_norm = max_abs(b.as_ref()).max(f64::MIN_POSITIVE);
    if pivots_fine {
        let mut sbuf = MemBuffer::new(solve::solve_in_place_scratch::<usize, f32>(n, rhs, par));
        let mut x = Mat::<f64>::zeros(n, rhs);
        let mut residual = b.clone();
        let mut last = f64::INFINITY;
        for step in 0..=MAX_STEPS {
            let mut d = Mat::<f32>::from_fn(n, rhs, |i, j| residual[(i, j)] as f32);
            solve::solve_in_place(lu32.as_ref(), lu32.as_ref(), p, d.as_mut(), par, MemStack::new(&mut sbuf));
            x += Mat::<f64>::from_fn(n, rhs, |i, j| d[(i, j)] as f64);
            residual.copy_from(b);
            matmul(residual.as_mut(), Accum::Add, a64, x.as_ref(), -1.0, par);
            let r = max_abs(residual.as_ref()) / b_norm;
            if !r.is_finite() {
                break;
            }
            if r < TOLERANCE {
                return Ok((x, DenseSolveReport { refinement_steps: step, fell_back: false, residual: r }));
            }
            // Stalled: the error no longer falls by a useful factor per step.
            if r > 0.5 * last {
                break;
            }
            last = r;
        }
    }
    drop(lu);
    let mut full = a.to_vec();
    let mut lu64 = MatMut::from_column_major_slice_mut(&mut full, n, n);
    let mut buf = MemBuffer::new(factor::lu_in_place_scratch::<usize, f64>(n, n, par, Default::default()));
    let (_, p) = factor::lu_in_place(lu64.as_mut(), &mut perm, &mut perm_inv, par, MemStack::new(&mut buf), Default::default());
    // The diagonal of the panel matrix is 1/2; a tiny pivot means coincident or overlapping panels.
    if let Some(pivot) = (0..n).find(|&i| {
        let d = lu64[(i, i)];
        !d.is_finite() || d.abs() < 1e-10
    }) {
        return Err(PanelError::Singular { pivot });
    }
    let mut x = b.clone();
    let mut sbuf = MemBuffer::new(solve::solve_in_place_scratch::<usize, f64>(n, rhs, par));
    solve::solve_in_place(lu64.as_ref(), lu64.as_ref(), p, x.as_mut(), par, MemStack::new(&mut sbuf));
    let mut residual = b.clone();
    matmul(residual.as_mut(), Accum::Add, a64, x.as_ref(), -1.0, par);
    let r = max_abs(residual.as_ref()) / b_norm;
    Ok((x, DenseSolveReport { refinement_steps: 0, fell_back: true, residual: r }))
}

/// The largest magnitude of the entries (NaN if any is NaN).
fn max_abs(m: MatRef<'_, f64>) -> f64 {
    let mut out = 0.0f64;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            let v = m[(i, j)].abs();
            if v.is_nan() {
                return f64::NAN;
            }
            out = out.max(v);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic pseudo-random number in [−1, 1).
    fn noise(k: usize) -> f64 {
        let x = (k as u64).wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((x >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// ½I plus a dense perturbation of size `scale`, and a known solution.
    fn system(n: usize, scale: f64) -> (Vec<f64>, Mat<f64>, Mat<f64>) {
        let a: Vec<f64> = (0..n * n).map(|k| if k % (n + 1) == 0 { 0.5 } else { scale * noise(k) / n as f64 }).collect();
        let x = Mat::<f64>::from_fn(n, 3, |i, j| noise(7 * i + 13 * j + 5) + 1.0);
        let mut b = Mat::<f64>::zeros(n, 3);
        matmul(b.as_mut(), Accum::Replace, MatRef::from_column_major_slice(&a, n, n), x.as_ref(), 1.0, Par::Seq);
        (a, b, x)
    }

    #[test]
    fn single_precision_lu_refined_reaches_the_double_precision_solution() {
        let (a, b, exact) = system(300, 2.0);
        let (x, report) = solve_dense(&a, 300, &b).expect("solves");
        assert!(!report.fell_back, "{report:?}");
        assert!(report.refinement_steps >= 1, "f32 alone cannot reach 1e-12: {report:?}");
        let err = (0..300).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| (x[(i, j)] - exact[(i, j)]).abs()).fold(0.0, f64::max);
        assert!(err < 1e-10, "error {err:e}");
    }

    #[test]
    fn an_ill_conditioned_system_falls_back_to_double_precision() {
        // Rows 0 and 1 nearly equal: κ ≈ 1e9, beyond what f32 refinement can fix.
        let n = 50;
        let (mut a, _, exact) = system(n, 0.5);
        for j in 0..n {
            a[1 + j * n] = a[j * n] * (1.0 + 1e-9) + if j == 1 { 1e-9 } else { 0.0 };
        }
        let mut b = Mat::<f64>::zeros(n, 3);
        matmul(b.as_mut(), Accum::Replace, MatRef::from_column_major_slice(&a, n, n), exact.as_ref(), 1.0, Par::Seq);
        let (x, report) = solve_dense(&a, n, &b).expect("solves");
        assert!(report.fell_back, "{report:?}");
        let mut r = b.clone();
        matmul(r.as_mut(), Accum::Add, MatRef::from_column_major_slice(&a, n, n), x.as_ref(), -1.0, Par::Seq);
        assert!(max_abs(r.as_ref()) < 1e-12 * max_abs(b.as_ref()), "residual {:e}", max_abs(r.as_ref()));
    }

    #[test]
    fn a_singular_matrix_is_an_error() {
        let n = 20;
        let (mut a, b, _) = system(n, 0.5);
        for j in 0..n {
            a[1 + j * n] = a[j * n];
        }
        assert!(matches!(solve_dense(&a, n, &b), Err(PanelError::Singular { .. })));
    }
}
