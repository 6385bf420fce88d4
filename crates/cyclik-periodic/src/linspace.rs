//! Equally spaced samples of an interval: the times and μ values the
//! sweeps, checks and figures sample at.

/// `count` equally spaced values from `lo` to `hi` inclusive.
pub fn linspace(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    match count {
        0 => vec![],
        1 => vec![lo],
        _ => (0..count).map(|k| linspace_at(lo, hi, count, k)).collect(),
    }
}

/// The k-th of [`linspace`]'s `count` ≥ 2 values, the same bits: for those
/// who take them a chunk at a time.
pub fn linspace_at(lo: f64, hi: f64, count: usize, k: usize) -> f64 {
    lo + (hi - lo) * k as f64 / (count - 1) as f64
}
