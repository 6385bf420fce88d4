//! Rotation vectors ↔ rotation matrices: the exponential and logarithm of SO(3).
//!
//! The orientation error of a pose task is the rotation vector
//! log(R_target R(q)ᵀ) in the base frame (docs/SPATIAL.md). Both maps here are
//! robust where the textbook formulas are not: near the identity (θ → 0,
//! where θ/sin θ is 0/0) they use Taylor series, and near a half turn
//! (θ → π, where sin θ → 0 and the skew part of R carries no direction)
//! the logarithm reads the axis from the symmetric part of R instead.

use crate::vec3::{M3, cross, dot};

/// R = exp(\[w\]×): the rotation by the angle ‖w‖ about w/‖w‖ (Rodrigues).
pub fn exp_so3(w: &[f64; 3]) -> M3<f64> {
    let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    let t = t2.sqrt();
    // a = sin θ / θ, b = (1 − cos θ)/θ²; series below θ = 1e-4 (error θ⁶/5040)
    let (a, b) = if t < 1e-4 {
        (
            1.0 - t2 / 6.0 + t2 * t2 / 120.0,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
        )
    } else {
        let (s, c) = t.sin_cos();
        (s / t, (1.0 - c) / t2)
    };
    let k = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            // K² = w wᵀ − θ² I
            let k2 = w[i] * w[j] - if i == j { t2 } else { 0.0 };
            r[i][j] = if i == j { 1.0 } else { 0.0 } + a * k[i][j] + b * k2;
        }
    }
    r
}

/// w = log(R) with ‖w‖ ∈ [0, π]: the rotation vector of a rotation matrix.
///
/// R is assumed orthonormal (to round-off). At exactly a half turn the sign
/// of w is arbitrary (both are correct); just below it, it is the one of the
/// skew part of R.
pub fn log_so3(r: &M3<f64>) -> [f64; 3] {
    // 2 sin θ · u = vee(R − Rᵀ), 2 cos θ = tr R − 1
    let v = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
    let s2 = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt(); // 2 sin θ
    let c2 = r[0][0] + r[1][1] + r[2][2] - 1.0; // 2 cos θ
    let theta = s2.atan2(c2);
    if c2 > -1.6 {
        // θ < 2.5: θ / (2 sin θ) is well conditioned; series below θ = 1e-4
        let f = if theta < 1e-4 {
            0.5 * (1.0 + theta * theta / 6.0)
        } else {
            0.5 * theta / theta.sin()
        };
        return [f * v[0], f * v[1], f * v[2]];
    }
    // Near π: u uᵀ = (R + Rᵀ − 2 cos θ I) / (2 (1 − cos θ)); take the column of
    // the largest diagonal entry (≥ 1/3), normalise, and sign it by the skew part.
    let cos = 0.5 * c2;
    let d = 2.0 * (1.0 - cos);
    let mut uu = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            uu[i][j] = (r[i][j] + r[j][i] - if i == j { 2.0 * cos } else { 0.0 }) / d;
        }
    }
    let k = if uu[0][0] >= uu[1][1] && uu[0][0] >= uu[2][2] {
        0
    } else if uu[1][1] >= uu[2][2] {
        1
    } else {
        2
    };
    let norm = (uu[k][0] * uu[k][0] + uu[k][1] * uu[k][1] + uu[k][2] * uu[k][2]).sqrt();
    let mut u = [uu[k][0] / norm, uu[k][1] / norm, uu[k][2] / norm];
    if u[0] * v[0] + u[1] * v[1] + u[2] * v[2] < 0.0 {
        u = [-u[0], -u[1], -u[2]];
    }
    [theta * u[0], theta * u[1], theta * u[2]]
}

