//! Rectangles, segment clipping, tick positions and tick labels: the
//! arithmetic of a chart, with no drawing in it.

/// An axis-aligned rectangle in display pixels (y grows downwards).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// left edge
    pub x0: f64,
    /// top edge
    pub y0: f64,
    /// right edge
    pub x1: f64,
    /// bottom edge
    pub y1: f64,
}

impl Rect {
    /// The rectangle with top-left corner (x, y), width w and height h.
    pub fn at(x: f64, y: f64, w: f64, h: f64) -> Self {
        Self {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }
    /// Width.
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    /// Height.
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }
    /// Grown by `d` on every side (shrunk for negative `d`).
    pub fn inflate(&self, d: f64) -> Self {
        Self {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    /// Whether the point lies inside or on the border.
    pub fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }
    /// Whether the two rectangles overlap.
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 <= o.x1 && o.x0 <= self.x1 && self.y0 <= o.y1 && o.y0 <= self.y1
    }
    /// Whether the segment a–b meets the rectangle (Liang–Barsky clipping).
    pub fn meets_segment(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
                if t0 > t1 {
                    return false;
                }
            }
        }
        true
    }
}

/// "Nice" tick positions (1, 2 or 5 times a power of ten apart) inside
/// [lo, hi], about `target` of them; with `integer`, the step is at least 1.
pub fn nice_ticks(lo: f64, hi: f64, target: usize, integer: bool) -> (Vec<f64>, f64) {
    let span = (hi - lo).abs().max(f64::MIN_POSITIVE);
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let mut step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw * 0.999)
        .unwrap_or(10.0 * mag);
    if integer {
        step = step.max(1.0).round();
    }
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, step)
}

/// A tick label: as many decimals as the step needs, trailing zeros dropped,
/// a true minus sign ("−1.5", "0", "2").
pub fn format_tick(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-(step * 1.0001).log10().floor()) as usize
    };
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if s == "-0" {
        s = "0".into();
    }
    s.replace('-', "\u{2212}")
}

/// 10 to the power `e`, written with superscript digits ("10⁻⁹").
pub fn power_of_ten(e: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if e < 0 {
        s.push('⁻');
    }
    for c in e.unsigned_abs().to_string().chars() {
        s.push(SUP[c.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

/// The estimated advance width of `text` in a sans-serif face of `size` px
/// (DejaVu Sans metrics, rounded up: a box sized by it holds the text).
pub fn text_width(text: &str, size: f64) -> f64 {
    let em: f64 = text
        .chars()
        .map(|c| match c {
            // combining marks (the dot of q̇) take no room
            '\u{0300}'..='\u{036f}' => 0.0,
            'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '\'' | '|' | '!' => 0.3,
            ' ' | '(' | ')' | '[' | ']' | 't' | 'f' | 'r' | '/' | '·' => 0.4,
            'm' | 'w' | 'M' | 'W' => 0.95,
            '0'..='9' | '=' | '+' | '−' | '-' | '<' | '>' => 0.64,
            '⁰'..='⁹' | '¹' | '²' | '³' | '⁻' => 0.42,
            c if c.is_uppercase() => 0.74,
            _ => 0.62,
        })
        .sum();
    em * size
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_labels_plain() {
        let (t, step) = nice_ticks(-15.2, 15.2, 7, false);
        assert_eq!(step, 5.0);
        assert_eq!(t, vec![-15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0]);
        let labels: Vec<String> = t.iter().map(|v| format_tick(*v, step)).collect();
        assert_eq!(labels[0], "−15");
        assert_eq!(labels[3], "0");
        let (t, step) = nice_ticks(-2.1, 2.1, 9, false);
        assert_eq!(step, 0.5);
        assert_eq!(format_tick(t[0], step), "−2");
        assert_eq!(format_tick(t[1], step), "−1.5");
        let (t, step) = nice_ticks(0.6, 20.4, 30, true);
        assert!(step >= 1.0 && t.iter().all(|v| v.fract() == 0.0));
        assert_eq!(power_of_ten(-9), "10⁻⁹");
        assert_eq!(power_of_ten(0), "10⁰");
    }

    #[test]
    fn segments_meet_rectangles() {
        let r = Rect::at(0.0, 0.0, 10.0, 10.0);
        assert!(r.meets_segment((-5.0, 5.0), (15.0, 5.0)));
        assert!(r.meets_segment((2.0, 2.0), (3.0, 3.0)));
        assert!(!r.meets_segment((-5.0, -1.0), (15.0, -1.0)));
        assert!(!r.meets_segment((11.0, 0.0), (20.0, 10.0)));
        assert!(r.meets_segment((-1.0, 11.0), (11.0, -1.0)));
        assert!(!r.meets_segment((-1.0, 0.5), (0.5, -1.0)));
    }
}
