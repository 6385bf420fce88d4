//! What a solve reports: its work ([`Stats`]) and its failures ([`OdeError`]).

use thiserror::Error;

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
/// reason type of the system ([`System::Stop`](crate::System::Stop)).
#[derive(Error, Debug, Clone, PartialEq)]
pub enum OdeError<S = std::convert::Infallible> {
    /// The system stopped the integration ([`Flow::Stop`](crate::Flow::Stop)).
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
    /// More steps were attempted than [`Options::max_steps`](crate::Options::max_steps).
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
