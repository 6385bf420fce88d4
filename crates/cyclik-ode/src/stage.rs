//! Stage sums y + h Σ_j a_j k_j: the rows of coefficients, the sum for a
//! dimension fixed at compile time, the same sum as a [`Kernel`] for a lane
//! system's instruction set, and how a stage loop runs it ([`Runner`]).

use crate::kernel::Kernel;

/// A row of coefficients (of the Runge–Kutta matrix for [`stage_sum`], of
/// the error weights for [`rms_errors`]).
#[derive(Clone, Copy)]
pub(crate) enum Row<'a> {
    /// (j, a_j) for the nonzero a_j (Verner's tables)
    Sparse(&'a [(usize, f64)]),
    /// a_0, a_1, …: zeros past the first add nothing (the FSAL pairs' tables)
    Dense(&'a [f64]),
}

/// out = y + h Σ_j a_j k_j over the terms of `row` (not empty), for a
/// dimension `N` fixed at compile time, as compiled, in a function of its
/// own (the scalar integrator's; see [`stage_sum_in`]).
#[inline(never)]
pub(crate) fn stage_sum<const N: usize>(
    out: &mut [f64],
    y: &[f64],
    h: f64,
    row: Row<'_>,
    k: &[f64],
) {
    stage_sum_in::<N>(out, y, h, row, k);
}

/// [`stage_sum`] as a [`Kernel`], for a lane system to run under its
/// instruction set: 8 words, which a kernel call passes in registers.
pub(crate) struct StageSum<'a, const N: usize> {
    out: &'a mut [f64; N],
    y: &'a [f64; N],
    h: f64,
    row: Row<'a>,
    k: &'a [f64],
}

impl<'a, const N: usize> StageSum<'a, N> {
    /// The sum's arguments; the state's slices hold at least N values.
    #[inline(always)]
    pub(crate) fn new(
        out: &'a mut [f64],
        y: &'a [f64],
        h: f64,
        row: Row<'a>,
        k: &'a [f64],
    ) -> Self {
        let (Some(out), Some(y)) = (out.first_chunk_mut::<N>(), y.first_chunk::<N>()) else {
            unreachable!("a stage sum's state has the dimension it is compiled for")
        };
        Self { out, y, h, row, k }
    }
}

impl<const N: usize> Kernel for StageSum<'_, N> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        stage_sum_in::<N>(self.out, self.y, self.h, self.row, self.k);
    }
    #[inline(always)]
    fn run_as_compiled(self) {
        stage_sum::<N>(self.out, self.y, self.h, self.row, self.k);
    }
}

/// out = y + h Σ_j a_j k_j over the terms of `row` (not empty), for a
/// dimension `N` fixed at compile time: the stages taken as arrays, the whole
/// sum kept in registers (or one stack array) over the terms, each
/// component's terms summed in their order, then one store. Inlined only
/// into a function of its own ([`stage_sum`], or a lane system's kernel
/// under its instruction set): inlined into a stage loop the sum was spilled
/// to memory at every term (measured 2.5× the instructions).
#[inline(always)]
fn stage_sum_in<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]) {
    #[inline(always)]
    fn add<const N: usize>(acc: &mut [f64; N], a: f64, kj: &[f64; N]) {
        for l in 0..N {
            acc[l] += a * kj[l];
        }
    }
    let (ks, _) = k.as_chunks::<N>();
    let mut acc = [0.0; N];
    match row {
        Row::Sparse(terms) => {
            let (&(j0, a0), rest) = terms.split_first().expect("a stage has a nonzero row");
            for l in 0..N {
                acc[l] = a0 * ks[j0][l];
            }
            for &(j, a) in rest {
                add(&mut acc, a, &ks[j]);
            }
        }
        Row::Dense(a) => {
            for l in 0..N {
                acc[l] = a[0] * ks[0][l];
            }
            for (j, &aj) in a.iter().enumerate().skip(1) {
                if aj != 0.0 {
                    add(&mut acc, aj, &ks[j]);
                }
            }
        }
    }
    for ((o, &yv), &s) in out[..N].iter_mut().zip(&y[..N]).zip(&acc) {
        *o = yv + h * s;
    }
}

/// How a stage loop runs its stage sums, chosen at compile time.
pub(crate) trait Runner {
    /// out = y + h Σ_j a_j k_j over the terms of `row`, for a state of
    /// dimension N (see [`stage_sum`]).
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]);
}

/// As compiled: the scalar integrator's (the stage sum's own function, no
/// kernel in between).
pub(crate) struct AsCompiled;

impl Runner for AsCompiled {
    #[inline(always)]
    fn stage_sum<const N: usize>(out: &mut [f64], y: &[f64], h: f64, row: Row<'_>, k: &[f64]) {
        stage_sum::<N>(out, y, h, row, k);
    }
}
