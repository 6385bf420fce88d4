//! The instruction set the lane kernels run under, chosen at run time.
//!
//! The lane code is plain arithmetic over `[f64; K]` that the compiler
//! vectorises for the instruction set it targets. The default x86-64 target
//! has SSE2 only: two lanes of f64 per instruction. [`Isa::run`] runs a
//! kernel (the lanes' right-hand side, a stage's sum) in a function compiled
//! for AVX2 and FMA, four lanes per instruction, when the CPU has them. It
//! does so through [`pulp`]'s `vectorize` (faer's SIMD layer), which holds the
//! one `unsafe` of calling a `target_feature` function; this workspace has
//! none. A kernel's `run` is `#[inline(always)]`, so that its arithmetic
//! compiles into that function.
//!
//! The results are the same bits either way: Rust does not contract a·b + c
//! into a fused multiply-add, so AVX2 does the same operations in the same
//! order as SSE2, more lanes at a time. `CYCLIK_SIMD=baseline` in the
//! environment runs the kernels as compiled, to check that or to compare.

use cyclik_ode::Kernel;
use std::sync::OnceLock;

/// The instruction set the lane kernels (the shots of [`crate::sweep`] and
/// of the sampling of [`crate::extremals`]) run under in this process:
/// detected once, at the first use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum InstructionSet {
    /// as compiled (SSE2 on the default x86-64 target): no wider set was
    /// detected, or `CYCLIK_SIMD=baseline` is set
    Baseline,
    /// AVX2 and FMA (x86-64), four lanes of f64 per instruction
    Avx2Fma,
}

impl std::fmt::Display for InstructionSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Baseline => "as compiled",
            Self::Avx2Fma => "AVX2 and FMA",
        })
    }
}

/// The instruction set the lane kernels run under in this process.
pub fn lane_instruction_set() -> InstructionSet {
    if Isa::detect().wide() {
        InstructionSet::Avx2Fma
    } else {
        InstructionSet::Baseline
    }
}

/// The instruction set of this CPU that the kernels are compiled for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Isa {
    #[cfg(target_arch = "x86_64")]
    v3: Option<pulp::x86::V3>,
}

impl Isa {
    /// Detects it once per process (later calls read it).
    #[inline(always)]
    pub(crate) fn detect() -> Self {
        static ISA: OnceLock<Isa> = OnceLock::new();
        *ISA.get_or_init(|| Self {
            #[cfg(target_arch = "x86_64")]
            v3: if std::env::var_os("CYCLIK_SIMD").is_some_and(|v| v == "baseline") {
                None
            } else {
                pulp::x86::V3::try_new()
            },
        })
    }

    /// Whether the kernels run under a wider set than compiled.
    fn wide(self) -> bool {
        #[cfg(target_arch = "x86_64")]
        return self.v3.is_some();
        #[cfg(not(target_arch = "x86_64"))]
        false
    }

    /// Runs `kernel` under this instruction set, in a function of its own.
    #[inline(always)]
    pub(crate) fn run<F: Kernel>(self, kernel: F) -> F::Output {
        #[cfg(target_arch = "x86_64")]
        if let Some(v3) = self.v3 {
            return v3.vectorize(Call(kernel));
        }
        kernel.run_as_compiled()
    }
}

/// A kernel as pulp's nullary function.
#[cfg(target_arch = "x86_64")]
struct Call<F>(F);

#[cfg(target_arch = "x86_64")]
impl<F: Kernel> pulp::NullaryFnOnce for Call<F> {
    type Output = F::Output;
    #[inline(always)]
    fn call(self) -> F::Output {
        self.0.run()
    }
}
