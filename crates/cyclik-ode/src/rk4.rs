//! Classical 4th-order Runge–Kutta with a fixed number of equal steps.

use crate::system::eval;
use crate::work::Work;
use crate::{Observer, OdeError, Stats, StepView, System};

/// `steps` equal RK4 steps from (t0, y) to t1; no error control, no dense output.
pub(crate) fn integrate<S: System + ?Sized, O: Observer + ?Sized>(
    w: &mut Work,
    sys: &mut S,
    t0: f64,
    y: &mut [f64],
    t1: f64,
    steps: usize,
    obs: &mut O,
) -> Result<Stats, OdeError<S::Stop>> {
    if steps == 0 {
        return Err(OdeError::BadOption {
            what: "steps",
            value: 0.0,
        });
    }
    let n = w.dim;
    let h = (t1 - t0) / steps as f64;
    let mut stats = Stats::default();
    let (k, tmp, ynew) = (&mut w.k, &mut w.y_tmp, &mut w.y_new);
    let (k1, rest) = k.split_at_mut(n);
    let (k2, rest) = rest.split_at_mut(n);
    let (k3, k4) = rest.split_at_mut(n);
    for s in 0..steps {
        let t = t0 + s as f64 * h;
        eval(sys, t, y, k1)?;
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        eval(sys, t + 0.5 * h, tmp, k2)?;
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        eval(sys, t + 0.5 * h, tmp, k3)?;
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        eval(sys, t + h, tmp, k4)?;
        for i in 0..n {
            ynew[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        stats.evaluations += 4;
        if ynew.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NonFinite { t });
        }
        let t_new = if s + 1 == steps { t1 } else { t + h };
        obs.step(&StepView {
            t_old: t,
            t: t_new,
            y_old: y,
            y: ynew,
            dense: None,
        });
        y.copy_from_slice(ynew);
        stats.accepted += 1;
    }
    Ok(stats)
}
