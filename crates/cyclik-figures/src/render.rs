//! Drawing a laid-out figure with plotters' SVG backend at ten backend
//! units per display pixel.

use crate::chart::Figure;
use crate::draw::{draw_panel, text};
use crate::layout::{PanelLayout, Placed, place};
use crate::style::{FONT, FigureError, SCALE, err};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

/// A drawn figure.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// the SVG document
    pub svg: String,
    /// width and height in display pixels
    pub size: (f64, f64),
    /// one per panel
    pub panels: Vec<PanelLayout>,
}

/// Lays out and draws a figure.
pub fn render(fig: &Figure) -> Result<Rendered, FigureError> {
    let cols = fig.panels.len().max(1);
    let pw = fig.width / cols as f64;
    let title_h = if fig.title.is_empty() {
        4.0
    } else {
        FONT * 1.9
    };
    let placed: Vec<Placed> = fig
        .panels
        .iter()
        .enumerate()
        .map(|(i, p)| place(p, i as f64 * pw, title_h, pw))
        .collect();
    let height = (title_h + placed.iter().map(|p| p.height).fold(0.0, f64::max) + 6.0).ceil();
    let width = fig.width.ceil();
    let mut svg = String::new();
    {
        let size = ((width * SCALE) as u32, (height * SCALE) as u32);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        if !fig.title.is_empty() {
            text(
                &root,
                &fig.title,
                (0.5 * width, 0.6 * FONT),
                FONT,
                HPos::Center,
                VPos::Top,
                false,
            )?;
        }
        for p in &placed {
            draw_panel(&root, p)?;
        }
        root.present().map_err(err)?;
    }
    // the document's size in display pixels; the viewBox keeps the fine grid
    let from = format!(
        "<svg width=\"{}\" height=\"{}\"",
        width * SCALE,
        height * SCALE
    );
    let to = format!("<svg width=\"{width}\" height=\"{height}\"");
    let svg = svg.replacen(&from, &to, 1);
    Ok(Rendered {
        svg,
        size: (width, height),
        panels: placed.into_iter().map(|p| p.layout).collect(),
    })
}
