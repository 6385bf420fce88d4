//! A spatial arm's motion as three orthographic views side by side (front
//! x–z, side y–z, top x–y of the base frame), one common scale, in one
//! self-contained animated SVG (SMIL, no script).

use crate::anim::AnimatedSvg;
use crate::chart::Rgb;
use crate::geom::{Rect, text_width};
use crate::smil::{
    Clock, GHOST, Layers, PATH, TIP, arm_layers, counter_room, esc, footer, legend, pts,
};
use crate::strips::{self, JointStrip};
use crate::style::{FONT, FigureError, TICK_FONT};
use std::fmt::Write as _;

/// An orthographic view onto a plane of the base frame. Each keeps the
/// frame right-handed on the page (no mirror image): the front view looks
/// along +y (x right, z up), the side view along −x (y right, z up), the top
/// view along −z (x right, y up).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum View {
    /// x right, z up
    Front,
    /// y right, z up
    Side,
    /// x right, y up
    Top,
}

impl View {
    /// The three, in the order [`animate_views`] draws them, left to right.
    pub const ALL: [View; 3] = [View::Front, View::Side, View::Top];

    /// The base-frame axes (0 = x, 1 = y, 2 = z) that run right and up.
    pub fn axes(self) -> (usize, usize) {
        match self {
            View::Front => (0, 2),
            View::Side => (1, 2),
            View::Top => (0, 1),
        }
    }

    /// The point `p` of the base frame seen in this view: (right, up).
    pub fn project(self, p: [f64; 3]) -> (f64, f64) {
        let (h, v) = self.axes();
        (p[h], p[v])
    }

    /// The caption over the view.
    pub fn label(self) -> &'static str {
        match self {
            View::Front => "front (x–z)",
            View::Side => "side (y–z)",
            View::Top => "top (x–y)",
        }
    }
}

/// One spatial arm's motion: the points of its chain (base, the joint
/// origins, the tip) every frame, in the base frame.
#[derive(Clone, Debug)]
pub struct SpatialTrack {
    /// its legend entry
    pub label: String,
    /// `frames[k]` at `ViewsAnimation::times[k]`; every frame has as many points
    pub frames: Vec<Vec<[f64; 3]>>,
    /// the links' colour
    pub color: Rgb,
    /// the links' stroke width in display pixels (an arm drawn over another
    /// one thinner lets both show where they coincide)
    pub width: f64,
}

impl SpatialTrack {
    /// An arm drawn 5 pixels wide.
    pub fn new(label: &str, frames: Vec<Vec<[f64; 3]>>, color: Rgb) -> Self {
        Self {
            label: label.to_string(),
            frames,
            color,
            width: 5.0,
        }
    }
}

/// What [`animate_views`] draws: arms overlaid in each of three views, over
/// the same frame times (the last arm on top).
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ViewsAnimation {
    /// over all views
    pub title: String,
    /// frame times in periods, ascending (0 to K for K cycles)
    pub times: Vec<f64>,
    /// the task path in the base frame, projected into every view
    pub path: Vec<[f64; 3]>,
    /// the arms, drawn in this order
    pub arms: Vec<SpatialTrack>,
    /// playing time of one period
    pub seconds_per_period: f64,
    /// the time (in periods) shown when the document loads
    pub start_at: f64,
    /// height of the views in display pixels (narrower when the width would
    /// pass `max_width`)
    pub view_height: f64,
    /// the most the three views may take side by side, in display pixels
    pub max_width: f64,
    /// joint-angle strips under the views, each beside its limits (none by
    /// default)
    pub joints: Vec<JointStrip>,
}

impl ViewsAnimation {
    /// Arms over `times`, 4 s a period, views 400 pixels high, at most 1200
    /// wide together.
    pub fn new(title: &str, times: Vec<f64>, path: Vec<[f64; 3]>, arms: Vec<SpatialTrack>) -> Self {
        Self {
            title: title.to_string(),
            times,
            path,
            arms,
            seconds_per_period: 4.0,
            start_at: 0.0,
            view_height: 400.0,
            max_width: 1200.0,
            joints: vec![],
        }
    }
}

const GAP: f64 = 18.0;
/// the narrowest view: room for its caption, and for the axis triad beside an
/// arm seen end-on
const MIN_WIDTH: f64 = 200.0;
const MARGIN: f64 = 10.0;
const FRAME: Rgb = Rgb(215, 215, 215);
const INK: Rgb = Rgb(80, 80, 80);

