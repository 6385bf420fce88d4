//! The tasks in space: the 3-D ellipse (and the circle as its equal-axes
//! case) and the closed spline through x,y,z waypoints.

use cyclik_periodic::{Circle3, Ellipse, Ellipse3, PeriodicError, Spline, Spline3, Task};

const EPS: f64 = f64::EPSILON;

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Normals: ẑ, −ẑ (the x̂ fallback for u), a tilted one, x̂, and one within
/// 1e-6 of ẑ (the fallback too).
const NORMALS: [[f64; 3]; 5] = [
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -2.0],
    [1.0, -2.0, 0.5],
    [3.0, 0.0, 0.0],
    [1e-8, 0.0, 1.0],
];

#[test]
fn ellipse3_derivatives_match_central_differences() {
    let (c, a, b, period) = ([0.4, -0.1, 0.45], 0.08, 0.03, 1.3);
    let w = std::f64::consts::TAU / period;
    let h = 1e-5;
    // central differences: truncation h²/6 · |third derivative|, round-off
    // about 2ε|f|/h; 10× both
    let scale = c.iter().map(|v: &f64| v.abs()).sum::<f64>() + a + b;
    let tol_v = 10.0 * (h * h / 6.0 * w.powi(3) * a.max(b) + 2.0 * EPS * scale / h);
    let tol_a = 10.0 * (h * h / 6.0 * w.powi(4) * a.max(b) + 2.0 * EPS * w * (a + b) / h);
    for n in NORMALS {
        let e = Ellipse3::new(c, a, b, n, period).unwrap();
        for k in 0..13 {
            let t = k as f64 * 0.1 - 0.05;
            let (_, v, acc) = e.eval(t);
            let (xp, vp, _) = e.eval(t + h);
            let (xm, vm, _) = e.eval(t - h);
            for d in 0..3 {
                let fd_v = (xp[d] - xm[d]) / (2.0 * h);
                let fd_a = (vp[d] - vm[d]) / (2.0 * h);
                assert!(
                    (fd_v - v[d]).abs() < tol_v,
                    "n {n:?} t {t} d {d}: v {} vs {fd_v}",
                    v[d]
                );
                assert!(
                    (fd_a - acc[d]).abs() < tol_a,
                    "n {n:?} t {t} d {d}: a {} vs {fd_a}",
                    acc[d]
                );
            }
            // only the three coordinates of a position task
            assert!(v[3..].iter().chain(&acc[3..]).all(|x| *x == 0.0));
        }
    }
}

#[test]
fn ellipse3_is_the_ellipse_of_its_plane() {
    let (c, a, b) = ([0.4, -0.1, 0.45], 0.08, 0.03);
    for n in NORMALS {
        let e = Ellipse3::new(c, a, b, n, 1.0).unwrap();
        let len = dot(&n, &n).sqrt();
        let nh = [n[0] / len, n[1] / len, n[2] / len];
        let (u, v) = e.axes();
        // u, v orthonormal, u horizontal, v ⟂ n̂
        for (x, y, want) in [(u, u, 1.0), (v, v, 1.0), (u, v, 0.0), (v, nh, 0.0)] {
            assert!((dot(&x, &y) - want).abs() < 4.0 * EPS, "n {n:?}");
        }
        assert_eq!(u[2], 0.0);
        // u ⟂ n̂ too, but where ‖ẑ × n̂‖ < 1e-6 and u falls back to x̂
        // (docs/SPATIAL.md): there the plane of u, v tilts from n̂'s by under 1e-6
        let fallback = nh[0].hypot(nh[1]) < 1e-6;
        let tilt = if fallback { 1e-6 } else { 4.0 * EPS };
        assert!(dot(&u, &nh).abs() < tilt, "n {n:?}");
        let nuv = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        assert_eq!(e.start(), e.eval(0.0).0[..3]);
        for k in 0..20 {
            let (x, _, _) = e.eval(k as f64 / 20.0);
            let r = [x[0] - c[0], x[1] - c[1], x[2] - c[2]];
            assert!(dot(&r, &nuv).abs() < 8.0 * EPS, "off the plane: {n:?}");
            let q = (dot(&r, &u) / a).powi(2) + (dot(&r, &v) / b).powi(2);
            assert!((q - 1.0).abs() < 1e-13, "off the ellipse: {q}");
        }
        // t = 0 at c − A u, a quarter period later at c − B v
        let (x, _, _) = e.eval(0.25);
        for d in 0..3 {
            assert!((x[d] - (c[d] - b * v[d])).abs() < 4.0 * EPS);
        }
    }
}

