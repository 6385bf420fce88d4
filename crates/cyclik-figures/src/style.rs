//! The figures' units, fonts and spacing (display pixels), and their error.
/// Backend units per display pixel: coordinates are integers in the backend,
/// so curves are smooth to a tenth of a pixel.
pub const SCALE: f64 = 10.0;
/// Labels, legend and title, in display pixels (8 pt at one column).
pub const FONT: f64 = 21.0;
/// Tick labels.
pub const TICK_FONT: f64 = 19.0;
pub(crate) const TICK: f64 = 6.0;
pub(crate) const ROW: f64 = FONT * 1.3;
pub(crate) const KEY: f64 = 30.0;
pub(crate) const PAD: f64 = 7.0;

/// A drawing failed (the SVG backend writes into a string: in practice never).
#[derive(Debug)]
pub struct FigureError(pub String);

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "figure: {}", self.0)
    }
}

impl std::error::Error for FigureError {}

pub(crate) fn err<E: std::fmt::Debug>(e: E) -> FigureError {
    FigureError(format!("{e:?}"))
}
