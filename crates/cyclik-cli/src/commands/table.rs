//! One period of a motion sampled uniformly, as the trajectory files and
//! the JSON carry it.

/// One period sampled uniformly: its column names and rows.
pub(crate) struct Trajectory {
    /// t, q1…qn, qd1…qdn, qdd1…qddn, x1…xm
    pub(crate) columns: Vec<String>,
    /// one row per time, t = 0 and t = T included
    pub(crate) rows: Vec<Vec<f64>>,
}
