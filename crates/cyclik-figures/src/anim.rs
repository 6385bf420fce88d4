//! A planar arm's motion as one self-contained animated SVG: SMIL
//! `<animate>` and `<animateTransform>`, no script, no external files.

use crate::chart::Rgb;
use crate::geom::Rect;
use crate::smil::{
    Clock, GHOST, Layers, PATH, TIP, arm_layers, counter_room, esc, footer, legend, pts,
};
use crate::style::{FONT, FigureError};
use std::fmt::Write as _;

/// One arm's motion: the joint positions (base to tip) of every frame.
#[derive(Clone, Debug)]
pub struct ArmTrack {
    /// the caption over its panel
    pub label: String,
    /// `frames[k]` at `Animation::times[k]`; every frame has as many points
    pub frames: Vec<Vec<(f64, f64)>>,
    /// the links' colour
    pub color: Rgb,
}

/// What [`animate`] draws: arms side by side over the same frame times.
#[derive(Clone, Debug)]
pub struct Animation {
    /// over all panels
    pub title: String,
    /// frame times in periods, ascending (0 to K for K cycles)
    pub times: Vec<f64>,
    /// the task path, drawn in every panel
    pub path: Vec<(f64, f64)>,
    /// one panel each
    pub arms: Vec<ArmTrack>,
    /// playing time of one period
    pub seconds_per_period: f64,
    /// the time (in periods) shown when the document loads: the animations
    /// begin that much in the past (0 to play from the start)
    pub start_at: f64,
    /// width of one panel in display pixels
    pub panel_width: f64,
}

impl Animation {
    /// Arms over `times`, 4 s a period, panels 480 pixels wide.
    pub fn new(title: &str, times: Vec<f64>, path: Vec<(f64, f64)>, arms: Vec<ArmTrack>) -> Self {
        Self {
            title: title.to_string(),
            times,
            path,
            arms,
            seconds_per_period: 4.0,
            start_at: 0.0,
            panel_width: 480.0,
        }
    }
}

/// The written document and where the panels went.
#[derive(Clone, Debug)]
pub struct AnimatedSvg {
    /// the SVG document
    pub svg: String,
    /// width and height in display pixels
    pub size: (f64, f64),
    /// the drawing area of each panel
    pub panels: Vec<Rect>,
    /// the plot area of each joint strip (empty without strips)
    pub strips: Vec<Rect>,
    /// display pixels per unit of length
    pub scale: f64,
    pub(crate) origin: Vec<(f64, f64)>,
}

impl AnimatedSvg {
    /// The display position of the world point `p` in panel `i`.
    pub fn to_px(&self, i: usize, p: (f64, f64)) -> (f64, f64) {
        let o = self.origin[i];
        (o.0 + p.0 * self.scale, o.1 - p.1 * self.scale)
    }
}