/// The body angular velocity and acceleration of R(t) = exp(\[s(t)\]×)
/// from s, ṡ and s̈: ω_b = J_r(s) ṡ and ω̇_b = J_r(s) s̈ + (d/dt J_r(s)) ṡ,
/// with the right Jacobian J_r(s) = I − a \[s\]× + b \[s\]×², a = (1 − cos θ)/θ²,
/// b = (θ − sin θ)/θ³, θ = ‖s‖ (Taylor series in θ² below θ = 0.05).
/// A rotation R₀·exp(\[s\]×) has the same body rates; its angular velocity
/// in the base frame is R ω_b, its angular acceleration R ω̇_b.
pub fn exp_so3_rates(s: &[f64; 3], sd: &[f64; 3], sdd: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let u = dot(s, s);
    // a(u), b(u) and their derivatives in u = θ²
    let (a, b, da, db) = if u < 0.0025 {
        (
            0.5 - u / 24.0 + u * u / 720.0 - u * u * u / 40320.0,
            1.0 / 6.0 - u / 120.0 + u * u / 5040.0 - u * u * u / 362880.0,
            -1.0 / 24.0 + u / 360.0 - u * u / 13440.0,
            -1.0 / 120.0 + u / 2520.0 - u * u / 120960.0,
        )
    } else {
        let t = u.sqrt();
        let (sn, cs) = t.sin_cos();
        let a = (1.0 - cs) / u;
        let b = (t - sn) / (u * t);
        // d/du = (d/dθ) / (2θ)
        let da_dt = (t * sn - 2.0 * (1.0 - cs)) / (u * t);
        let db_dt = ((1.0 - cs) * t - 3.0 * (t - sn)) / (u * u);
        (a, b, da_dt / (2.0 * t), db_dt / (2.0 * t))
    };
    // J_r v = v − a s × v + b s × (s × v)
    let jr = |v: &[f64; 3]| {
        let sv = cross(s, v);
        let ssv = cross(s, &sv);
        [
            v[0] - a * sv[0] + b * ssv[0],
            v[1] - a * sv[1] + b * ssv[1],
            v[2] - a * sv[2] + b * ssv[2],
        ]
    };
    let w = jr(sd);
    // (d/dt J_r) ṡ = −ȧ s × ṡ − a ṡ × ṡ + ḃ s × (s × ṡ) + b (ṡ × (s × ṡ) + s × (ṡ × ṡ)),
    // ṡ × ṡ = 0, u̇ = 2 s·ṡ
    let ud = 2.0 * dot(s, sd);
    let ssd = cross(s, sd);
    let s_ssd = cross(s, &ssd);
    let sd_ssd = cross(sd, &ssd);
    let j = jr(sdd);
    let mut wd = [0.0; 3];
    for k in 0..3 {
        wd[k] = j[k] - da * ud * ssd[k] + db * ud * s_ssd[k] + b * sd_ssd[k];
    }
    (w, wd)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64; 3], b: &[f64; 3], tol: f64) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() <= tol)
    }

    #[test]
    fn log_inverts_exp_from_zero_to_a_half_turn() {
        let dirs: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.3, -0.5, 0.8], [-0.2, 0.1, -0.9]];
        for d in dirs {
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            for t in [
                0.0,
                1e-12,
                1e-6,
                1e-4,
                0.3,
                2.0,
                2.5,
                3.0,
                std::f64::consts::PI - 1e-6,
                std::f64::consts::PI - 1e-10,
            ] {
                let w = [t * d[0] / n, t * d[1] / n, t * d[2] / n];
                let back = log_so3(&exp_so3(&w));
                assert!(close(&back, &w, 1e-9), "θ = {t}: {back:?} vs {w:?}");
            }
        }
    }

    #[test]
    fn a_half_turn_has_norm_pi_and_the_right_axis() {
        let w = [0.0, std::f64::consts::PI, 0.0];
        let back = log_so3(&exp_so3(&w));
        assert!((back[1].abs() - std::f64::consts::PI).abs() < 1e-12);
        assert!(back[0].abs() < 1e-12 && back[2].abs() < 1e-12);
    }

    #[test]
    fn exp_is_orthonormal() {
        let r = exp_so3(&[0.4, -1.1, 2.0]);
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
            }
        }
    }
}