#[test]
fn equal_semi_axes_reproduce_circle3_exactly() {
    for n in NORMALS {
        let c3 = Circle3::new([0.4, 0.0, 0.45], 0.05, n, 0.8).unwrap();
        let e3 = Ellipse3::new([0.4, 0.0, 0.45], 0.05, 0.05, n, 0.8).unwrap();
        assert_eq!(c3.axes(), e3.axes());
        assert_eq!(c3.start(), e3.start());
        for k in 0..50 {
            let t = k as f64 * 0.0371 - 0.3;
            assert_eq!(c3.eval(t), e3.eval(t), "n {n:?} t {t}");
        }
    }
}

#[test]
fn in_the_xy_plane_it_is_the_planar_ellipse_lifted() {
    let e3 = Ellipse3::new([6.0, 0.5, 0.3], 1.0, 0.6, [0.0, 0.0, 1.0], 1.0).unwrap();
    let e2 = Ellipse::new([6.0, 0.5], 1.0, 0.6, 1.0).unwrap();
    for k in 0..40 {
        let t = k as f64 / 40.0;
        let (x3, v3, a3) = e3.eval(t);
        let (x2, v2, a2) = e2.eval(t);
        for d in 0..2 {
            // the same products in another order: a few ulps
            assert!((x3[d] - x2[d]).abs() <= 8.0 * EPS * 7.0);
            assert!((v3[d] - v2[d]).abs() <= 8.0 * EPS * 7.0);
            assert!((a3[d] - a2[d]).abs() <= 8.0 * EPS * 50.0);
        }
        assert_eq!((x3[2], v3[2], a3[2]), (0.3, 0.0, 0.0));
    }
}

#[test]
fn bad_ellipse3_input_is_refused() {
    let bad = |r: Result<Ellipse3, PeriodicError>| {
        assert!(matches!(r, Err(PeriodicError::BadValue { .. })), "{r:?}")
    };
    bad(Ellipse3::new([0.0; 3], 0.0, 1.0, [0.0, 0.0, 1.0], 1.0));
    bad(Ellipse3::new([0.0; 3], 1.0, -1.0, [0.0, 0.0, 1.0], 1.0));
    bad(Ellipse3::new([0.0; 3], 1.0, 1.0, [0.0, 0.0, 0.0], 1.0));
    bad(Ellipse3::new([0.0; 3], 1.0, 1.0, [0.0, f64::NAN, 1.0], 1.0));
    bad(Ellipse3::new(
        [f64::INFINITY, 0.0, 0.0],
        1.0,
        1.0,
        [0.0, 0.0, 1.0],
        1.0,
    ));
    bad(Ellipse3::new([0.0; 3], 1.0, 1.0, [0.0, 0.0, 1.0], 0.0));
}

/// A closed loop in space, not planar.
const PTS: [[f64; 3]; 6] = [
    [0.35, 0.0, 0.45],
    [0.40, -0.05, 0.48],
    [0.45, -0.02, 0.50],
    [0.46, 0.04, 0.46],
    [0.41, 0.06, 0.42],
    [0.36, 0.03, 0.43],
];

