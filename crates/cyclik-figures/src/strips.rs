//! Joint-angle strips under an animation: each joint's angle over the
//! frames beside its limits (the region beyond a limit shaded), with a
//! cursor that moves on the animation's clock. Positions are display pixels.

use crate::chart::Rgb;
use crate::geom::{Rect, format_tick, nice_ticks, text_width};
use crate::smil::{Clock, esc, pts};
use crate::style::TICK_FONT;
use std::fmt::Write as _;

/// One joint's angle at every frame of an animation, and its limits.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct JointStrip {
    /// the joint's name, over its strip
    pub name: String,
    /// the angle (or position) at each frame time
    pub values: Vec<f64>,
    /// the least value allowed, when the joint has one
    pub lower: Option<f64>,
    /// the greatest value allowed, when the joint has one
    pub upper: Option<f64>,
}

impl JointStrip {
    /// A joint's values over the frames and its limits (`None` where it has
    /// none).
    pub fn new(name: &str, values: Vec<f64>, lower: Option<f64>, upper: Option<f64>) -> Self {
        Self {
            name: name.to_string(),
            values,
            lower,
            upper,
        }
    }

    /// The value range drawn: the motion's, padded by a quarter of its span
    /// (at least 0.02), and stretched to a limit that lies within twice the
    /// span of the motion, so that a joint near its limit shows the gap.
    fn range(&self) -> (f64, f64) {
        let lo = self.values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = self
            .values
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let span = (hi - lo).max(0.02);
        let (mut a, mut b) = (lo - 0.25 * span, hi + 0.25 * span);
        if let Some(l) = self.lower.filter(|l| *l > lo - 2.0 * span) {
            a = a.min(l - 0.25 * span);
        }
        if let Some(u) = self.upper.filter(|u| *u < hi + 2.0 * span) {
            b = b.max(u + 0.25 * span);
        }
        (a, b)
    }

    /// Whether a limit lies inside the range drawn (its band shows).
    pub(crate) fn shows_a_limit(&self) -> bool {
        let (lo, hi) = self.range();
        self.lower.is_some_and(|l| l > lo) || self.upper.is_some_and(|u| u < hi)
    }
}

/// The shade of the region beyond a limit.
pub(crate) const BEYOND: Rgb = Rgb(244, 199, 199);
const CURVE: Rgb = Rgb(31, 119, 180);
const FRAME: Rgb = Rgb(215, 215, 215);
const INK: Rgb = Rgb(80, 80, 80);
/// height of one strip's plot area
const PLOT_H: f64 = 64.0;
/// room over a strip (its name) and under it (the time ticks)
const OVER: f64 = 1.5 * TICK_FONT;
const UNDER: f64 = 1.6 * TICK_FONT;
/// room left of a plot for its value ticks
const LEFT: f64 = 50.0;
const GAP: f64 = 14.0;

/// Columns and rows for `n` strips across `width`: as many columns as fit
/// at 220 pixels each, at most 4.
fn grid(n: usize, width: f64) -> (usize, usize) {
    let cols = ((width / 220.0).floor() as usize).clamp(1, 4).min(n.max(1));
    (cols, n.div_ceil(cols))
}

/// The height the strips take across `width` (0 without strips).
pub(crate) fn height(strips: &[JointStrip], width: f64) -> f64 {
    if strips.is_empty() {
        return 0.0;
    }
    let (_, rows) = grid(strips.len(), width);
    rows as f64 * (OVER + PLOT_H + UNDER)
}

/// Checks every strip has a finite value per frame and ordered limits.
pub(crate) fn check(strips: &[JointStrip], frames: usize) -> Result<(), &'static str> {
    for s in strips {
        if s.values.len() != frames || !s.values.iter().all(|v| v.is_finite()) {
            return Err("every joint strip needs a finite value per frame");
        }
        let finite = |l: Option<f64>| l.is_none_or(f64::is_finite);
        if !finite(s.lower) || !finite(s.upper) {
            return Err("a joint strip's limits must be finite");
        }
        if let (Some(l), Some(u)) = (s.lower, s.upper)
            && !(l <= u)
        {
            return Err("a joint strip's lower limit must not exceed its upper");
        }
    }
    Ok(())
}