/// The axis triad in the lower-right corner of a view (an arm standing on
/// its base and reaching forward leaves it free): arrows to the right and
/// up, named by the base-frame axes they show.
fn triad(s: &mut String, r: &Rect, view: View) {
    const NAMES: [&str; 3] = ["x", "y", "z"];
    let (h, v) = view.axes();
    let len = 30.0;
    let o = (r.x1 - 30.0 - len, r.y1 - 14.0);
    let (right, up) = ((o.0 + len, o.1), (o.0, o.1 - len));
    let _ = writeln!(
        s,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>",
        pts(&[right, o, up]),
        INK.hex()
    );
    let heads = [
        [
            right,
            (right.0 - 7.0, right.1 - 4.0),
            (right.0 - 7.0, right.1 + 4.0),
        ],
        [up, (up.0 - 4.0, up.1 + 7.0), (up.0 + 4.0, up.1 + 7.0)],
    ];
    for head in heads {
        let _ = writeln!(
            s,
            "<polygon points=\"{}\" fill=\"{}\"/>",
            pts(&head),
            INK.hex()
        );
    }
    for (name, at, anchor) in [
        (
            NAMES[h],
            (right.0 + 4.0, right.1 + 0.35 * TICK_FONT),
            "start",
        ),
        (NAMES[v], (up.0, up.1 - 5.0), "middle"),
    ] {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{TICK_FONT}\" font-style=\"italic\" fill=\"{}\" text-anchor=\"{anchor}\">{name}</text>",
            at.0,
            at.1,
            INK.hex()
        );
    }
}

