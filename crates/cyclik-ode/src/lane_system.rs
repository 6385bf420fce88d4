//! What a system evaluated on K lanes at once says about itself
//! ([`LaneSystem`]), how it stops a lane ([`LaneStops`]), and how the lane
//! integrator's stage sums run through it ([`ByLanes`]).

use crate::OdeError;
use crate::kernel::Kernel;
use crate::stage::{Row, Runner};
use std::marker::PhantomData;

/// A system evaluated on K lanes at once.
pub trait LaneSystem<const K: usize> {
    /// Why a lane may be stopped.
    type Stop;
    /// The state's dimension when it is known at compile time (a system on a
    /// fixed-size chain), else 0. With it DOP853 and Vern9 run a driver
    /// compiled for the flattened length `DIM · K` (up to 160): their stage
    /// loops have trip counts known at compile time, fully unrolled.
    const DIM: usize = 0;
    /// Writes f(t, y) of each lane into `dy` (row i: component i of every
    /// lane). Lanes not [`LaneStops::live`] may hold any finite values and
    /// their derivatives are ignored; a lane that cannot be evaluated is
    /// stopped with [`LaneStops::stop`]. A live lane's state is finite but
    /// where a stage's state overflowed: its derivative, or the step's new
    /// state, is then not finite, and the lane is masked.
    fn rhs(
        &mut self,
        t: f64,
        y: &[[f64; K]],
        dy: &mut [[f64; K]],
        stops: &mut LaneStops<Self::Stop, K>,
    );
    /// Runs `kernel`, a piece of the integrator's arithmetic over the lanes
    /// (a stage's sum). A system may run it under an instruction set it
    /// detects at run time, with `kernel.run()` inlined into a function
    /// compiled for that set; the default runs it as compiled
    /// ([`Kernel::run_as_compiled`]).
    #[inline(always)]
    fn run_kernel<F: Kernel>(kernel: F) -> F::Output {
        kernel.run_as_compiled()
    }
}

/// Which lanes are live, and why the others were stopped.
#[derive(Debug)]
pub struct LaneStops<S, const K: usize> {
    pub(crate) t: f64,
    pub(crate) live: [bool; K],
    pub(crate) why: [Option<OdeError<S>>; K],
}

impl<S, const K: usize> LaneStops<S, K> {
    pub(crate) fn new() -> Self {
        Self {
            t: 0.0,
            live: [true; K],
            why: std::array::from_fn(|_| None),
        }
    }
    /// Whether lane `l` is still integrated.
    #[inline(always)]
    pub fn live(&self, l: usize) -> bool {
        self.live[l]
    }
    /// Stops lane `l` at the time of this evaluation, for `reason`.
    pub fn stop(&mut self, l: usize, reason: S) {
        let t = self.t;
        self.end(l, OdeError::Stopped { t, reason });
    }
    pub(crate) fn end(&mut self, l: usize, e: OdeError<S>) {
        if self.live[l] {
            self.live[l] = false;
            self.why[l] = Some(e);
        }
    }
    pub(crate) fn any_live(&self) -> bool {
        self.live.iter().any(|&v| v)
    }
    pub(crate) fn first_live(&self) -> Option<usize> {
        self.live.iter().position(|&v| v)
    }
}

/// The stage loops of a lane solve run their stage sums through the system's
/// [`LaneSystem::run_kernel`].
pub(crate) struct ByLanes<L, const K: usize>(PhantomData<L>);

impl<L: LaneSystem<K>, const K: usize> Runner for ByLanes<L, K> {
    #[inline(always)]
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]) {
        L::run_kernel(crate::stage::StageSum::<N>::new(out, y, h, row, k));
    }
}