/// Draws the strips from `top` across [x0, x1], in a group of class
/// `joint-strips`, each strip a group of class `strip` (its band first,
/// then its frame, texts, curve, cursor and dot); returns each plot area.
pub(crate) fn draw(
    s: &mut String,
    strips: &[JointStrip],
    (x0, x1, top): (f64, f64, f64),
    clock: &Clock,
) -> Vec<Rect> {
    let (cols, _) = grid(strips.len(), x1 - x0);
    let cell = (x1 - x0 - (cols - 1) as f64 * GAP) / cols as f64;
    let (t0, t1) = (clock.times[0], clock.times[clock.times.len() - 1]);
    let mut plots = vec![];
    if !strips.is_empty() {
        s.push_str("<g class=\"joint-strips\">\n");
    }
    for (i, strip) in strips.iter().enumerate() {
        s.push_str("<g class=\"strip\">\n");
        let (c, r) = (i % cols, i / cols);
        let left = x0 + c as f64 * (cell + GAP);
        let y0 = top + r as f64 * (OVER + PLOT_H + UNDER) + OVER;
        let plot = Rect::at(left + LEFT, y0, cell - LEFT, PLOT_H);
        let (lo, hi) = strip.range();
        let px = |t: f64| plot.x0 + (t - t0) / (t1 - t0) * plot.width();
        let py = |v: f64| plot.y1 - (v - lo) / (hi - lo) * plot.height();
        // beyond each limit, shaded
        let mut beyond = vec![];
        if let Some(l) = strip.lower.filter(|l| *l > lo) {
            beyond.push((py(l.min(hi)), plot.y1));
        }
        if let Some(u) = strip.upper.filter(|u| *u < hi) {
            beyond.push((plot.y0, py(u.max(lo))));
        }
        for (ya, yb) in beyond {
            let _ = writeln!(
                s,
                "<rect x=\"{:.2}\" y=\"{ya:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"{}\"/>",
                plot.x0,
                plot.width(),
                (yb - ya).max(0.0),
                BEYOND.hex()
            );
        }
        let _ = writeln!(
            s,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1\"/>",
            plot.x0,
            plot.y0,
            plot.width(),
            plot.height(),
            FRAME.hex()
        );
        // the name, and the limits where they fit
        let limits = match (strip.lower, strip.upper) {
            (Some(l), Some(u)) => format!("  [{l:.3}, {u:.3}]"),
            (Some(l), None) => format!("  ≥ {l:.3}"),
            (None, Some(u)) => format!("  ≤ {u:.3}"),
            (None, None) => "  (no limits)".to_string(),
        };
        let mut name = format!("{}{limits}", strip.name);
        if text_width(&name, TICK_FONT) > cell - 4.0 {
            name.clone_from(&strip.name);
        }
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{TICK_FONT}\" fill=\"{}\">{}</text>",
            left,
            y0 - 0.4 * TICK_FONT,
            INK.hex(),
            esc(&name.replace('-', "−"))
        );
        let (ticks, step) = nice_ticks(lo, hi, 3, false);
        for v in ticks.iter().filter(|v| **v >= lo && **v <= hi) {
            let label = format_tick(*v, step);
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{TICK_FONT}\" fill=\"{}\" text-anchor=\"end\">{}</text>",
                plot.x0 - 4.0,
                py(*v) + 0.35 * TICK_FONT,
                INK.hex(),
                esc(&label)
            );
        }
        let cycles = (t1 - t0).round().max(1.0) as usize;
        for k in 0..=cycles {
            let t = t0 + k as f64 * (t1 - t0) / cycles as f64;
            let label = match t.round() as i64 {
                1 => "T".to_string(),
                k => format!("{k}T"),
            };
            let w = text_width(&label, TICK_FONT);
            let x = (px(t) - 0.5 * w).clamp(plot.x0, plot.x1 - w);
            let _ = writeln!(
                s,
                "<text x=\"{x:.1}\" y=\"{:.1}\" font-size=\"{TICK_FONT}\" fill=\"{}\">{}</text>",
                plot.y1 + 1.2 * TICK_FONT,
                INK.hex(),
                if k == 0 { "0".to_string() } else { label }
            );
        }
        let curve: Vec<(f64, f64)> = clock
            .times
            .iter()
            .zip(&strip.values)
            .map(|(t, v)| (px(*t), py(*v)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\"/>",
            pts(&curve),
            CURVE.hex()
        );
        // the cursor: a line across the plot and a dot on the curve, on the clock
        let (key_times, timing) = (&clock.key_times, &clock.timing);
        let xs = curve
            .iter()
            .map(|p| format!("{:.2} 0", p.0 - curve[0].0))
            .collect::<Vec<_>>()
            .join(";");
        let _ = writeln!(
            s,
            "<line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"{}\" stroke-width=\"1\"><animateTransform attributeName=\"transform\" type=\"translate\" values=\"{xs}\" keyTimes=\"{key_times}\" {timing}/></line>",
            curve[0].0,
            plot.y0,
            curve[0].0,
            plot.y1,
            INK.hex()
        );
        let dots = curve
            .iter()
            .map(|p| format!("{:.2} {:.2}", p.0, p.1))
            .collect::<Vec<_>>()
            .join(";");
        let _ = writeln!(
            s,
            "<circle r=\"3.5\" fill=\"{}\" transform=\"translate({:.2} {:.2})\"><animateTransform attributeName=\"transform\" type=\"translate\" values=\"{dots}\" keyTimes=\"{key_times}\" {timing}/></circle>",
            CURVE.hex(),
            curve[0].0,
            curve[0].1
        );
        s.push_str("</g>\n");
        plots.push(plot);
    }
    if !strips.is_empty() {
        s.push_str("</g>\n");
    }
    plots
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_limit_near_the_motion_is_in_range_a_far_one_is_not() {
        let near = JointStrip::new("j", vec![0.0, 0.1, 0.2], Some(-0.05), Some(3.0));
        let (a, b) = near.range();
        assert!(a < -0.05 && b < 1.0, "{a} {b}");
        let free = JointStrip::new("j", vec![1.0, 1.0], None, None);
        let (a, b) = free.range();
        assert!(a < 1.0 && b > 1.0);
    }

    #[test]
    fn checks_refuse_bad_strips() {
        assert!(check(&[JointStrip::new("j", vec![0.0], None, None)], 2).is_err());
        assert!(check(&[JointStrip::new("j", vec![f64::NAN, 0.0], None, None)], 2).is_err());
        assert!(
            check(
                &[JointStrip::new("j", vec![0.0, 0.0], Some(1.0), Some(0.0))],
                2
            )
            .is_err()
        );
        assert!(
            check(
                &[JointStrip::new("j", vec![0.0, 0.0], Some(-1.0), Some(1.0))],
                2
            )
            .is_ok()
        );
    }
}
