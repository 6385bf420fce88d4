//! Layout: margins, equal aspect, ticks and where the legend goes, for each
//! panel before it is drawn (`Placed`), and what a test checks of it
//! (`PanelLayout`).

use crate::chart::{Axis, Panel, Rgb, Scale, Series};
use crate::geom::{Rect, format_tick, nice_ticks, power_of_ten, text_width};
use crate::style::{FONT, KEY, PAD, ROW, TICK, TICK_FONT};

/// Where things went, in display pixels: what a test checks.
#[derive(Clone, Debug)]
pub struct PanelLayout {
    /// the plot area
    pub plot: Rect,
    /// the legend box, if any series is named
    pub legend: Option<Rect>,
    /// whether the legend sits inside the plot area (in a free corner)
    pub legend_inside: bool,
    /// every drawn line segment
    pub segments: Vec<((f64, f64), (f64, f64))>,
    /// the boxes of dots, markers and arrowheads
    pub marks: Vec<Rect>,
    /// the horizontal range in axis coordinates (log10 of the value on a log axis)
    pub x_range: (f64, f64),
    /// the vertical range, likewise
    pub y_range: (f64, f64),
}

impl PanelLayout {
    /// Whether the legend box meets no drawn segment and no mark.
    pub fn legend_is_clear(&self) -> bool {
        match &self.legend {
            None => true,
            Some(r) => {
                !self.segments.iter().any(|(a, b)| r.meets_segment(*a, *b))
                    && !self.marks.iter().any(|m| m.intersects(r))
            }
        }
    }
}

/// Value to axis coordinate (log10 on a log axis); `None` when not drawable.
fn tr(a: &Axis, v: f64) -> Option<f64> {
    match a.scale {
        Scale::Linear if v.is_finite() => Some(v),
        Scale::Log if v.is_finite() && v > 0.0 => Some(v.log10()),
        _ => None,
    }
}

