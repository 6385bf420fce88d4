//! Kernels: the pieces of the lane integrator's arithmetic that a
//! [`LaneSystem`](crate::LaneSystem) may run under an instruction set it
//! detects at run time ([`LaneSystem::run_kernel`](crate::LaneSystem::run_kernel)).
//!
//! This crate depends on nothing, so it cannot detect an instruction set
//! itself; a system that can (cyclik-periodic, through `pulp`) is handed each
//! stage sum as a [`Kernel`] and runs it in a function compiled for AVX2, say,
//! or as compiled ([`Kernel::run_as_compiled`]).
//! The sums are the same operations in the same order either way.

use crate::LaneSystem;
use crate::adaptive::{Row, StageSum};
use std::marker::PhantomData;

/// A piece of the integrator's arithmetic over the lanes: a stage's state
/// y + h Σ_j a_j k_j (or a system's own, such as its right-hand side).
pub trait Kernel {
    /// What it returns.
    type Output;
    /// Does the arithmetic, `#[inline(always)]`: it compiles into whatever
    /// function calls it, under that function's instruction set.
    fn run(self) -> Self::Output;
    /// Does it as compiled, in a function of its own that takes the
    /// arguments one by one (what
    /// [`LaneSystem::run_kernel`](crate::LaneSystem::run_kernel) does by
    /// default). Not [`Kernel::run`] in a function of its own: arguments
    /// read from a struct in memory lose the compiler's knowledge that they
    /// do not alias, and the SSE2 stage sum then spilled its sums at every
    /// term (2.35× the instructions; inlined into the stage loop, 2.5×).
    fn run_as_compiled(self) -> Self::Output;
}

/// How a stage loop runs its stage sums, chosen at compile time.
pub(crate) trait Runner {
    /// out = y + h Σ_j a_j k_j over the terms of `row`, for a state of
    /// dimension N (see [`crate::adaptive::stage_sum`]).
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]);
}

/// As compiled: the scalar integrator's (the stage sum's own function, no
/// kernel in between).
pub(crate) struct AsCompiled;

impl Runner for AsCompiled {
    #[inline(always)]
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]) {
        crate::adaptive::stage_sum::<N>(out, y, h, row, k);
    }
}

/// The stage loops of a lane solve run their stage sums through the system's
/// [`LaneSystem::run_kernel`].
pub(crate) struct ByLanes<L, const K: usize>(PhantomData<L>);

impl<L: LaneSystem<K>, const K: usize> Runner for ByLanes<L, K> {
    #[inline(always)]
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]) {
        L::run_kernel(StageSum::<N>::new(out, y, h, row, k));
    }
}
