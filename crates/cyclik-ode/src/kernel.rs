//! Kernels: the pieces of the lane integrator's arithmetic that a
//! [`LaneSystem`](crate::LaneSystem) may run under an instruction set it
//! detects at run time ([`LaneSystem::run_kernel`](crate::LaneSystem::run_kernel)).
//!
//! This crate depends on nothing, so it cannot detect an instruction set
//! itself; a system that can (cyclik-periodic, through `pulp`) is handed each
//! stage sum as a [`Kernel`] and runs it in a function compiled for AVX2, say,
//! or as compiled ([`Kernel::run_as_compiled`]).
//! The sums are the same operations in the same order either way.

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
