//! The pieces every animated SVG shares: the clock (SMIL timing of the
//! frames), one arm's layers (start posture, growing traces, the posture after
//! each cycle, the moving links, base and tip), and the footer (cycle counter
//! and legend line). Positions here are display pixels.

use crate::chart::Rgb;
use crate::geom::text_width;
use crate::style::{FONT, TICK_FONT};
use std::fmt::Write as _;

/// The colour of the tip and its trace.
pub const TIP: Rgb = Rgb(214, 39, 40);
pub(crate) const PATH: Rgb = Rgb(170, 170, 170);
pub(crate) const GHOST: Rgb = Rgb(205, 205, 205);

pub(crate) fn pts(v: &[(f64, f64)]) -> String {
    let mut s = String::new();
    for (i, p) in v.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        let _ = write!(s, "{:.2},{:.2}", p.0, p.1);
    }
    s
}

fn length(v: &[(f64, f64)]) -> Vec<f64> {
    let mut cum = vec![0.0];
    for w in v.windows(2) {
        let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
        cum.push(cum.last().copied().unwrap_or(0.0) + d);
    }
    cum
}

pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The timing of the frames: every animated element plays them over the same
/// clock (`times` in periods, `seconds_per_period` each, begun `start_at`
/// periods in the past).
pub(crate) struct Clock<'a> {
    pub(crate) times: &'a [f64],
    pub(crate) t0: f64,
    pub(crate) span: f64,
    /// whole cycles the times span
    pub(crate) cycles: usize,
    /// the `keyTimes` attribute's value
    pub(crate) key_times: String,
    /// `dur`, `begin` and `repeatCount`
    pub(crate) timing: String,
}

impl<'a> Clock<'a> {
    /// Needs at least two ascending finite times (the callers check).
    pub(crate) fn new(times: &'a [f64], seconds_per_period: f64, start_at: f64) -> Self {
        let n = times.len();
        let t0 = times[0];
        let span = times[n - 1] - t0;
        let dur = span * seconds_per_period;
        let begin = if start_at == 0.0 {
            0.0
        } else {
            -start_at * seconds_per_period
        };
        let key_times = times
            .iter()
            .map(|t| format!("{:.6}", (t - t0) / span))
            .collect::<Vec<_>>()
            .join(";");
        let timing = format!("dur=\"{dur}s\" begin=\"{begin}s\" repeatCount=\"indefinite\"");
        Self {
            times,
            t0,
            span,
            cycles: span.round() as usize,
            key_times,
            timing,
        }
    }
}

/// Which of an arm's layers to draw.
pub(crate) struct Layers {
    /// the links' colour
    pub(crate) color: Rgb,
    /// faint traces of the inner points (else the tip's only)
    pub(crate) joint_traces: bool,
    /// the grey start posture under the arm
    pub(crate) ghost: bool,
    /// the moving links' stroke width, display pixels
    pub(crate) width: f64,
}

