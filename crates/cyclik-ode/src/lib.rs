//! Explicit Runge–Kutta integrators for the shooting method of cyclik.
//!
//! Three methods, written out here rather than taken from a crate because the
//! shooting loop calls them tens of thousands of times per sweep and they must
//! be exactly as cheap as the equations: fixed-step classical [`Method::Rk4`],
//! and the adaptive Dormand–Prince pairs [`Method::Dopri5`] (5(4), with Shampine's
//! 4th-order dense output) and [`Method::Dop853`] (8(5,3), Hairer's combined
//! error estimate and 7th-order dense output). Step control follows Hairer,
//! Nørsett and Wanner, *Solving ODE I*, §II.4: a mixed error scale
//! `atol + rtol·max(|y|, |y_new|)`, an RMS norm, a safety factor and bounded step
//! factors, Hairer's initial-step heuristic, FSAL.
//!
//! A system writes its derivative into the caller's buffer
//! ([`System::rhs`]); the integrator holds its stage buffers in an [`Integrator`]
//! that can be reused for the next solve, so the step loop allocates nothing.
//! An [`Observer`] sees every accepted step, with the continuous extension when
//! it asks for one; [`Sampler`] uses that to sample at requested times.
//!
//! ```
//! use cyclik_ode::{Integrator, Method, Options, NoObserver};
//! // y' = -y, y(0) = 1.
//! let mut sys = |_t: f64, y: &[f64], dy: &mut [f64]| dy[0] = -y[0];
//! let mut y = [1.0];
//! let mut int = Integrator::new(Method::Dop853, 1);
//! let stats = int.integrate(&mut sys, 0.0, &mut y, 1.0, &Options::tol(1e-10), &mut NoObserver).unwrap();
//! assert!((y[0] - (-1.0f64).exp()).abs() < 1e-9);
//! assert!(stats.evaluations > 0);
//! ```
//!
//! Failures are typed ([`OdeError`]) and carry the time reached: the step size
//! underflows, the step budget is exhausted, or the state or its derivative stops
//! being finite. Nothing loops forever and no NaN is handed back silently.
//!
//! Architecture invariant: this crate knows nothing of robots; it integrates
//! y' = f(t, y).
#![deny(missing_docs)]

mod dop853_tableau;

use thiserror::Error;

/// What a right-hand side says besides the derivative it wrote: go on, or
/// stop the integration with a reason of the system's own type.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub enum Flow<S> {
    /// the derivative is written; integrate on
    Continue,
    /// the derivative could not be evaluated here: stop, for this reason
    Stop(S),
}

/// A first-order system y' = f(t, y).
///
/// A system writes its derivative into the caller's buffer and may stop the
/// integration with a typed reason ([`Flow::Stop`]); the integrator then
/// returns [`OdeError::Stopped`] with the time of that evaluation and the
/// reason. Nothing is signalled by NaN.
pub trait System {
    /// Why this system may stop an integration
    /// ([`std::convert::Infallible`] when it never does).
    type Stop;
    /// Writes f(t, y) into `dy` (same length as `y`), or says why it cannot.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<Self::Stop>;
}

/// A closure `|t, y, dy|` is a system that never stops.
impl<F: FnMut(f64, &[f64], &mut [f64]) + ?Sized> System for F {
    type Stop = std::convert::Infallible;
    #[inline]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<Self::Stop> {
        self(t, y, dy);
        Flow::Continue
    }
}

/// Evaluates `sys` and turns a stop into [`OdeError::Stopped`].
#[inline(always)]
fn eval<S: System + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &[f64],
    dy: &mut [f64],
) -> Result<(), OdeError<S::Stop>> {
    match sys.rhs(t, y, dy) {
        Flow::Continue => Ok(()),
        Flow::Stop(reason) => Err(OdeError::Stopped { t, reason }),
    }
}

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Classical 4th-order Runge–Kutta with a fixed number of equal steps.
    Rk4 {
        /// number of steps over the interval
        steps: usize,
    },
    /// Dormand–Prince 5(4), adaptive.
    Dopri5,
    /// Dormand–Prince 8(5,3), adaptive.
    Dop853,
}

