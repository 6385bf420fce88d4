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
