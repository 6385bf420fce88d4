//! Drawing primitives on plotters' SVG backend, in display pixels.

use crate::chart::{Rgb, Series};
use crate::geom::{Rect, text_width};
use crate::layout::{Placed, legend_entries};
use crate::style::{FONT, FigureError, KEY, PAD, ROW, SCALE, TICK, TICK_FONT, err};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

fn u(v: f64) -> i32 {
    (v * SCALE).round() as i32
}

fn pt(p: (f64, f64)) -> (i32, i32) {
    (u(p.0), u(p.1))
}

fn rgba(c: Rgb, a: f64) -> RGBAColor {
    RGBColor(c.0, c.1, c.2).mix(a)
}

pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn stroke(area: &Area, pts: &[(f64, f64)], c: Rgb, a: f64, w: f64) -> Result<(), FigureError> {
    let style = ShapeStyle {
        color: rgba(c, a),
        filled: false,
        stroke_width: u(w).max(1) as u32,
    };
    area.draw(&PathElement::new(
        pts.iter().map(|p| pt(*p)).collect::<Vec<_>>(),
        style,
    ))
    .map_err(err)
}

/// Dashes along a polyline: `on` pixels drawn, `off` skipped.
fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![];
    let mut cur = vec![pts[0]];
    let (mut drawing, mut left) = (true, on);
    for w in pts.windows(2) {
        let (mut a, b) = (w[0], w[1]);
        loop {
            let d = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            if d <= left {
                left -= d;
                if drawing {
                    cur.push(b);
                }
                break;
            }
            let f = left / d;
            a = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
            if drawing {
                cur.push(a);
                out.push(std::mem::take(&mut cur));
            } else {
                cur = vec![a];
            }
            drawing = !drawing;
            left = if drawing { on } else { off };
        }
    }
    if drawing && cur.len() > 1 {
        out.push(cur);
    }
    out
}

fn fill(area: &Area, pts: &[(f64, f64)], c: Rgb) -> Result<(), FigureError> {
    let pts: Vec<(i32, i32)> = pts.iter().map(|p| pt(*p)).collect();
    area.draw(&Polygon::new(pts, rgba(c, 1.0).filled()))
        .map_err(err)
}

fn dot(area: &Area, p: (f64, f64), r: f64, c: Rgb, ring: Rgb) -> Result<(), FigureError> {
    area.draw(&Circle::new(pt(p), u(r), rgba(c, 1.0).filled()))
        .map_err(err)?;
    area.draw(&Circle::new(
        pt(p),
        u(r),
        rgba(ring, 1.0).stroke_width(u(1.2) as u32),
    ))
    .map_err(err)
}

pub(crate) fn text(
    area: &Area,
    s: &str,
    p: (f64, f64),
    size: f64,
    h: HPos,
    v: VPos,
    rotate: bool,
) -> Result<(), FigureError> {
    let mut font = ("sans-serif", size * SCALE * 1.24).into_font();
    if rotate {
        font = font.transform(FontTransform::Rotate270);
    }
    let style = TextStyle::from(font).pos(Pos::new(h, v)).color(&BLACK);
    area.draw(&Text::new(s.to_string(), pt(p), style))
        .map_err(err)
}

fn line(area: &Area, s: &Series, pts: &[(f64, f64)]) -> Result<(), FigureError> {
    if s.dashed {
        for d in dashes(pts, 3.5 * s.width + 2.0, 2.5 * s.width + 1.0) {
            stroke(area, &d, s.color, s.opacity, s.width)?;
        }
        Ok(())
    } else {
        stroke(area, pts, s.color, s.opacity, s.width)
    }
}