/// Absolute tolerance: one for all components, or one per component.
#[derive(Clone, Debug, PartialEq)]
pub enum Atol {
    /// the same for every component
    Scalar(f64),
    /// one per component
    PerComponent(Vec<f64>),
}

impl Atol {
    #[inline]
    fn get(&self, i: usize) -> f64 {
        match self {
            Atol::Scalar(a) => *a,
            Atol::PerComponent(v) => v[i],
        }
    }
}

/// Step-control options of the adaptive methods.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// relative tolerance
    pub rtol: f64,
    /// absolute tolerance
    pub atol: Atol,
    /// safety factor on the optimal step (0.9)
    pub safety: f64,
    /// smallest step-size factor; `None` for Hairer's default of the method
    /// (DOPRI5 0.2, DOP853 1/3, as in dopri5.f and dop853.f)
    pub min_factor: Option<f64>,
    /// largest step-size factor; `None` for Hairer's default of the method
    /// (DOPRI5 10, DOP853 6)
    pub max_factor: Option<f64>,
    /// largest step size (∞)
    pub max_step: f64,
    /// first step; `None` for Hairer's heuristic
    pub first_step: Option<f64>,
    /// largest number of attempted steps before [`OdeError::StepBudget`]
    pub max_steps: usize,
}

impl Options {
    /// rtol = atol = `tol`, the other options at their defaults.
    pub fn tol(tol: f64) -> Self {
        Self {
            rtol: tol,
            atol: Atol::Scalar(tol),
            safety: 0.9,
            min_factor: None,
            max_factor: None,
            max_step: f64::INFINITY,
            first_step: None,
            max_steps: 100_000,
        }
    }

    fn validate<S>(&self, dim: usize) -> Result<(), OdeError<S>> {
        let bad = |what: &'static str, value: f64| Err(OdeError::BadOption { what, value });
        if !(self.rtol.is_finite() && self.rtol > 0.0) {
            return bad("rtol", self.rtol);
        }
        match &self.atol {
            Atol::Scalar(a) if !(a.is_finite() && *a >= 0.0) => return bad("atol", *a),
            Atol::PerComponent(v) => {
                if v.len() != dim {
                    return bad("atol length", v.len() as f64);
                }
                if let Some(a) = v.iter().find(|a| !(a.is_finite() && **a >= 0.0)) {
                    return bad("atol", *a);
                }
            }
            _ => {}
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return bad("safety", self.safety);
        }
        if let Some(f) = self.min_factor
            && !(f > 0.0 && f < 1.0)
        {
            return bad("min_factor", f);
        }
        if let Some(f) = self.max_factor
            && !(f > 1.0 && f.is_finite())
        {
            return bad("max_factor", f);
        }
        if !(self.max_step > 0.0) {
            return bad("max_step", self.max_step);
        }
        if let Some(h) = self.first_step
            && !(h > 0.0 && h.is_finite())
        {
            return bad("first_step", h);
        }
        Ok(())
    }
}

/// Work done by one solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// right-hand-side evaluations (dense-output stages included)
    pub evaluations: usize,
    /// accepted steps
    pub accepted: usize,
    /// rejected steps
    pub rejected: usize,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Self) {
        self.evaluations += o.evaluations;
        self.accepted += o.accepted;
        self.rejected += o.rejected;
    }
}

/// Why a solve failed. Each variant carries the time reached; `S` is the
/// reason type of the system ([`System::Stop`]).
#[derive(Error, Debug, Clone, PartialEq)]
pub enum OdeError<S = std::convert::Infallible> {
    /// The system stopped the integration ([`Flow::Stop`]).
    #[error("the system stopped at t = {t}: {reason}")]
    Stopped {
        /// time of the evaluation that stopped
        t: f64,
        /// the system's reason
        reason: S,
    },
    /// The step size fell below 10 ulp of t.
    #[error("step size underflow at t = {t} (h = {h:e})")]
    StepSizeUnderflow {
        /// time reached
        t: f64,
        /// the step that was too small
        h: f64,
    },
    /// More steps were attempted than [`Options::max_steps`].
    #[error("step budget of {max_steps} exceeded at t = {t}")]
    StepBudget {
        /// time reached
        t: f64,
        /// the budget
        max_steps: usize,
    },
    /// The state or its derivative is NaN or infinite.
    #[error("the solution is not finite at t = {t}")]
    NonFinite {
        /// time reached
        t: f64,
    },
    /// An option out of range.
    #[error("integrator option {what} = {value} is out of range")]
    BadOption {
        /// which option
        what: &'static str,
        /// its value
        value: f64,
    },
    /// The initial state, interval or buffer is unusable.
    #[error("bad initial value problem: {what}")]
    BadProblem {
        /// what is wrong
        what: &'static str,
    },
}

