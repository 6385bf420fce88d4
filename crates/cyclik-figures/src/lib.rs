//! Figures for cyclik: line charts and stick figures as static SVG, and an
//! arm's motion (planar, or in space in three views) as a self-contained
//! animated SVG.
//!
//! This crate knows nothing of robots, tasks or solvers. Its inputs are plain
//! data: series of points with a colour and a name, axes with labels, and, for
//! the animations, the joint positions of an arm frame by frame. That keeps the
//! drawing testable on its own and keeps the numerics free of drawing code.
//!
//! A [`Figure`] is a title and panels side by side; each [`Panel`] has two
//! [`Axis`] and its [`Series`]. [`render`] lays the figure out and draws it
//! with plotters' SVG backend. The layout follows a few rules that a reader of
//! a printed page cares about:
//!
//! - text is sized for one column: a 640-pixel figure printed 8.5 cm wide has
//!   8 pt labels; tick labels carry no needless decimals and a true minus;
//! - the legend never covers data: it goes into the first corner (then edge)
//!   of the plot area that no drawn segment, dot or arrowhead meets, and
//!   below the plot when there is none; [`PanelLayout`] reports where it went
//!   and the segments drawn, so a test can check;
//! - geometry is drawn with equal aspect ([`Panel::equal_aspect`]), a
//!   circle as a circle; ranges hold every point, padded;
//! - a path can show where it starts and which way it runs
//!   ([`Series::travel`]); a log axis has its ticks at powers of ten;
//! - the backend's integer coordinates are tenths of a display pixel, so
//!   curves stay smooth when zoomed.
//!
//! [`animate`] writes an animated SVG (SMIL, no script, no external files) of
//! one or more arms side by side: links as a polyline whose points move, the
//! task path, the tip's trace growing, a cycle counter. [`animate_views`]
//! does the same for arms in space, in three orthographic views side by side
//! ([`View`]: front x–z, side y–z, top x–y), at one common scale, with the
//! arms overlaid in each view, and under them, when given, each joint's
//! angle over the frames beside its limits ([`JointStrip`]).
//!
//! ```
//! use cyclik_figures::{Axis, Figure, Panel, Series, render};
//! let circle: Vec<(f64, f64)> = (0..=100)
//!     .map(|k| std::f64::consts::TAU * k as f64 / 100.0)
//!     .map(|a| (a.cos(), a.sin()))
//!     .collect();
//! let panel = Panel::new(
//!     Axis::new("x / m"),
//!     Axis::new("y / m"),
//!     vec![Series::new("unit circle", circle, 0).travel()],
//! )
//! .equal_aspect();
//! let fig = render(&Figure::new("A circle", vec![panel])).unwrap();
//! assert!(fig.svg.starts_with("<svg"));
//! let p = &fig.panels[0];
//! // equal aspect: the plot area is square for a circle
//! assert!((p.plot.width() - p.plot.height()).abs() < 1.0);
//! assert!(p.legend_is_clear());
//! ```
#![deny(missing_docs)]

mod anim;
mod chart;
mod draw;
mod geom;
mod layout;
mod render;
mod smil;
mod strips;
mod style;
mod views;

pub use anim::{AnimatedSvg, Animation, ArmTrack, animate};
pub use chart::{Axis, Figure, PALETTE, Panel, Rgb, Scale, Series, strobe};
pub use geom::{Rect, format_tick, nice_ticks, power_of_ten, text_width};
pub use layout::PanelLayout;
pub use render::{Rendered, render};
pub use smil::TIP;
pub use strips::JointStrip;
pub use style::{FONT, FigureError, SCALE, TICK_FONT};
pub use views::{SpatialTrack, View, ViewsAnimation, animate_views};
