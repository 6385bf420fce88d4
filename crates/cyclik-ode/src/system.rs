//! The system an integrator solves: y' = f(t, y), written by [`System::rhs`],
//! which may stop the integration with a [`Flow::Stop`].

use crate::OdeError;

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
    /// The state lengths this system runs, when its type fixes them
    /// (a system on a compile-time-sized chain), else none (the default).
    /// The adaptive methods compile a driver of their own for each length
    /// named (up to 160): its loops have trip counts known at compile time
    /// and unroll. Each length named is one more copy of the driver to
    /// compile; a state of a length not named runs the driver sized at run
    /// time, with the same results.
    const SIZES: &'static [usize] = &[];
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

/// A closure `|t, y, dy|` whose state has `N` components, a length known
/// at compile time: the adaptive methods run the driver compiled for it
/// ([`System::SIZES`]). A plain closure runs the one sized at run time.
///
/// ```
/// use cyclik_ode::{Integrator, Method, NoObserver, OfLength, Options};
/// let mut sys = OfLength::<2, _>(|_t: f64, y: &[f64], dy: &mut [f64]| {
///     dy[0] = y[1];
///     dy[1] = -y[0];
/// });
/// let mut y = [0.0, 1.0];
/// let mut int = Integrator::new(Method::Dop853, 2);
/// int.integrate(&mut sys, 0.0, &mut y, 1.0, &Options::tol(1e-12), &mut NoObserver).unwrap();
/// assert!((y[0] - 1f64.sin()).abs() < 1e-10);
/// ```
pub struct OfLength<const N: usize, F>(pub F);

impl<const N: usize, F: FnMut(f64, &[f64], &mut [f64])> System for OfLength<N, F> {
    type Stop = std::convert::Infallible;
    const SIZES: &'static [usize] = &[N];
    #[inline]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<Self::Stop> {
        debug_assert_eq!(
            y.len(),
            N,
            "OfLength::<{N}, _> given a state of another length"
        );
        (self.0)(t, y, dy);
        Flow::Continue
    }
}

/// Evaluates `sys` and turns a stop into [`OdeError::Stopped`].
#[inline(always)]
pub(crate) fn eval<S: System + ?Sized>(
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