pub(crate) fn draw_panel(area: &Area, p: &Placed) -> Result<(), FigureError> {
    let plot = p.layout.plot;
    let grid = Rgb(228, 228, 228);
    let ink = Rgb(0, 0, 0);
    for (v, _) in &p.xt.0 {
        let x = p.map.px(*v, p.map.y.0).0;
        stroke(area, &[(x, plot.y0), (x, plot.y1)], grid, 1.0, 1.0)?;
    }
    for (v, _) in &p.yt.0 {
        let y = p.map.px(p.map.x.0, *v).1;
        stroke(area, &[(plot.x0, y), (plot.x1, y)], grid, 1.0, 1.0)?;
    }
    for (s, ps) in &p.lines {
        for piece in ps {
            line(area, s, piece)?;
            if s.markers {
                for q in piece {
                    dot(area, *q, s.width + 1.5, s.color, Rgb(255, 255, 255))?;
                }
            }
        }
    }
    for (c, tri) in &p.heads {
        fill(area, tri, *c)?;
    }
    for (s, ps) in &p.lines {
        if s.start_dot
            && let Some(q) = ps.first().and_then(|v| v.first())
        {
            dot(area, *q, 5.5, s.color, Rgb(255, 255, 255))?;
        }
    }
    // frame and ticks
    let frame = [
        (plot.x0, plot.y0),
        (plot.x1, plot.y0),
        (plot.x1, plot.y1),
        (plot.x0, plot.y1),
        (plot.x0, plot.y0),
    ];
    stroke(area, &frame, ink, 1.0, 1.2)?;
    for (v, label) in &p.xt.0 {
        let x = p.map.px(*v, p.map.y.0).0;
        stroke(area, &[(x, plot.y1), (x, plot.y1 + TICK)], ink, 1.0, 1.2)?;
        text(
            area,
            label,
            (x, plot.y1 + TICK + 4.0),
            TICK_FONT,
            HPos::Center,
            VPos::Top,
            false,
        )?;
    }
    for v in &p.xt.1 {
        let x = p.map.px(*v, p.map.y.0).0;
        stroke(
            area,
            &[(x, plot.y1), (x, plot.y1 + 0.6 * TICK)],
            ink,
            1.0,
            1.0,
        )?;
    }
    for (v, label) in &p.yt.0 {
        let y = p.map.px(p.map.x.0, *v).1;
        stroke(area, &[(plot.x0 - TICK, y), (plot.x0, y)], ink, 1.0, 1.2)?;
        text(
            area,
            label,
            (plot.x0 - TICK - 4.0, y),
            TICK_FONT,
            HPos::Right,
            VPos::Center,
            false,
        )?;
    }
    for v in &p.yt.1 {
        let y = p.map.px(p.map.x.0, *v).1;
        stroke(
            area,
            &[(plot.x0 - 0.6 * TICK, y), (plot.x0, y)],
            ink,
            1.0,
            1.0,
        )?;
    }
    let xl = (
        0.5 * (plot.x0 + plot.x1),
        plot.y1 + TICK + 4.0 + TICK_FONT * 1.1 + 6.0,
    );
    text(
        area,
        &p.panel.x.label,
        xl,
        FONT,
        HPos::Center,
        VPos::Top,
        false,
    )?;
    let ylab_w =
        p.yt.0
            .iter()
            .map(|(_, s)| text_width(s, TICK_FONT))
            .fold(0.0, f64::max);
    let yl = (
        plot.x0 - TICK - 8.0 - ylab_w - 0.55 * FONT,
        0.5 * (plot.y0 + plot.y1),
    );
    text(
        area,
        &p.panel.y.label,
        yl,
        FONT,
        HPos::Center,
        VPos::Center,
        true,
    )?;
    if let Some(t) = &p.panel.title {
        text(
            area,
            t,
            (0.5 * (plot.x0 + plot.x1), plot.y0 - 1.45 * FONT),
            FONT,
            HPos::Center,
            VPos::Top,
            false,
        )?;
    }
    if let Some(r) = p.layout.legend {
        draw_legend(area, p, r)?;
    }
    Ok(())
}

fn draw_legend(area: &Area, p: &Placed, r: Rect) -> Result<(), FigureError> {
    let corners = [(r.x0, r.y0), (r.x1, r.y0), (r.x1, r.y1), (r.x0, r.y1)];
    area.draw(&Polygon::new(
        corners.iter().map(|q| pt(*q)).collect::<Vec<_>>(),
        WHITE.mix(0.92).filled(),
    ))
    .map_err(err)?;
    let mut border = corners.to_vec();
    border.push(corners[0]);
    stroke(area, &border, Rgb(90, 90, 90), 1.0, 1.0)?;
    let entries = legend_entries(p.panel);
    let col_w = (r.width() - 2.0 * PAD + 18.0) / p.legend_cols as f64;
    for (i, s) in entries.iter().enumerate() {
        let (row, col) = if p.layout.legend_inside {
            (i, 0)
        } else {
            (i / p.legend_cols, i % p.legend_cols)
        };
        let x = r.x0 + PAD + col as f64 * col_w;
        let y = r.y0 + PAD + (row as f64 + 0.5) * ROW;
        let key = Series {
            width: s.width.max(1.5),
            opacity: s.opacity.max(0.7),
            ..(*s).clone()
        };
        line(area, &key, &[(x, y), (x + KEY, y)])?;
        if s.markers || s.start_dot {
            dot(
                area,
                (x + 0.5 * KEY, y),
                if s.markers { s.width + 1.5 } else { 5.0 },
                s.color,
                Rgb(255, 255, 255),
            )?;
        }
        text(
            area,
            s.name.as_deref().unwrap_or(""),
            (x + KEY + 8.0, y),
            FONT,
            HPos::Left,
            VPos::Center,
            false,
        )?;
    }
    Ok(())
}
