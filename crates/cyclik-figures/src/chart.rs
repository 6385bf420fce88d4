//! What a figure is made of: series of points with their styles, axes, and
//! panels; plain data, with builders.

/// A colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// `#rrggbb`.
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// The colours series are given by index (Tableau 10, which stays apart in
/// grey print and for the common colour-vision deficiencies).
pub const PALETTE: [Rgb; 7] = [
    Rgb(31, 119, 180),
    Rgb(214, 39, 40),
    Rgb(44, 160, 44),
    Rgb(148, 103, 189),
    Rgb(110, 110, 110),
    Rgb(255, 127, 14),
    Rgb(23, 190, 207),
];

/// One polyline of a chart, with its legend name and marks.
#[derive(Clone, Debug)]
pub struct Series {
    /// the legend entry; `None` for no entry
    pub name: Option<String>,
    /// the points in data coordinates; a non-finite point (or, on a log
    /// axis, a non-positive one) breaks the line
    pub points: Vec<(f64, f64)>,
    /// colour
    pub color: Rgb,
    /// stroke width in display pixels
    pub width: f64,
    /// stroke opacity in [0, 1]
    pub opacity: f64,
    /// dashed instead of solid
    pub dashed: bool,
    /// a dot at the first point (the start)
    pub start_dot: bool,
    /// arrowheads along the line, in the direction of the points
    pub arrow: bool,
    /// a small marker at every point
    pub markers: bool,
}

impl Series {
    /// A solid line of width 2 in colour `PALETTE[color]`.
    pub fn new(name: &str, points: Vec<(f64, f64)>, color: usize) -> Self {
        Self {
            name: Some(name.to_string()),
            points,
            color: PALETTE[color % PALETTE.len()],
            width: 2.0,
            opacity: 1.0,
            dashed: false,
            start_dot: false,
            arrow: false,
            markers: false,
        }
    }
    /// Dashed.
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }
    /// With stroke width `w` (display pixels).
    pub fn width(mut self, w: f64) -> Self {
        self.width = w;
        self
    }
    /// With opacity `a`.
    pub fn opacity(mut self, a: f64) -> Self {
        self.opacity = a;
        self
    }
    /// In colour `c`.
    pub fn rgb(mut self, c: Rgb) -> Self {
        self.color = c;
        self
    }
    /// Without a legend entry.
    pub fn unnamed(mut self) -> Self {
        self.name = None;
        self
    }
    /// With a dot at the start and arrowheads showing the direction of travel.
    pub fn travel(mut self) -> Self {
        self.start_dot = true;
        self.arrow = true;
        self
    }
    /// With a marker at every point.
    pub fn markers(mut self) -> Self {
        self.markers = true;
        self
    }
}

/// How an axis maps values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// linear
    Linear,
    /// logarithmic, ticks at powers of ten
    Log,
}

/// One axis.
#[derive(Clone, Debug)]
pub struct Axis {
    /// the label, with its unit ("θ2 / rad")
    pub label: String,
    /// linear or logarithmic
    pub scale: Scale,
    /// ticks at integers only
    pub integer: bool,
    /// the range; `None` for every point of every series, padded
    pub range: Option<(f64, f64)>,
    /// padding on each side as a fraction of the data's span
    pub pad: f64,
}

impl Axis {
    /// A linear axis over the data, padded by 4 % on each side.
    pub fn new(label: &str) -> Self {
        Self {
            label: label.to_string(),
            scale: Scale::Linear,
            integer: false,
            range: None,
            pad: 0.04,
        }
    }
    /// Logarithmic.
    pub fn log(mut self) -> Self {
        self.scale = Scale::Log;
        self
    }
    /// Integer ticks.
    pub fn integer(mut self) -> Self {
        self.integer = true;
        self
    }
    /// A fixed range.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }
    /// Padding fraction on each side.
    pub fn pad(mut self, p: f64) -> Self {
        self.pad = p;
        self
    }
}

/// One set of axes with its series.
#[derive(Clone, Debug)]
pub struct Panel {
    /// a caption above the plot, e.g. "(a) solution A"
    pub title: Option<String>,
    /// horizontal axis
    pub x: Axis,
    /// vertical axis
    pub y: Axis,
    /// drawn in order
    pub series: Vec<Series>,
    /// one unit is as long on both axes (geometry: planes, arms)
    pub equal_aspect: bool,
    /// height over width of the plot area when the aspect is free
    pub aspect: f64,
}

impl Panel {
    /// A panel with free aspect (height 0.62 of the width).
    pub fn new(x: Axis, y: Axis, series: Vec<Series>) -> Self {
        Self {
            title: None,
            x,
            y,
            series,
            equal_aspect: false,
            aspect: 0.62,
        }
    }
    /// With equal aspect.
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }
    /// With a caption.
    pub fn titled(mut self, t: &str) -> Self {
        self.title = Some(t.to_string());
        self
    }
}

/// A figure: a title and one or more panels side by side.
#[derive(Clone, Debug)]
pub struct Figure {
    /// drawn on top
    pub title: String,
    /// left to right
    pub panels: Vec<Panel>,
    /// width in display pixels; 640 is one column (8.5 cm) at 8 pt text
    pub width: f64,
}

impl Figure {
    /// One column wide.
    pub fn new(title: &str, panels: Vec<Panel>) -> Self {
        Self {
            title: title.to_string(),
            panels,
            width: 640.0,
        }
    }
    /// `w` display pixels wide (1280 for two columns).
    pub fn width(mut self, w: f64) -> Self {
        self.width = w;
        self
    }
}

/// Stick figures of a planar arm: one series per frame, the first (the start
/// posture) drawn stronger and named `first`, the others thin and named
/// `rest` once. `frames[k]` lists the joint positions from the base to the tip.
pub fn strobe(frames: &[Vec<(f64, f64)>], first: &str, rest: &str, color: Rgb) -> Vec<Series> {
    let mut out: Vec<Series> = frames
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, f)| {
            let s = Series::new(rest, f.clone(), 0)
                .rgb(color)
                .width(1.1)
                .opacity(0.5);
            if k == 1 { s } else { s.unnamed() }
        })
        .collect();
    if let Some(f) = frames.first() {
        let mut s = Series::new(first, f.clone(), 0)
            .rgb(Rgb(0, 0, 0))
            .width(3.0);
        s.markers = true;
        out.push(s);
    }
    out
}
