//! [`Integrator`]: the stage buffers of one method for one dimension, and the
//! entry point [`Integrator::integrate`] that checks the problem and hands it
//! to the method.

use crate::adaptive::{self, Pair};
use crate::sizes::{names, sized};
use crate::work::Work;
use crate::{Method, Observer, OdeError, Options, Stats, System};

/// Stage storage of one method for one dimension, reusable across solves.
pub struct Integrator {
    method: Method,
    pub(crate) w: Work,
}

impl Integrator {
    /// Buffers for `method` on systems of dimension `dim`.
    pub fn new(method: Method, dim: usize) -> Self {
        // (stages, dense-output rows), dense stages included
        let (stages, rows) = match method {
            Method::Rk4 { .. } => (4, 0),
            Method::Dopri5 => (7, 4),
            Method::Dop853 => (16, 7),
            Method::Vern7 => (
                crate::verner::VERN7.total_stages(),
                crate::verner::VERN7.rows(),
            ),
            Method::Vern9 => (
                crate::verner::VERN9.total_stages(),
                crate::verner::VERN9.rows(),
            ),
        };
        Self {
            method,
            w: Work {
                dim,
                k: vec![0.0; stages * dim],
                y_new: vec![0.0; dim],
                y_tmp: vec![0.0; dim],
                scale: vec![0.0; dim],
                dense: vec![0.0; rows * dim],
            },
        }
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Integrates from (t0, y) to t1 (t1 > t0), overwriting `y` with y(t1).
    ///
    /// On error `y` holds the last accepted state, and the error says when.
    pub fn integrate<S: System + ?Sized, O: Observer + ?Sized>(
        &mut self,
        sys: &mut S,
        t0: f64,
        y: &mut [f64],
        t1: f64,
        opts: &Options,
        obs: &mut O,
    ) -> Result<Stats, OdeError<S::Stop>> {
        let dim = self.w.dim;
        if y.len() != dim {
            return Err(OdeError::BadProblem {
                what: "state length differs from the integrator's dimension",
            });
        }
        if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
            return Err(OdeError::BadProblem {
                what: "the interval must be finite with t1 > t0",
            });
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let w = &mut self.w;
        // the observer behind one virtual call per accepted step, so that
        // the drivers are compiled once per system, not once per observer
        let mut obs = obs;
        let obs: &mut dyn Observer = &mut obs;
        match self.method {
            Method::Rk4 { steps } => crate::rk4::integrate(w, sys, t0, y, t1, steps, obs),
            Method::Dopri5 => run(&crate::dopri5::Dopri5, w, sys, t0, y, t1, opts, obs),
            Method::Dop853 => run(&crate::dop853::Dop853, w, sys, t0, y, t1, opts, obs),
            Method::Vern7 => run(&crate::verner::VERN7, w, sys, t0, y, t1, opts, obs),
            Method::Vern9 => run(&crate::verner::VERN9, w, sys, t0, y, t1, opts, obs),
        }
    }
}

/// Validates the options, then runs the adaptive driver with `pair`: the
/// copy compiled for the state's length when the system names it
/// ([`System::SIZES`]), else the one sized at run time.
fn run<P: Pair, S: System + ?Sized>(
    pair: &P,
    w: &mut Work,
    sys: &mut S,
    t0: f64,
    y: &mut [f64],
    t1: f64,
    opts: &Options,
    obs: &mut dyn Observer,
) -> Result<Stats, OdeError<S::Stop>> {
    opts.validate(w.dim)?;
    if const { !S::SIZES.is_empty() } {
        sized!(D => names(S::SIZES, D), w.dim,
            adaptive::integrate::<D, P, S, dyn Observer>(pair, w, sys, t0, y, t1, opts, obs));
    }
    adaptive::integrate::<0, P, S, dyn Observer>(pair, w, sys, t0, y, t1, opts, obs)
}