/// Writes the animation. Fails on frames that do not match the times or each
/// other, on fewer than two frames, and on non-finite points.
pub fn animate(a: &Animation) -> Result<AnimatedSvg, FigureError> {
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
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for arm in &a.arms {
        let joints = arm.frames.first().map_or(0, |f| f.len());
        if arm.frames.len() != n || joints < 2 || arm.frames.iter().any(|f| f.len() != joints) {
            return bad(
                "every arm needs one frame per time, each of the same joints (two at least)",
            );
        }
        for p in arm.frames.iter().flatten().chain(&a.path) {
            if !(p.0.is_finite() && p.1.is_finite()) {
                return bad("a point is not finite");
            }
            (x0, x1, y0, y1) = (x0.min(p.0), x1.max(p.0), y0.min(p.1), y1.max(p.1));
        }
    }
    let pad = 0.06 * (x1 - x0).max(y1 - y0).max(1e-9);
    (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let w = a.panel_width;
    let scale = w / (x1 - x0);
    let ph = scale * (y1 - y0);
    let top = FONT * 1.9 + FONT * 1.5;
    let width = (w * a.arms.len() as f64).ceil();
    let clock = Clock::new(&a.times, a.seconds_per_period, a.start_at);
    let cycles = clock.cycles;
    // the legend line, wrapped to the width, right of the cycle counter
    // (name, swatch colours, opacity): the faint marks take each arm's colour
    let arm_colors: Vec<Rgb> = a.arms.iter().map(|arm| arm.color).collect();
    let mut entries = vec![
        ("task path".to_string(), vec![PATH], 1.0),
        ("tip trace".to_string(), vec![TIP], 1.0),
        ("joint traces".to_string(), arm_colors.clone(), 0.45),
        ("start posture".to_string(), vec![GHOST], 1.0),
    ];
    if cycles > 1 {
        entries.push(("posture after each cycle".to_string(), arm_colors, 0.4));
    }
    let legend = legend(entries, counter_room(cycles), width);
    let foot = FONT * 0.9 + legend.rows as f64 * 1.4 * FONT;
    let height = (top + ph + foot).ceil();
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
    let mut panels = vec![];
    let mut origin = vec![];
    for (i, arm) in a.arms.iter().enumerate() {
        let px0 = i as f64 * w;
        let o = (px0 - x0 * scale, top + y1 * scale);
        let map = |p: &(f64, f64)| (o.0 + p.0 * scale, o.1 - p.1 * scale);
        panels.push(Rect::at(px0, top, w, ph));
        origin.push(o);
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{FONT}\" text-anchor=\"middle\">{}</text>",
            px0 + 0.5 * w,
            top - 0.45 * FONT,
            esc(&arm.label)
        );
        let path: Vec<(f64, f64)> = a.path.iter().map(map).collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\"/>",
            pts(&path),
            PATH.hex()
        );
        let frames: Vec<Vec<(f64, f64)>> = arm
            .frames
            .iter()
            .map(|f| f.iter().map(map).collect())
            .collect();
        let layers = Layers {
            color: arm.color,
            joint_traces: true,
            ghost: true,
            width: 5.0,
        };
        arm_layers(&mut s, &frames, &layers, &clock);
    }
    // the cycle counter and a legend line
    let fy = top + ph + 1.4 * FONT;
    footer(&mut s, fy, &clock, &legend);
    s.push_str("</svg>\n");
    Ok(AnimatedSvg {
        svg: s,
        size: (width, height),
        panels,
        strips: vec![],
        scale,
        origin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_frames() -> Animation {
        let arm = |a: f64| vec![(0.0, 0.0), (a.cos(), a.sin()), (a.cos() + 1.0, a.sin())];
        Animation::new(
            "t & <b>",
            vec![0.0, 0.5, 1.0],
            vec![(1.0, 0.0), (2.0, 0.0)],
            vec![ArmTrack {
                label: "arm".into(),
                frames: vec![arm(0.0), arm(0.5), arm(1.0)],
                color: Rgb(0, 0, 255),
            }],
        )
    }

    #[test]
    fn writes_smil_with_matching_key_times() {
        let doc = animate(&two_frames()).unwrap();
        let s = &doc.svg;
        assert!(s.contains("<title>t &amp; &lt;b&gt;</title>"));
        assert!(s.contains("keyTimes=\"0.000000;0.500000;1.000000\""));
        assert!(s.contains("attributeName=\"points\""));
        assert!(s.contains("begin=\"0s\""));
        assert!(!s.contains("<script"));
        // world to display: y up on the page is y down in pixels
        let (a, b) = (doc.to_px(0, (0.0, 0.0)), doc.to_px(0, (0.0, 1.0)));
        assert!((a.1 - b.1 - doc.scale).abs() < 1e-9 && a.0 == b.0);
        let mut late = two_frames();
        late.start_at = 0.25;
        assert!(animate(&late).unwrap().svg.contains("begin=\"-1s\""));
    }

    #[test]
    fn refuses_bad_frames() {
        let mut a = two_frames();
        a.times = vec![0.0, 0.0, 1.0];
        assert!(animate(&a).is_err());
        let mut a = two_frames();
        a.arms[0].frames.pop();
        assert!(animate(&a).is_err());
        let mut a = two_frames();
        a.arms[0].frames[1][1].0 = f64::NAN;
        assert!(animate(&a).is_err());
        let mut a = two_frames();
        a.arms[0].frames[1].pop();
        assert!(animate(&a).is_err());
        let mut a = two_frames();
        a.seconds_per_period = 0.0;
        assert!(animate(&a).is_err());
    }
}
