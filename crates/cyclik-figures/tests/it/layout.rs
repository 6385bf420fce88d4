//! Layout rules of `render`, on made-up data.

use cyclik_figures::{Axis, Figure, Panel, Series, render};

fn line(a: (f64, f64), b: (f64, f64)) -> Vec<(f64, f64)> {
    (0..=50)
        .map(|k| {
            let f = k as f64 / 50.0;
            (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
        })
        .collect()
}

#[test]
fn the_legend_takes_a_free_corner_or_goes_below() {
    // a diagonal from lower left to upper right leaves the upper left free
    let up = Panel::new(
        Axis::new("x"),
        Axis::new("y"),
        vec![Series::new("rising", line((0.0, 0.0), (1.0, 1.0)), 0)],
    );
    let fig = render(&Figure::new("corner", vec![up])).unwrap();
    let p = &fig.panels[0];
    let l = p.legend.unwrap();
    assert!(p.legend_inside && p.legend_is_clear());
    assert!(l.x0 < p.plot.x0 + 0.5 * p.plot.width(), "upper left: {l:?}");
    assert!(
        l.y1 < p.plot.y0 + 0.5 * p.plot.height(),
        "upper left: {l:?}"
    );
    // a frame full of data: the legend goes below the plot
    let mut s = vec![];
    for k in 0..=20 {
        let y = k as f64 / 20.0;
        s.push(Series::new("h", line((0.0, y), (1.0, y)), 0).unnamed());
    }
    s[0].name = Some("stripes".into());
    let fig = render(&Figure::new(
        "full",
        vec![Panel::new(Axis::new("x"), Axis::new("y"), s)],
    ))
    .unwrap();
    let p = &fig.panels[0];
    let l = p.legend.unwrap();
    assert!(!p.legend_inside && p.legend_is_clear());
    assert!(l.y0 > p.plot.y1, "below the plot: {l:?} {:?}", p.plot);
    assert!(fig.size.1 >= l.y1, "inside the figure");
}

#[test]
fn log_axes_equal_aspect_and_marks() {
    let decay: Vec<(f64, f64)> = (1..=20i32)
        .map(|k| (k as f64, 10f64.powi(-k / 2)))
        .collect();
    let panel = Panel::new(
        Axis::new("cycle k").integer(),
        Axis::new("d / rad").log(),
        vec![Series::new("decay", decay, 1).markers()],
    );
    let fig = render(&Figure::new("log", vec![panel])).unwrap();
    assert!(fig.svg.contains("10⁻⁴"), "decade labels");
    assert!(!fig.svg.contains("2.5"), "integer ticks only");
    let p = &fig.panels[0];
    assert!(p.y_range.0 < -10.0 + 0.1 && p.y_range.1 > -0.5);
    assert_eq!(p.marks.len(), 20);
    // an ellipse of axes 2 and 1 at equal aspect: plot twice as wide as high
    let ellipse: Vec<(f64, f64)> = (0..=100)
        .map(|k| std::f64::consts::TAU * k as f64 / 100.0)
        .map(|a| (2.0 * a.cos(), a.sin()))
        .collect();
    let panel = Panel::new(
        Axis::new("x"),
        Axis::new("y"),
        vec![Series::new("path", ellipse, 0).travel()],
    )
    .equal_aspect();
    let fig = render(&Figure::new("", vec![panel])).unwrap();
    let p = &fig.panels[0];
    assert!((p.plot.width() / p.plot.height() - 2.0).abs() < 1e-9);
    // a start dot and two arrowheads
    assert_eq!(p.marks.len(), 3);
    assert!(p.legend_is_clear());
    // tenth-pixel coordinates behind the display size
    assert!(
        fig.svg
            .starts_with(&format!("<svg width=\"{}\"", fig.size.0))
    );
    assert!(
        fig.svg
            .contains(&format!("viewBox=\"0 0 {} ", fig.size.0 * 10.0))
    );
}