/// Writes the three views. Fails as [`crate::animate`] does: on frames that do
/// not match the times or each other, on fewer than two frames, on
/// non-finite points or sizes. The result's `panels` are the views in the
/// order of [`View::ALL`]; `to_px(i, View::ALL[i].project(p))` is where the
/// point `p` is drawn in view i.
pub fn animate_views(a: &ViewsAnimation) -> Result<AnimatedSvg, FigureError> {
    let bad = |m: &str| Err(FigureError(m.to_string()));
    let n = a.times.len();
    if n < 2 || a.arms.is_empty() {
        return bad("an animation needs an arm and at least two frames");
    }
    if a.times.windows(2).any(|w| !(w[1] > w[0])) || !a.times.iter().all(|t| t.is_finite()) {
        return bad("frame times must be finite and ascending");
    }
    if !(a.seconds_per_period > 0.0 && a.seconds_per_period.is_finite() && a.start_at.is_finite()) {
        return bad("seconds per period must be positive, start finite");
    }
    if !(a.view_height > 0.0 && a.view_height.is_finite() && a.max_width > 0.0) {
        return bad("the view height and the width must be positive");
    }
    strips::check(&a.joints, n).map_err(|m| FigureError(m.to_string()))?;
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for arm in &a.arms {
        let joints = arm.frames.first().map_or(0, |f| f.len());
        if arm.frames.len() != n || joints < 2 || arm.frames.iter().any(|f| f.len() != joints) {
            return bad(
                "every arm needs one frame per time, each of the same joints (two at least)",
            );
        }
        if !(arm.width > 0.0 && arm.width.is_finite()) {
            return bad("an arm's stroke width must be positive");
        }
        for p in arm.frames.iter().flatten().chain(&a.path) {
            if !p.iter().all(|c| c.is_finite()) {
                return bad("a point is not finite");
            }
            for k in 0..3 {
                (lo[k], hi[k]) = (lo[k].min(p[k]), hi[k].max(p[k]));
            }
        }
    }
    let pad = 0.06 * (0..3).map(|k| hi[k] - lo[k]).fold(1e-9, f64::max);
    for k in 0..3 {
        (lo[k], hi[k]) = (lo[k] - pad, hi[k] + pad);
    }
    let ext = |k: usize| hi[k] - lo[k];
    // one scale for all three: the tallest view fills the height, unless
    // the views side by side would be wider than allowed
    let tallest = View::ALL
        .iter()
        .map(|v| ext(v.axes().1))
        .fold(0.0, f64::max);
    let wide: f64 = View::ALL.iter().map(|v| ext(v.axes().0)).sum();
    let room = a.max_width - 2.0 * GAP - 2.0 * MARGIN;
    let scale = (a.view_height / tallest).min(room.max(1.0) / wide);
    let box_h = (tallest * scale).max(120.0);
    let boxes_w: Vec<f64> = View::ALL
        .iter()
        .map(|v| (ext(v.axes().0) * scale).max(MIN_WIDTH.max(text_width(v.label(), FONT) + 24.0)))
        .collect();
    let width = (2.0 * MARGIN + 2.0 * GAP + boxes_w.iter().sum::<f64>()).ceil();
    let top = FONT * 1.9 + FONT * 1.5;
    let clock = Clock::new(&a.times, a.seconds_per_period, a.start_at);
    let arm_colors: Vec<Rgb> = a.arms.iter().map(|arm| arm.color).collect();
    let mut entries: Vec<_> = a
        .arms
        .iter()
        .map(|arm| (arm.label.clone(), vec![arm.color], 1.0))
        .collect();
    entries.push(("task path".into(), vec![PATH], 1.0));
    entries.push(("tip trace".into(), vec![TIP], 1.0));
    entries.push(("start posture".into(), vec![GHOST], 1.0));
    if clock.cycles > 1 {
        entries.push(("posture after each cycle".into(), arm_colors, 0.4));
    }
    if a.joints.iter().any(JointStrip::shows_a_limit) {
        entries.push(("beyond a joint's limit".into(), vec![strips::BEYOND], 1.0));
    }
    let legend = legend(entries, counter_room(clock.cycles), width);
    let foot = FONT * 0.9 + legend.rows as f64 * 1.4 * FONT;
    let strips_h = strips::height(&a.joints, width - 2.0 * MARGIN);
    let strips_top = top + box_h + if strips_h > 0.0 { 0.6 * FONT } else { 0.0 };
    let height = (strips_top + strips_h + foot).ceil();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(s, "<title>{}</title>", esc(&a.title));
    let _ = writeln!(
        s,
        "<rect width=\"{width}\" height=\"{height}\" fill=\"#ffffff\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{FONT}\" text-anchor=\"middle\">{}</text>",
        0.5 * width,
        FONT * 1.3,
        esc(&a.title)
    );
    let (mut panels, mut origin) = (vec![], vec![]);
    let mut x = MARGIN;
    for (view, bw) in View::ALL.into_iter().zip(&boxes_w) {
        let r = Rect::at(x, top, *bw, box_h);
        x += bw + GAP;
        let (h, v) = view.axes();
        // the content centred in its box
        let o = (
            r.x0 + 0.5 * (r.width() - ext(h) * scale) - lo[h] * scale,
            r.y0 + 0.5 * (r.height() - ext(v) * scale) + hi[v] * scale,
        );
        let map = |p: &[f64; 3]| {
            let (u, w) = view.project(*p);
            (o.0 + u * scale, o.1 - w * scale)
        };
        let _ = writeln!(
            s,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1\"/>",
            r.x0,
            r.y0,
            r.width(),
            r.height(),
            FRAME.hex()
        );
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{FONT}\" text-anchor=\"middle\">{}</text>",
            0.5 * (r.x0 + r.x1),
            top - 0.45 * FONT,
            view.label()
        );
        triad(&mut s, &r, view);
        let path: Vec<(f64, f64)> = a.path.iter().map(map).collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\"/>",
            pts(&path),
            PATH.hex()
        );
        for arm in &a.arms {
            let frames: Vec<Vec<(f64, f64)>> = arm
                .frames
                .iter()
                .map(|f| f.iter().map(map).collect())
                .collect();
            let layers = Layers {
                color: arm.color,
                joint_traces: false,
                ghost: true,
                width: arm.width,
            };
            arm_layers(&mut s, &frames, &layers, &clock);
        }
        panels.push(r);
        origin.push(o);
    }
    let strip_plots = strips::draw(
        &mut s,
        &a.joints,
        (MARGIN, width - MARGIN, strips_top),
        &clock,
    );
    footer(&mut s, strips_top + strips_h + 1.4 * FONT, &clock, &legend);
    s.push_str("</svg>\n");
    Ok(AnimatedSvg {
        svg: s,
        size: (width, height),
        panels,
        strips: strip_plots,
        scale,
        origin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-link arm in space whose tip runs round a tilted circle.
    fn spinning() -> ViewsAnimation {
        let times: Vec<f64> = (0..=8).map(|k| k as f64 / 8.0).collect();
        let at = |t: f64| {
            let a = std::f64::consts::TAU * t;
            let tip = [0.5 + 0.2 * a.cos(), 0.2 * a.sin(), 0.6 + 0.1 * a.cos()];
            vec![[0.0, 0.0, 0.0], [0.0, 0.0, 0.4], tip]
        };
        let frames = times.iter().map(|t| at(*t)).collect();
        let path = (0..=40).map(|k| at(k as f64 / 40.0)[2]).collect();
        ViewsAnimation::new(
            "views & <b>",
            times,
            path,
            vec![SpatialTrack::new("arm <1>", frames, Rgb(0, 0, 255))],
        )
    }

    #[test]
    fn three_views_at_one_scale() {
        let a = spinning();
        let doc = animate_views(&a).unwrap();
        let s = &doc.svg;
        assert!(s.contains("<title>views &amp; &lt;b&gt;</title>") && s.contains("arm &lt;1&gt;"));
        for v in View::ALL {
            assert!(s.contains(v.label()));
        }
        // one moving polyline and one tip per view
        assert_eq!(s.matches("attributeName=\"points\"").count(), 3);
        assert_eq!(s.matches("<animateTransform").count(), 3);
        assert!(!s.contains("<script") && !s.contains("href"));
        assert_eq!(doc.panels.len(), 3);
        // the views do not overlap and lie in the document
        for w in doc.panels.windows(2) {
            assert!(w[0].x1 < w[1].x0);
        }
        assert!(doc.panels[2].x1 <= doc.size.0 && doc.panels[0].y1 < doc.size.1);
        // one scale: the first link (0.4 upright) has the same length in the
        // front and side views, and is a point from above
        let len = |i: usize| {
            let v = View::ALL[i];
            let (p, q) = (
                doc.to_px(i, v.project([0.0, 0.0, 0.0])),
                doc.to_px(i, v.project([0.0, 0.0, 0.4])),
            );
            ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt()
        };
        assert!((len(0) - 0.4 * doc.scale).abs() < 1e-9 && (len(1) - len(0)).abs() < 1e-9);
        assert!(len(2) < 1e-9);
        // every projected point of every frame inside its view
        for (i, v) in View::ALL.into_iter().enumerate() {
            for p in a.arms[0].frames.iter().flatten().chain(&a.path) {
                let q = doc.to_px(i, v.project(*p));
                assert!(doc.panels[i].inflate(-1.0).contains(q), "{v:?}: {q:?}");
            }
        }
    }

    /// Strips under the views: one plot each, below the views and inside the
    /// document; a band only where a limit lies in the range drawn, and a
    /// cursor and a dot per strip on the views' clock.
    #[test]
    fn joint_strips_under_the_views() {
        let mut a = spinning();
        let wave: Vec<f64> = a
            .times
            .iter()
            .map(|t| (std::f64::consts::TAU * t).sin())
            .collect();
        a.joints = vec![
            JointStrip::new("near", wave.clone(), Some(-1.0), Some(5.0)),
            JointStrip::new("far", wave.clone(), Some(-50.0), Some(50.0)),
            JointStrip::new("none", wave, None, None),
        ];
        let doc = animate_views(&a).unwrap();
        assert_eq!(doc.strips.len(), 3);
        let bottom = doc.panels.iter().map(|p| p.y1).fold(0.0, f64::max);
        for r in &doc.strips {
            assert!(
                r.y0 > bottom && r.y1 < doc.size.1 && r.x1 <= doc.size.0,
                "{r:?}"
            );
        }
        let band = format!("fill=\"{}\"", strips::BEYOND.hex());
        assert_eq!(
            doc.svg.matches(&band).count(),
            1,
            "one band: the near lower limit"
        );
        assert!(doc.svg.contains("beyond a joint"));
        // the arm's tip in three views, a cursor and a dot per strip
        assert_eq!(doc.svg.matches("<animateTransform").count(), 3 + 2 * 3);
        let mut far = spinning();
        far.joints = vec![a.joints[1].clone()];
        let doc = animate_views(&far).unwrap();
        assert!(!doc.svg.contains("beyond a joint"));
        // a strip that does not match the frames is refused
        let mut bad = spinning();
        bad.joints = vec![JointStrip::new("short", vec![0.0], None, None)];
        assert!(animate_views(&bad).is_err());
    }

    #[test]
    fn refuses_bad_frames() {
        let mut a = spinning();
        a.times = vec![0.0, 0.0];
        assert!(animate_views(&a).is_err());
        let mut a = spinning();
        a.arms[0].frames[3][1][2] = f64::INFINITY;
        assert!(animate_views(&a).is_err());
        let mut a = spinning();
        a.arms[0].frames[3].pop();
        assert!(animate_views(&a).is_err());
        let mut a = spinning();
        a.view_height = 0.0;
        assert!(animate_views(&a).is_err());
    }
}