fn range(a: &Axis, vals: impl Iterator<Item = f64>) -> (f64, f64) {
    if let Some((lo, hi)) = a.range {
        let (lo, hi) = (tr(a, lo).unwrap_or(0.0), tr(a, hi).unwrap_or(1.0));
        return (lo, hi);
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter_map(|v| tr(a, v)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo < hi) {
        let c = if lo.is_finite() { lo } else { 0.0 };
        (lo, hi) = (c - 0.5, c + 0.5);
    }
    let p = a.pad * (hi - lo);
    (lo - p, hi + p)
}

/// Tick positions (axis coordinates), labels, and unlabelled minor ticks.
fn ticks(a: &Axis, lo: f64, hi: f64, len_px: f64) -> (Vec<(f64, String)>, Vec<f64>) {
    match a.scale {
        Scale::Linear => {
            let target = (len_px / 85.0).round().clamp(3.0, 9.0) as usize;
            let (t, step) = nice_ticks(lo, hi, target, a.integer);
            (
                t.iter().map(|v| (*v, format_tick(*v, step))).collect(),
                vec![],
            )
        }
        Scale::Log => {
            let (e0, e1) = (lo.ceil() as i32, hi.floor() as i32);
            let n = (e1 - e0 + 1).max(1) as f64;
            let every = (n / (len_px / 45.0).max(1.0)).ceil().max(1.0) as i32;
            let mut major = vec![];
            let mut minor = vec![];
            for e in e0..=e1 {
                if e.rem_euclid(every) == 0 {
                    major.push((e as f64, power_of_ten(e)));
                } else {
                    minor.push(e as f64);
                }
            }
            (major, minor)
        }
    }
}

pub(crate) struct Map {
    pub(crate) plot: Rect,
    pub(crate) x: (f64, f64),
    pub(crate) y: (f64, f64),
}

impl Map {
    pub(crate) fn px(&self, x: f64, y: f64) -> (f64, f64) {
        let p = &self.plot;
        (
            p.x0 + (x - self.x.0) / (self.x.1 - self.x.0) * p.width(),
            p.y1 - (y - self.y.0) / (self.y.1 - self.y.0) * p.height(),
        )
    }
}

/// The series' polylines in display pixels, broken where a point is not drawable.
fn pieces(panel: &Panel, map: &Map, s: &Series) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![];
    let mut cur = vec![];
    for &(x, y) in &s.points {
        match (tr(&panel.x, x), tr(&panel.y, y)) {
            (Some(x), Some(y)) => cur.push(map.px(x, y)),
            _ => {
                if cur.len() > 1 {
                    out.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Arrowheads (triangles) at fractions of the arc length of a polyline.
fn arrows(pts: &[(f64, f64)], fractions: &[f64], len: f64) -> Vec<[(f64, f64); 3]> {
    let mut cum = vec![0.0];
    for w in pts.windows(2) {
        let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
        cum.push(cum.last().copied().unwrap_or(0.0) + d);
    }
    let total = cum.last().copied().unwrap_or(0.0);
    if total < 4.0 * len {
        return vec![];
    }
    let at = |s: f64| {
        let s = s.clamp(0.0, total);
        let k = cum.partition_point(|c| *c < s).clamp(1, pts.len() - 1);
        let f = (s - cum[k - 1]) / (cum[k] - cum[k - 1]).max(1e-12);
        let (a, b) = (pts[k - 1], pts[k]);
        (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
    };
    fractions
        .iter()
        .map(|f| {
            let s = f * total;
            let (p, q) = (at(s - 0.5 * len), at(s + 0.5 * len));
            let (dx, dy) = (q.0 - p.0, q.1 - p.1);
            let n = (dx * dx + dy * dy).sqrt().max(1e-12);
            let (ux, uy) = (dx / n, dy / n);
            let c = at(s);
            let (tip, base) = (
                (c.0 + ux * len * 0.5, c.1 + uy * len * 0.5),
                (c.0 - ux * len * 0.5, c.1 - uy * len * 0.5),
            );
            let w = 0.38 * len;
            [
                tip,
                (base.0 - uy * w, base.1 + ux * w),
                (base.0 + uy * w, base.1 - ux * w),
            ]
        })
        .collect()
}

fn bbox(pts: &[(f64, f64)]) -> Rect {
    let mut r = Rect {
        x0: f64::INFINITY,
        y0: f64::INFINITY,
        x1: f64::NEG_INFINITY,
        y1: f64::NEG_INFINITY,
    };
    for p in pts {
        r.x0 = r.x0.min(p.0);
        r.y0 = r.y0.min(p.1);
        r.x1 = r.x1.max(p.0);
        r.y1 = r.y1.max(p.1);
    }
    r
}

/// Everything of one panel placed, before drawing.
pub(crate) struct Placed<'a> {
    pub(crate) panel: &'a Panel,
    pub(crate) map: Map,
    pub(crate) xt: (Vec<(f64, String)>, Vec<f64>),
    pub(crate) yt: (Vec<(f64, String)>, Vec<f64>),
    pub(crate) lines: Vec<(&'a Series, Vec<Vec<(f64, f64)>>)>,
    pub(crate) heads: Vec<(Rgb, [(f64, f64); 3])>,
    pub(crate) layout: PanelLayout,
    /// columns of an outside legend
    pub(crate) legend_cols: usize,
    pub(crate) height: f64,
}

pub(crate) fn legend_entries(panel: &Panel) -> Vec<&Series> {
    panel.series.iter().filter(|s| s.name.is_some()).collect()
}

pub(crate) fn place(panel: &Panel, x0: f64, top: f64, width: f64) -> Placed<'_> {
    let xr = range(
        &panel.x,
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0)),
    );
    let yr = range(
        &panel.y,
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1)),
    );
    let cap = if panel.title.is_some() {
        FONT * 2.0
    } else {
        TICK_FONT * 0.8
    };
    // the y tick labels decide the left margin; their count depends on the
    // height, which depends on the width: one estimate from a nominal height
    let yt0 = ticks(&panel.y, yr.0, yr.1, 0.8 * width);
    let ylab_w = yt0
        .0
        .iter()
        .map(|(_, s)| text_width(s, TICK_FONT))
        .fold(0.0, f64::max);
    let left = 6.0 + FONT * 1.25 + ylab_w + TICK + 6.0;
    let right = 16.0;
    let bottom = TICK + 4.0 + TICK_FONT * 1.1 + 6.0 + FONT * 1.2 + 4.0;
    let pw = width - left - right;
    let ph = if panel.equal_aspect {
        pw * (yr.1 - yr.0) / (xr.1 - xr.0)
    } else {
        pw * panel.aspect
    };
    let plot = Rect::at(x0 + left, top + cap, pw, ph);
    let map = Map { plot, x: xr, y: yr };
    let xt = ticks(&panel.x, xr.0, xr.1, pw);
    let yt = ticks(&panel.y, yr.0, yr.1, 1.8 * ph);
    let mut lines = vec![];
    let mut segments = vec![];
    let mut marks = vec![];
    let mut heads = vec![];
    for s in &panel.series {
        let ps = pieces(panel, &map, s);
        for p in &ps {
            for w in p.windows(2) {
                segments.push((w[0], w[1]));
            }
            if s.markers {
                for q in p {
                    marks.push(Rect::at(q.0, q.1, 0.0, 0.0).inflate(s.width + 2.5));
                }
            }
        }
        if s.start_dot
            && let Some(q) = ps.first().and_then(|p| p.first())
        {
            marks.push(Rect::at(q.0, q.1, 0.0, 0.0).inflate(6.5));
        }
        if s.arrow {
            for p in &ps {
                for tri in arrows(p, &[0.3, 0.7], 15.0) {
                    marks.push(bbox(&tri));
                    heads.push((s.color, tri));
                }
            }
        }
        lines.push((s, ps));
    }
    let mut layout = PanelLayout {
        plot,
        legend: None,
        legend_inside: false,
        segments,
        marks,
        x_range: xr,
        y_range: yr,
    };
    let entries = legend_entries(panel);
    let mut height = cap + ph + bottom;
    let mut legend_cols = 1;
    if !entries.is_empty() {
        let text_w = entries
            .iter()
            .map(|s| text_width(s.name.as_deref().unwrap_or(""), FONT))
            .fold(0.0, f64::max);
        let entry_w = KEY + 8.0 + text_w;
        let (w, h) = (2.0 * PAD + entry_w, 2.0 * PAD + entries.len() as f64 * ROW);
        let inset = 8.0;
        let (l, r, t, b) = (
            plot.x0 + inset,
            plot.x1 - inset - w,
            plot.y0 + inset,
            plot.y1 - inset - h,
        );
        let (cx, cy) = (0.5 * (plot.x0 + plot.x1 - w), 0.5 * (plot.y0 + plot.y1 - h));
        let candidates = [
            (r, t),
            (l, t),
            (r, b),
            (l, b),
            (cx, t),
            (cx, b),
            (l, cy),
            (r, cy),
        ];
        let free = candidates
            .iter()
            .map(|&(x, y)| Rect::at(x, y, w, h))
            .find(|c| {
                c.x0 >= plot.x0 && c.y0 >= plot.y0 && c.x1 <= plot.x1 && c.y1 <= plot.y1 && {
                    let probe = PanelLayout {
                        legend: Some(c.inflate(5.0)),
                        ..layout.clone()
                    };
                    probe.legend_is_clear()
                }
            });
        match free {
            Some(c) => {
                layout.legend = Some(c);
                layout.legend_inside = true;
            }
            None => {
                // below the axis label, in as many columns as fit
                let col_w = entry_w + 18.0;
                legend_cols =
                    (((width - left - 2.0 * PAD) / col_w).floor() as usize).clamp(1, entries.len());
                let rows = entries.len().div_ceil(legend_cols);
                // as few columns as that many rows need: rows evenly filled
                legend_cols = entries.len().div_ceil(rows);
                let lw = 2.0 * PAD + legend_cols as f64 * col_w - 18.0;
                let lh = 2.0 * PAD + rows as f64 * ROW;
                let lx = plot.x0 + (0.5 * (pw - lw)).max(-left + 4.0);
                layout.legend = Some(Rect::at(lx, top + height, lw, lh));
                height += lh + 8.0;
            }
        }
    }
    Placed {
        panel,
        map,
        xt,
        yt,
        lines,
        heads,
        layout,
        legend_cols,
        height,
    }
}
