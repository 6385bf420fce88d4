//! Lanes against a failure in one of them: the lane adapter's finiteness test.

use cyclik_ode::{LaneIntegrator, LaneStops, LaneSystem, Method, OdeError, Options};

/// Lane 1's derivative turns NaN after t = 0.5 (a square root of 0.5 − t);
/// lanes 0, 2 and 3 decay.
struct Breaks;
impl LaneSystem<4> for Breaks {
    type Stop = &'static str;
    fn rhs(
        &mut self,
        t: f64,
        y: &[[f64; 4]],
        dy: &mut [[f64; 4]],
        _: &mut LaneStops<&'static str, 4>,
    ) {
        dy[0] = [-y[0][0], (0.5 - t).sqrt(), -2.0 * y[0][2], -0.5 * y[0][3]];
    }
}

#[test]
fn a_lane_that_turns_non_finite_is_masked_and_the_others_go_on() {
    let mut y = [[1.0; 4]];
    let run = LaneIntegrator::<4>::new(Method::Vern9, 1)
        .integrate(&mut Breaks, 0.0, &mut y, 2.0, &Options::tol(1e-10))
        .unwrap();
    assert!(
        matches!(run.lanes[1], Err(OdeError::NonFinite { t }) if t > 0.5 && t < 0.6),
        "{:?}",
        run.lanes[1]
    );
    for (l, a) in [(0, -1.0f64), (2, -2.0), (3, -0.5)] {
        assert!(run.lanes[l].is_ok(), "lane {l}: {:?}", run.lanes[l]);
        let exact = (2.0 * a).exp();
        assert!(
            (y[0][l] - exact).abs() < 100.0 * 1e-10,
            "lane {l}: {}",
            y[0][l]
        );
    }
}
