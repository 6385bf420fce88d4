//! Explicit Runge–Kutta integrators for the shooting method of cyclik.
//!
//! Five methods, written out here rather than taken from a crate because the
//! shooting loop calls them tens of thousands of times per sweep and they must
//! be exactly as cheap as the equations: fixed-step classical [`Method::Rk4`];
//! the adaptive Dormand–Prince pairs [`Method::Dopri5`] (5(4), with Shampine's
//! 4th-order dense output) and [`Method::Dop853`] (8(5,3), Hairer's combined
//! error estimate and 7th-order dense output); and Verner's "most efficient"
//! pairs [`Method::Vern7`] (7(6), 10 stages, 7th-order interpolant with 6 more)
//! and [`Method::Vern9`] (9(8), 16 stages, 9th-order interpolant with 10 more),
//! with the coefficients of OrdinaryDiffEq.jl's `Vern7` and `Vern9`. Step
//! control follows Hairer, Nørsett and Wanner, *Solving ODE I*, §II.4: a mixed
//! error scale `atol + rtol·max(|y|, |y_new|)`, an RMS norm, a safety factor
//! and bounded step factors, Hairer's initial-step heuristic, FSAL where the
//! pair has it.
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
//! for method in [Method::Dop853, Method::Vern9] {
//!     let mut y = [1.0];
//!     let mut int = Integrator::new(method, 1);
//!     let stats = int.integrate(&mut sys, 0.0, &mut y, 1.0, &Options::tol(1e-10), &mut NoObserver).unwrap();
//!     assert!((y[0] - (-1.0f64).exp()).abs() < 1e-9);
//!     assert!(stats.evaluations > 0);
//! }
//! ```
//!
//! Step-control defaults ([`Options`]): safety 0.9; step factors bounded to
//! [0.2, 10] for DOPRI5 and [1/3, 6] for DOP853 (Hairer's dopri5.f, dop853.f),
//! and [1/3, 6] for the Verner pairs, whose error estimates follow h^(q+1) as
//! closely as DOP853's (the bounds seldom bind: scipy's [0.2, 10] changes
//! their evaluation counts by under 1 % on the Arenstorf orbit and the 3-link
//! shot). The step factor goes as err^(−1/(q+1)), q the order of the error
//! estimate: 4 (DOPRI5), 7 (DOP853), 6 (Vern7), 8 (Vern9).
//!
//! Failures are typed ([`OdeError`]) and carry the time reached: the system
//! stops, the step size underflows, the step budget is exhausted, or the state
//! or its derivative stops being finite. Nothing loops forever and no NaN is
//! handed back silently.
//!
//! Which method for which tolerance, measured: docs/PERFORMANCE.md,
//! "Integrators by tolerance".
//!
//! Architecture invariant: this crate knows nothing of robots; it integrates
//! y' = f(t, y).
#![deny(missing_docs)]

mod adaptive;
mod dop853;
mod dop853_tableau;
mod dopri5;
mod error;
mod integrator;
mod kernel;
mod lane_system;
mod lanes;
mod observer;
mod options;
mod rk4;
mod sizes;
mod stage;
mod system;
mod verner;
mod verner7_tableau;
mod verner9_tableau;
mod work;

pub use error::{OdeError, Stats};
pub use integrator::Integrator;
pub use kernel::Kernel;
pub use lane_system::{LaneStops, LaneSystem};
pub use lanes::{LaneIntegrator, LaneRun};
pub use observer::{NoObserver, Observer, Sampler, StepView};
pub use options::{Atol, Options};
pub use system::{Flow, OfLength, System};

/// The integration method.
///
/// Non-exhaustive: more pairs may come; match with a wildcard arm.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Method {
    /// Classical 4th-order Runge–Kutta with a fixed number of equal steps.
    Rk4 {
        /// number of steps over the interval
        steps: usize,
    },
    /// Dormand–Prince 5(4), adaptive, FSAL: 6 evaluations per step.
    Dopri5,
    /// Dormand–Prince 8(5,3), adaptive, FSAL: 12 evaluations per step, 3 more
    /// for dense output.
    Dop853,
    /// Verner's efficient 7(6) pair ("RKV76.IIa", OrdinaryDiffEq.jl's `Vern7`),
    /// adaptive: 9 evaluations per attempted step and 1 more per accepted step
    /// (the derivative at the new point, which the next step starts from; not
    /// FSAL), 5 more for the 7th-order dense output.
    Vern7,
    /// Verner's efficient 9(8) pair ("RKV98.IIa", OrdinaryDiffEq.jl's `Vern9`),
    /// adaptive: 15 evaluations per attempted step and 1 more per accepted
    /// step, 9 more for the 9th-order dense output.
    Vern9,
}