/// One accepted step, as an [`Observer`] sees it.
pub struct StepView<'a> {
    /// start of the step
    pub t_old: f64,
    /// end of the step
    pub t: f64,
    /// state at `t_old`
    pub y_old: &'a [f64],
    /// state at `t`
    pub y: &'a [f64],
    dense: Option<DenseRef<'a>>,
}

enum DenseRef<'a> {
    /// Dopri5: y_old + h Σ_j q_j θ^(j+1) with q (dim×5... stored row per power)
    Poly4 { q: &'a [f64], h: f64 },
    /// Dop853: Hairer's nested form with 7 coefficient rows
    Dop853 { f: &'a [f64] },
}

impl StepView<'_> {
    /// Whether [`StepView::interpolate`] is available (the observer asked for it
    /// and the method has a continuous extension).
    pub fn has_dense(&self) -> bool {
        self.dense.is_some()
    }

    /// The continuous extension at `t` in [t_old, t], written into `out`.
    /// Returns false (and leaves `out` alone) when there is no dense output.
    pub fn interpolate(&self, t: f64, out: &mut [f64]) -> bool {
        let n = self.y.len();
        let h = self.t - self.t_old;
        let x = if h != 0.0 { (t - self.t_old) / h } else { 1.0 };
        match &self.dense {
            None => return false,
            Some(DenseRef::Poly4 { q, h }) => {
                for i in 0..n {
                    // Horner in θ: θ (q0 + θ (q1 + θ (q2 + θ q3)))
                    let mut acc = 0.0;
                    for p in (0..4).rev() {
                        acc = acc * x + q[p * n + i];
                    }
                    out[i] = self.y_old[i] + h * x * acc;
                }
            }
            Some(DenseRef::Dop853 { f }) => {
                // y_old + x(F0 + (1−x)(F1 + x(F2 + (1−x)(F3 + …))))
                let rows = 7;
                for i in 0..n {
                    let mut acc = 0.0;
                    for r in (0..rows).rev() {
                        acc += f[r * n + i];
                        acc *= if r % 2 == 0 { x } else { 1.0 - x };
                    }
                    out[i] = self.y_old[i] + acc;
                }
            }
        }
        true
    }
}

