//! The buffers the methods share: stages, candidate state, stage argument,
//! error scale and dense-output coefficients.

/// Buffers shared by the methods: stages, candidate state, stage argument,
/// error scale and dense-output coefficients.
pub(crate) struct Work {
    pub(crate) dim: usize,
    /// stages, row s at `k[s*dim..]`
    pub(crate) k: Vec<f64>,
    /// candidate state at the end of the step
    pub(crate) y_new: Vec<f64>,
    /// stage argument
    pub(crate) y_tmp: Vec<f64>,
    /// error scale atol + rtol·max(|y|, |y_new|)
    pub(crate) scale: Vec<f64>,
    /// dense-output coefficients, row per coefficient
    pub(crate) dense: Vec<f64>,
}

impl Work {
    /// The dimension: `DIM` when the driver was instantiated for it (then every
    /// component loop has a trip count known at compile time and unrolls),
    /// the runtime `dim` for `DIM = 0`.
    #[inline(always)]
    pub(crate) fn n<const DIM: usize>(&self) -> usize {
        if DIM > 0 { DIM } else { self.dim }
    }
}
