//! The figures as a reader sees them: no legend over data, geometry at equal
//! aspect, every curve inside its frame, a log axis for the drift.

use cyclik_cli::reproduce;

#[test]
fn legends_clear_aspect_equal_and_curves_inside() {
    // a coarse sweep: the layout, not the numbers, is under test
    let report = reproduce::compute(201, &mut |_| {}).unwrap();
    let figures = report.figures().unwrap();
    assert_eq!(figures.len(), 12);
    for (name, fig) in &figures {
        assert!(fig.svg.starts_with("<svg"), "{name}");
        for (i, p) in fig.panels.iter().enumerate() {
            assert!(p.legend.is_some(), "{name} panel {i} has no legend");
            assert!(
                p.legend_is_clear(),
                "{name} panel {i}: the legend {:?} covers data",
                p.legend
            );
            if !p.legend_inside {
                let l = p.legend.unwrap();
                assert!(
                    !l.intersects(&p.plot),
                    "{name}: an outside legend overlaps the plot"
                );
            }
            // every curve inside the frame; the geometry clear of it (the
            // time axes of Figs. 3 and 5 run exactly from 0 to T)
            let geometric = ["fig4.svg", "fig6.svg", "fig7.svg"].contains(name);
            let inner = p.plot.inflate(if geometric { -2.0 } else { 0.01 });
            for (a, b) in &p.segments {
                assert!(
                    inner.contains(*a) && inner.contains(*b),
                    "{name} panel {i}: a segment {a:?}–{b:?} leaves the plot {:?}",
                    p.plot
                );
            }
            let per_unit_x = p.plot.width() / (p.x_range.1 - p.x_range.0);
            let per_unit_y = p.plot.height() / (p.y_range.1 - p.y_range.0);
            if ["fig4.svg", "fig6.svg", "fig7.svg"].contains(name) {
                assert!(
                    (per_unit_x / per_unit_y - 1.0).abs() < 1e-9,
                    "{name}: aspect {per_unit_x} vs {per_unit_y} px per unit"
                );
            }
            // the start of each path is marked, and arrowheads show the way
            if ["fig4.svg", "fig6.svg", "fig7.svg"].contains(name) {
                assert!(p.marks.len() >= 3, "{name}: no start dot or arrows");
            }
        }
    }
    let fig8 = &figures[6].1;
    // log axis: the global method's 1e-10 and the local method's 1e-1 both shown
    assert!(fig8.svg.contains("10⁻¹⁰") && fig8.svg.contains("10⁰"));
    let p8 = &fig8.panels[0];
    assert!(
        p8.y_range.0 < -9.0 && p8.y_range.1 > -0.5,
        "{:?}",
        p8.y_range
    );
    // Fig. 7: two panels over the same ranges; a strong start posture
    let f7 = &figures[5].1.panels;
    assert_eq!(f7.len(), 2);
    assert_eq!(f7[0].x_range, f7[1].x_range);
    assert_eq!(f7[0].y_range, f7[1].y_range);
    // smooth curves: coordinates on a tenth-pixel grid behind a viewBox
    let fig4 = &figures[2].1.svg;
    let head = &fig4[..fig4.find('>').unwrap()];
    assert!(head.contains("viewBox=\"0 0 6400 "), "{head}");
    assert!(head.contains("width=\"640\""), "{head}");
    // plain tick labels with a true minus, units on the axes
    assert!(
        fig4.contains(">\n−2\n<") || fig4.contains(">−2<"),
        "no −2 tick in fig4"
    );
    assert!(fig4.contains("θ2 / rad") && fig4.contains("θ3 / rad"));
    assert!(!fig4.contains("-2.0"));
    // every named series has a legend entry in Fig. 7
    let f7svg = &figures[5].1.svg;
    for name in [
        "start posture (t = 0)",
        "arm every T/20",
        "task circle, tip path",
    ] {
        assert!(f7svg.contains(name), "fig7 legend lacks {name}");
    }
}