/// Sees every accepted step.
pub trait Observer {
    /// Whether the observer needs the continuous extension (it costs DOP853
    /// three extra evaluations per step).
    fn wants_dense(&self) -> bool {
        false
    }
    /// Called after each accepted step.
    fn step(&mut self, step: &StepView<'_>);
}

/// An observer that observes nothing: the cheapest.
pub struct NoObserver;

impl Observer for NoObserver {
    fn step(&mut self, _: &StepView<'_>) {}
}

/// Samples the solution at requested times (sorted ascending, within the
/// interval) from the dense output.
#[derive(Clone, Debug, Default)]
pub struct Sampler {
    times: Vec<f64>,
    next: usize,
    /// `values[k]` is the state at `times[k]`
    pub values: Vec<Vec<f64>>,
}

impl Sampler {
    /// A sampler for the given (ascending) times.
    pub fn new(times: Vec<f64>) -> Self {
        Self {
            values: Vec::with_capacity(times.len()),
            times,
            next: 0,
        }
    }
    /// The requested times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }
}

impl Observer for Sampler {
    fn wants_dense(&self) -> bool {
        true
    }
    fn step(&mut self, s: &StepView<'_>) {
        let (lo, hi) = (s.t_old.min(s.t), s.t_old.max(s.t));
        while self.next < self.times.len() {
            let t = self.times[self.next];
            if t > hi {
                break; // a later step's
            }
            let mut v = vec![0.0; s.y.len()];
            if t < lo || !s.interpolate(t, &mut v) {
                // before the interval, or no dense output: nearest end point
                v.copy_from_slice(if (t - s.t_old).abs() < (t - s.t).abs() {
                    s.y_old
                } else {
                    s.y
                });
            }
            self.values.push(v);
            self.next += 1;
        }
    }
}

/// Several observers at once.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn wants_dense(&self) -> bool {
        self.0.wants_dense() || self.1.wants_dense()
    }
    fn step(&mut self, s: &StepView<'_>) {
        self.0.step(s);
        self.1.step(s);
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn wants_dense(&self) -> bool {
        (**self).wants_dense()
    }
    fn step(&mut self, s: &StepView<'_>) {
        (**self).step(s)
    }
}

/// Stage storage of one method for one dimension, reusable across solves.
pub struct Integrator {
    method: Method,
    dim: usize,
    k: Vec<f64>,     // stages, row s at k[s*dim..]
    y_new: Vec<f64>, // candidate state
    y_tmp: Vec<f64>, // stage argument
    scale: Vec<f64>,
    dense: Vec<f64>, // dense-output coefficients
}

const DOPRI5_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DOPRI5_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // the weights b: stage 6 is the FSAL evaluation at the new point
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b − b̂ of DOPRI5 (7 stages, the last being FSAL).
const DOPRI5_E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Shampine's 4th-order continuous extension of DOPRI5: y(t_old + θh) =
/// y_old + h Σ_s K_s Σ_p P[s][p] θ^(p+1).
const DOPRI5_P: [[f64; 4]; 7] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [
        0.0,
        -1754552775.0 / 470086768.0,
        14199869525.0 / 1410260304.0,
        -10690763975.0 / 1880347072.0,
    ],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [
        0.0,
        -282668133.0 / 205662961.0,
        2019193451.0 / 616988883.0,
        -1453857185.0 / 822651844.0,
    ],
    [
        0.0,
        40617522.0 / 29380423.0,
        -110615467.0 / 29380423.0,
        69997945.0 / 29380423.0,
    ],
];

impl Integrator {
    /// Buffers for `method` on systems of dimension `dim`.
    pub fn new(method: Method, dim: usize) -> Self {
        let stages = match method {
            Method::Rk4 { .. } => 4,
            Method::Dopri5 => 7,
            Method::Dop853 => 16,
        };
        Self {
            method,
            dim,
            k: vec![0.0; stages * dim],
            y_new: vec![0.0; dim],
            y_tmp: vec![0.0; dim],
            scale: vec![0.0; dim],
            dense: vec![0.0; 7 * dim],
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
        if y.len() != self.dim {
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
        match self.method {
            Method::Rk4 { steps } => self.rk4(sys, t0, y, t1, steps, obs),
            Method::Dopri5 | Method::Dop853 => {
                opts.validate(self.dim)?;
                self.adaptive(sys, t0, y, t1, opts, obs)
            }
        }
    }

    fn rk4<S: System + ?Sized, O: Observer + ?Sized>(
        &mut self,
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
        let n = self.dim;
        let h = (t1 - t0) / steps as f64;
        let mut stats = Stats::default();
        let (k, tmp, ynew) = (&mut self.k, &mut self.y_tmp, &mut self.y_new);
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

    /// Hairer's initial step (Solving ODE I, §II.4), `f0` = f(t0, y0).
    fn initial_step<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t0: f64,
        y: &[f64],
        t1: f64,
        opts: &Options,
        order: f64,
        stats: &mut Stats,
    ) -> Result<f64, OdeError<S::Stop>> {
        let n = self.dim;
        let span = t1 - t0;
        let (f0, rest) = self.k.split_at_mut(n);
        let f1 = &mut rest[..n];
        let rms =
            |v: &mut dyn Iterator<Item = f64>| (v.map(|x| x * x).sum::<f64>() / n as f64).sqrt();
        for i in 0..n {
            self.scale[i] = opts.atol.get(i) + y[i].abs() * opts.rtol;
        }
        let sc = &self.scale;
        let d0 = rms(&mut (0..n).map(|i| y[i] / sc[i]));
        let d1 = rms(&mut (0..n).map(|i| f0[i] / sc[i]));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(span);
        for i in 0..n {
            self.y_tmp[i] = y[i] + h0 * f0[i];
        }
        eval(sys, t0 + h0, &self.y_tmp, f1)?;
        stats.evaluations += 1;
        let d2 = rms(&mut (0..n).map(|i| (f1[i] - f0[i]) / sc[i])) / h0;
        let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / (order + 1.0))
        };
        let h = (100.0 * h0).min(h1).min(span).min(opts.max_step);
        Ok(if h.is_finite() && h > 0.0 {
            h
        } else {
            span.min(opts.max_step)
        })
    }

