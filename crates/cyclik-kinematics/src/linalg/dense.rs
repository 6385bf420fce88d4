//! The Newton steps' dense solves, on faer (off the hot path, general
//! sizes): a partially pivoted LU that refuses a singular system, and the
//! least-squares solution of least norm that takes one.

/// Solves the k×k system A x = b (A by rows) with faer's partially pivoted LU;
/// `None` when A is singular to working precision (a pivot below 1e-13 of
/// the largest entry) or the solution is not finite. For the Newton steps
/// (k ≤ 2·[`MAX_DOF`](crate::MAX_DOF)), off the hot path.
pub fn solve_dense(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let k = b.len();
    if a.len() != k || a.iter().any(|r| r.len() != k) {
        return None;
    }
    let scale = a.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let m = faer::Mat::<f64>::from_fn(k, k, |r, c| a[r][c]);
    let lu = m.partial_piv_lu();
    // the pivots are the diagonal of U
    let u = lu.U();
    if (0..k).any(|i| !(u[(i, i)].abs() > 1e-13 * scale)) {
        return None;
    }
    let rhs = faer::Mat::<f64>::from_fn(k, 1, |r, _| b[r]);
    let x = faer::linalg::solvers::Solve::solve(&lu, &rhs);
    let out: Vec<f64> = (0..k).map(|r| x[(r, 0)]).collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The relative threshold of [`solve_min_norm`]: singular values at or
/// below this fraction of the largest are taken as zero. The Newton
/// matrices it serves come from variational equations integrated to tol and
/// central differences of step 1e-6 (about 1e-10 of their scale in error):
/// a direction that moves nothing sits there, one that moves anything at
/// all well above.
pub const MIN_NORM_RCOND: f64 = 1e-8;

/// The least-squares solution of least norm of the k×k system A x = b (A
/// by rows), by faer's SVD: x = Σ vᵢ (uᵢᵀb)/σᵢ over the singular values
/// above [`MIN_NORM_RCOND`]·σ_max, with the rank used. For a Newton matrix
/// that a symmetry makes singular (a joint that moves neither the task nor
/// the cost): the step changes nothing along the directions that change
/// nothing, and solves the rest. `None` when A is ragged, zero or not
/// finite, or x is not finite.
pub fn solve_min_norm(a: &[Vec<f64>], b: &[f64]) -> Option<(Vec<f64>, usize)> {
    let k = b.len();
    if a.len() != k || a.iter().any(|r| r.len() != k) {
        return None;
    }
    if !a.iter().flatten().chain(b).all(|v| v.is_finite()) {
        return None;
    }
    let m = faer::Mat::<f64>::from_fn(k, k, |r, c| a[r][c]);
    let svd = m.svd().ok()?;
    let (u, s, v) = (svd.U(), svd.S(), svd.V());
    let s = s.column_vector();
    let top = (0..k).fold(0.0f64, |t, i| t.max(s[i]));
    if !(top > 0.0) {
        return None;
    }
    let mut x = vec![0.0; k];
    let mut rank = 0;
    for i in 0..k {
        if !(s[i] > MIN_NORM_RCOND * top) {
            continue;
        }
        rank += 1;
        let c = (0..k).map(|r| u[(r, i)] * b[r]).sum::<f64>() / s[i];
        for (r, xr) in x.iter_mut().enumerate() {
            *xr += c * v[(r, i)];
        }
    }
    x.iter().all(|v| v.is_finite()).then_some((x, rank))
}