#[test]
fn spline3_passes_its_waypoints_and_is_c2_periodic() {
    let period = 1.5;
    let sp = Spline3::new(&PTS, period).unwrap();
    assert_eq!(sp.dim(), 3);
    let n = PTS.len();
    // sizes of x, ẋ, ẍ over the loop, and the jerk (ẍ is linear on each
    // segment: its slope is the change over a segment / (T/N))
    let (mut vmax, mut amax, mut xmax): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 0..=600 {
        let (x, v, a) = sp.eval(period * k as f64 / 600.0);
        for d in 0..3 {
            xmax = xmax.max(x[d].abs());
            vmax = vmax.max(v[d].abs());
            amax = amax.max(a[d].abs());
        }
    }
    let jmax = 2.0 * amax * n as f64 / period;
    let delta = 1e-7;
    for k in 0..=n {
        let t = period * k as f64 / n as f64;
        let (x, _, _) = sp.eval(t);
        let want = PTS[k % n];
        for d in 0..3 {
            // t/T·N rounds to within a few ulps of the knot
            assert!(
                (x[d] - want[d]).abs() < 1e-13,
                "knot {k}: {} vs {}",
                x[d],
                want[d]
            );
        }
        // x, ẋ and ẍ continuous at every knot and across t = T: the jumps over
        // 2δ are at most 2δ times the next derivative (2× margin), round-off aside
        let (xl, vl, al) = sp.eval(t - delta);
        let (xr, vr, ar) = sp.eval(t + delta);
        for d in 0..3 {
            assert!((xr[d] - xl[d]).abs() < 4.0 * delta * vmax + 8.0 * EPS * xmax);
            assert!((vr[d] - vl[d]).abs() < 4.0 * delta * amax + 1e3 * EPS * vmax);
            assert!(
                (ar[d] - al[d]).abs() < 4.0 * delta * jmax + 1e3 * EPS * amax,
                "knot {k}: ẍ jumps by {}",
                ar[d] - al[d]
            );
        }
    }
    // periodic: the same x, ẋ, ẍ a period later (a few ulps of t/T)
    for k in 0..17 {
        let t = 0.093 * k as f64;
        let (x0, v0, a0) = sp.eval(t);
        let (x1, v1, a1) = sp.eval(t + period);
        for d in 0..3 {
            assert!((x0[d] - x1[d]).abs() < 1e-13);
            assert!((v0[d] - v1[d]).abs() < 1e-12);
            assert!((a0[d] - a1[d]).abs() < 1e-10);
        }
    }
}

#[test]
fn spline3_derivatives_match_central_differences() {
    let sp = Spline3::new(&PTS, 1.0).unwrap();
    let h = 1e-6;
    // inside a segment x is cubic: the central difference of x is exact but
    // for h²/6 · |x'''| ≤ h²/6 · jmax; that of ẋ (quadratic) exact but for
    // round-off
    for k in 0..30 {
        // away from the knots (at k/6) by more than h
        let t = (k as f64 + 0.37) / 30.0;
        let (_, v, a) = sp.eval(t);
        let (xp, vp, _) = sp.eval(t + h);
        let (xm, vm, _) = sp.eval(t - h);
        for d in 0..3 {
            let fd_v = (xp[d] - xm[d]) / (2.0 * h);
            let fd_a = (vp[d] - vm[d]) / (2.0 * h);
            assert!((fd_v - v[d]).abs() < 1e-7, "t {t}: {} vs {fd_v}", v[d]);
            assert!((fd_a - a[d]).abs() < 1e-5, "t {t}: {} vs {fd_a}", a[d]);
        }
    }
}

#[test]
fn spline3_in_a_plane_is_the_planar_spline_with_z_zero() {
    let planar: Vec<[f64; 2]> = PTS.iter().map(|p| [p[0], p[1]]).collect();
    let lifted: Vec<[f64; 3]> = PTS.iter().map(|p| [p[0], p[1], 0.0]).collect();
    let s2 = Spline::new(&planar, 1.0).unwrap();
    let s3 = Spline3::new(&lifted, 1.0).unwrap();
    for k in 0..100 {
        let t = k as f64 / 100.0;
        let (x2, v2, a2) = s2.eval(t);
        let (x3, v3, a3) = s3.eval(t);
        assert_eq!(
            (&x2[..2], &v2[..2], &a2[..2]),
            (&x3[..2], &v3[..2], &a3[..2])
        );
        assert_eq!((x3[2], v3[2], a3[2]), (0.0, 0.0, 0.0));
    }
}

#[test]
fn bad_3d_waypoints_are_refused() {
    assert!(matches!(
        Spline3::new(&PTS[..2], 1.0),
        Err(PeriodicError::BadCount { value: 2, .. })
    ));
    let mut rep = PTS;
    rep[3] = rep[2];
    assert_eq!(
        Spline3::new(&rep, 1.0),
        Err(PeriodicError::RepeatedWaypoint { index: 4 })
    );
    // equal in x and y but not z: distinct
    let mut z = PTS;
    z[3] = [z[2][0], z[2][1], 0.9];
    assert!(Spline3::new(&z, 1.0).is_ok());
    let mut nan = PTS;
    nan[1][2] = f64::NAN;
    assert!(matches!(
        Spline3::new(&nan, 1.0),
        Err(PeriodicError::BadValue { .. })
    ));
}