    fn adaptive<S: System + ?Sized, O: Observer + ?Sized>(
        &mut self,
        sys: &mut S,
        t0: f64,
        y: &mut [f64],
        t1: f64,
        opts: &Options,
        obs: &mut O,
    ) -> Result<Stats, OdeError<S::Stop>> {
        let n = self.dim;
        let dop853 = matches!(self.method, Method::Dop853);
        // error-estimator order q: the step factor goes as err^(−1/(q+1))
        let (stages, err_order) = if dop853 { (12, 7.0) } else { (6, 4.0) };
        let exponent = -1.0 / (err_order + 1.0);
        let (min_factor, max_factor) = if dop853 {
            (1.0 / 3.0, 6.0)
        } else {
            (0.2, 10.0)
        };
        let min_factor = opts.min_factor.unwrap_or(min_factor);
        let max_factor = opts.max_factor.unwrap_or(max_factor);
        let want_dense = obs.wants_dense();
        let mut stats = Stats::default();

        eval(sys, t0, y, &mut self.k[..n])?;
        stats.evaluations += 1;
        if self.k[..n].iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NonFinite { t: t0 });
        }
        let mut h = match opts.first_step {
            Some(h) => h.min(t1 - t0),
            None => self.initial_step(sys, t0, y, t1, opts, err_order, &mut stats)?,
        };
        let mut t = t0;
        let mut attempts = 0usize;
        let mut last_nan = false;
        while t < t1 {
            let min_step = 10.0 * (t.next_up() - t);
            let mut rejected = false;
            loop {
                attempts += 1;
                if attempts > opts.max_steps {
                    return Err(OdeError::StepBudget {
                        t,
                        max_steps: opts.max_steps,
                    });
                }
                if h < min_step {
                    return Err(if last_nan {
                        OdeError::NonFinite { t }
                    } else {
                        OdeError::StepSizeUnderflow { t, h }
                    });
                }
                let mut t_new = t + h;
                if t_new > t1 {
                    t_new = t1;
                }
                let hh = t_new - t;
                // stages 1..stages, then the new point and its derivative (FSAL)
                for s in 1..=stages {
                    let (cs, arow): (f64, &[f64]) = if dop853 {
                        (dop853_tableau::C[s], &dop853_tableau::A[s][..s])
                    } else {
                        (DOPRI5_C[s], &DOPRI5_A[s][..s])
                    };
                    // y + h Σ_j a_sj k_j, component by component (no copy)
                    let (done, rest) = self.k.split_at_mut(s * n);
                    let target: &mut [f64] = if s == stages {
                        &mut self.y_new[..n]
                    } else {
                        &mut self.y_tmp[..n]
                    };
                    for i in 0..n {
                        let mut acc = 0.0;
                        for (j, &a) in arow.iter().enumerate() {
                            acc += a * done[j * n + i];
                        }
                        target[i] = y[i] + hh * acc;
                    }
                    eval(sys, t + cs * hh, target, &mut rest[..n])?;
                }
                stats.evaluations += stages;
                for i in 0..n {
                    self.scale[i] =
                        opts.atol.get(i) + y[i].abs().max(self.y_new[i].abs()) * opts.rtol;
                }
                let err = if dop853 {
                    self.err_dop853(hh)
                } else {
                    self.err_dopri5(hh)
                };
                last_nan = err.is_nan()
                    || self.y_new.iter().any(|v| !v.is_finite())
                    || self.k[stages * n..(stages + 1) * n]
                        .iter()
                        .any(|v| !v.is_finite());
                if !last_nan && err < 1.0 {
                    let mut factor = if err == 0.0 {
                        max_factor
                    } else {
                        max_factor.min(opts.safety * err.powf(exponent))
                    };
                    if rejected {
                        factor = factor.min(1.0);
                    }
                    stats.accepted += 1;
                    if want_dense {
                        self.build_dense(sys, t, y, hh, &mut stats)?;
                    }
                    {
                        let dense = if !want_dense {
                            None
                        } else if dop853 {
                            Some(DenseRef::Dop853 { f: &self.dense })
                        } else {
                            Some(DenseRef::Poly4 {
                                q: &self.dense,
                                h: hh,
                            })
                        };
                        obs.step(&StepView {
                            t_old: t,
                            t: t_new,
                            y_old: y,
                            y: &self.y_new,
                            dense,
                        });
                    }
                    y.copy_from_slice(&self.y_new);
                    // FSAL: the last stage is the first of the next step
                    self.k.copy_within(stages * n..(stages + 1) * n, 0);
                    t = t_new;
                    h = (hh * factor).min(opts.max_step);
                    break;
                } else {
                    let factor = if last_nan {
                        min_factor
                    } else {
                        min_factor.max(opts.safety * err.powf(exponent))
                    };
                    h = hh * factor;
                    rejected = true;
                    stats.rejected += 1;
                }
            }
        }
        Ok(stats)
    }

    fn err_dopri5(&self, h: f64) -> f64 {
        let n = self.dim;
        let mut sum = 0.0;
        for i in 0..n {
            let mut e = 0.0;
            for (s, &w) in DOPRI5_E.iter().enumerate() {
                e += w * self.k[s * n + i];
            }
            let r = h * e / self.scale[i];
            sum += r * r;
        }
        (sum / n as f64).sqrt()
    }

    /// Hairer's combined estimate: err5² / √(err5² + 0.01 err3²), RMS-scaled.
    fn err_dop853(&self, h: f64) -> f64 {
        let n = self.dim;
        let (mut e5, mut e3) = (0.0, 0.0);
        for i in 0..n {
            let (mut a, mut b) = (0.0, 0.0);
            for s in 0..13 {
                let k = self.k[s * n + i];
                a += dop853_tableau::E5[s] * k;
                b += dop853_tableau::E3[s] * k;
            }
            let sc = self.scale[i];
            e5 += (a / sc) * (a / sc);
            e3 += (b / sc) * (b / sc);
        }
        if e5 == 0.0 && e3 == 0.0 {
            return 0.0;
        }
        h.abs() * e5 / ((e5 + 0.01 * e3) * n as f64).sqrt()
    }

    /// Continuous-extension coefficients of the step just accepted from (t, y)
    /// with size h (the new state is in y_new, its derivative in stage `stages`).
    fn build_dense<S: System + ?Sized>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        stats: &mut Stats,
    ) -> Result<(), OdeError<S::Stop>> {
        let n = self.dim;
        match self.method {
            Method::Dopri5 => {
                for p in 0..4 {
                    for i in 0..n {
                        let mut acc = 0.0;
                        for s in 0..7 {
                            acc += self.k[s * n + i] * DOPRI5_P[s][p];
                        }
                        self.dense[p * n + i] = acc;
                    }
                }
            }
            Method::Dop853 => {
                use dop853_tableau::{A, C, D};
                for s in 13..16 {
                    self.y_tmp.copy_from_slice(y);
                    for j in 0..s {
                        let a = A[s][j];
                        if a != 0.0 {
                            for i in 0..n {
                                self.y_tmp[i] += h * a * self.k[j * n + i];
                            }
                        }
                    }
                    let (_, tail) = self.k.split_at_mut(s * n);
                    eval(sys, t + C[s] * h, &self.y_tmp, &mut tail[..n])?;
                }
                stats.evaluations += 3;
                for i in 0..n {
                    let dy = self.y_new[i] - y[i];
                    let f_old = self.k[i];
                    let f_new = self.k[12 * n + i];
                    self.dense[i] = dy;
                    self.dense[n + i] = h * f_old - dy;
                    self.dense[2 * n + i] = 2.0 * dy - h * (f_new + f_old);
                    for r in 0..4 {
                        let mut acc = 0.0;
                        for s in 0..16 {
                            acc += D[r][s] * self.k[s * n + i];
                        }
                        self.dense[(3 + r) * n + i] = h * acc;
                    }
                }
            }
            Method::Rk4 { .. } => {}
        }
        Ok(())
    }
}