/// One arm's layers, bottom to top: its start posture, the traces of its
/// points growing with time (inner points faint, the tip strong), the posture
/// after each cycle (staying on screen from then on), the moving links, the
/// base and the tip. `frames` are display points, one frame per clock time.
pub(crate) fn arm_layers(s: &mut String, frames: &[Vec<(f64, f64)>], l: &Layers, clock: &Clock) {
    let n = frames.len();
    let joints = frames[0].len();
    if l.ghost {
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"5\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>",
            pts(&frames[0]),
            GHOST.hex()
        );
    }
    let (key_times, timing) = (&clock.key_times, &clock.timing);
    for j in 1..joints {
        if j + 1 < joints && !l.joint_traces {
            continue;
        }
        let trace: Vec<(f64, f64)> = frames.iter().map(|f| f[j]).collect();
        let cum = length(&trace);
        let total = cum[n - 1].max(1e-6);
        let offsets = cum
            .iter()
            .map(|c| format!("{:.2}", total - c))
            .collect::<Vec<_>>()
            .join(";");
        let (color, width, opacity) = if j + 1 == joints {
            (TIP, 2.5, 1.0)
        } else {
            (l.color, 1.3, 0.45)
        };
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{width}\" stroke-opacity=\"{opacity}\" stroke-dasharray=\"{total:.2} {:.2}\" stroke-dashoffset=\"{total:.2}\"><animate attributeName=\"stroke-dashoffset\" values=\"{offsets}\" keyTimes=\"{key_times}\" {timing}/></polyline>",
            pts(&trace),
            color.hex(),
            total + 10.0
        );
    }
    for (k, f) in frames.iter().enumerate() {
        let t = clock.times[k];
        if k == 0 || (t - t.round()).abs() > 1e-9 || clock.span < 1.5 {
            continue;
        }
        let at = (t - clock.t0) / clock.span;
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" stroke-opacity=\"0.4\" visibility=\"hidden\"><animate attributeName=\"visibility\" values=\"hidden;visible\" keyTimes=\"0;{at:.6}\" calcMode=\"discrete\" {timing}/></polyline>",
            pts(f),
            l.color.hex()
        );
    }
    let values = frames.iter().map(|f| pts(f)).collect::<Vec<_>>().join(";");
    let _ = writeln!(
        s,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"><animate attributeName=\"points\" values=\"{values}\" keyTimes=\"{key_times}\" {timing}/></polyline>",
        pts(&frames[0]),
        l.color.hex(),
        l.width
    );
    let base = frames[0][0];
    let _ = writeln!(
        s,
        "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"14\" height=\"14\" fill=\"#333333\"/>",
        base.0 - 7.0,
        base.1 - 7.0
    );
    let tips = frames
        .iter()
        .map(|f| format!("{:.2} {:.2}", f[joints - 1].0, f[joints - 1].1))
        .collect::<Vec<_>>()
        .join(";");
    let t = frames[0][joints - 1];
    let _ = writeln!(
        s,
        "<circle r=\"6\" fill=\"{}\" transform=\"translate({:.2} {:.2})\"><animateTransform attributeName=\"transform\" type=\"translate\" values=\"{tips}\" keyTimes=\"{key_times}\" {timing}/></circle>",
        TIP.hex(),
        t.0,
        t.1
    );
}

/// A legend entry: its name, the colours of its swatch and their opacity.
pub(crate) type Entry = (String, Vec<Rgb>, f64);

/// The legend line laid out: each entry at (x, row).
pub(crate) struct Legend {
    items: Vec<(Entry, f64, usize)>,
    /// rows used
    pub(crate) rows: usize,
}

/// The width the cycle counter takes at the footer's left, when there is one.
pub(crate) fn counter_room(cycles: usize) -> f64 {
    if cycles > 1 {
        10.0 + text_width("cycle 10 of 10", FONT) + 24.0
    } else {
        10.0
    }
}

/// Lays the entries out in rows from `x_start`, wrapped to `width`.
pub(crate) fn legend(entries: Vec<Entry>, x_start: f64, width: f64) -> Legend {
    let mut items = vec![];
    let (mut x, mut row) = (x_start, 0usize);
    for e in entries {
        let item = 32.0 + text_width(&e.0, TICK_FONT) + 22.0;
        if x + item > width - 6.0 && x > x_start {
            (x, row) = (x_start, row + 1);
        }
        items.push((e, x, row));
        x += item;
    }
    Legend {
        items,
        rows: row + 1,
    }
}

/// The cycle counter (over many cycles) and the legend, from the baseline `fy`.
pub(crate) fn footer(s: &mut String, fy: f64, clock: &Clock, legend: &Legend) {
    let (cycles, timing) = (clock.cycles, &clock.timing);
    if cycles > 1 {
        for k in 1..=cycles {
            let (a0, a1) = ((k - 1) as f64 / cycles as f64, k as f64 / cycles as f64);
            let _ = writeln!(
                s,
                "<text x=\"10\" y=\"{fy:.1}\" font-size=\"{FONT}\" visibility=\"hidden\">cycle {k} of {cycles}<animate attributeName=\"visibility\" values=\"hidden;visible;hidden\" keyTimes=\"0;{a0:.6};{a1:.6}\" calcMode=\"discrete\" {timing}/></text>"
            );
        }
    }
    for ((name, colors, opacity), x, row) in &legend.items {
        let y = fy + *row as f64 * 1.4 * FONT - 0.35 * TICK_FONT;
        let part = 26.0 / colors.len() as f64;
        for (i, c) in colors.iter().enumerate() {
            let x0 = x + i as f64 * part;
            let _ = writeln!(
                s,
                "<line x1=\"{x0:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{}\" stroke-opacity=\"{opacity}\" stroke-width=\"4\"/>",
                x0 + part,
                c.hex()
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{TICK_FONT}\">{}</text>",
            x + 32.0,
            y + 0.35 * TICK_FONT,
            esc(name)
        );
    }
}
