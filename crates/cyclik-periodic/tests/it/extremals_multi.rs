//! The extremals of a vector μ (redundancy above 1, docs/method.md **Every
//! extremal**): Newton from μ = 0, the cube's centre and the lowest samples
//! of H, on the four-link arm (redundancy 2).

use crate::beyond::four_link;
use cyclik_periodic::*;

#[test]
fn a_vector_mu_has_its_extremals_found_by_newton_from_seeds() {
    let p = four_link();
    let w = 2.0;
    let opts = ExtremalOptions::default().range(-w, w).samples(101);
    let s = search_extremals(&p, opts).unwrap();
    let ExtremalMethod::NewtonFromSeeds {
        seeds,
        from_zero,
        from_centre,
        samples_shot,
    } = s.method
    else {
        panic!("{:?}", s.method)
    };
    // μ = 0 is the centre of [−2, 2]²: one start, not two
    assert!((from_zero, from_centre) == (true, false), "{:?}", s.method);
    assert!(
        (2..=16).contains(&seeds) && samples_shot <= 101,
        "{:?}",
        s.method
    );
    let ex = &s.extremals;
    assert!(!ex.is_empty());
    // each a zero closed as a solve closes it (H ≤ 50·tol²), inside the cube,
    // one Newton fixed point: a solve from it to H ≤ 1e-20 moves μ by less
    // than 1e-6 (μ is found to about tol over the slope of Nᵀe)
    for e in ex {
        assert!(e.shot.h <= closing_h_tol(p.tol()), "{:?}", e.shot.mu);
        assert!(e.shot.mu.iter().all(|m| m.abs() <= w), "{:?}", e.shot.mu);
        let n = solve_newton(&p, &e.shot.mu, SearchOptions::new(1e-20)).unwrap();
        assert!(n.converged);
        let moved = n.shot.mu.iter().zip(&e.shot.mu).map(|(a, b)| (a - b).abs());
        assert!(moved.fold(0.0, f64::max) < 1e-6, "{:?}", e.shot.mu);
    }
    // distinct, sorted by μ, the least cost the one global
    for pair in ex.windows(2) {
        assert!(pair[0].shot.mu < pair[1].shot.mu, "{:?}", pair[1].shot.mu);
    }
    let least = ex.iter().map(|e| e.shot.cost).fold(f64::INFINITY, f64::min);
    assert_eq!(ex.iter().filter(|e| e.global).count(), 1);
    assert!(ex.iter().all(|e| e.global == (e.shot.cost == least)));
    // the extremal a solve finds from μ = 0 is among them
    let solved = solve_newton(&p, &[0.0, 0.0], SearchOptions::new(1e-20)).unwrap();
    assert!(solved.converged);
    let near = |e: &Extremal| {
        e.shot
            .mu
            .iter()
            .zip(&solved.shot.mu)
            .all(|(a, b)| (a - b).abs() < 1e-6)
    };
    assert!(ex.iter().any(near), "{:?} not found", solved.shot.mu);
    // one start: μ = 0 alone, and it finds solve's extremal
    let one = search_extremals(&p, opts.seeds(1)).unwrap();
    assert!(
        matches!(
            one.method,
            ExtremalMethod::NewtonFromSeeds {
                seeds: 1,
                from_zero: true,
                from_centre: false,
                ..
            }
        ),
        "{:?}",
        one.method
    );
    // μ = 0 outside [1, 3]²: the centre first
    let off = search_extremals(
        &p,
        ExtremalOptions::default()
            .range(1.0, 3.0)
            .samples(11)
            .seeds(2),
    )
    .unwrap();
    assert!(
        matches!(
            off.method,
            ExtremalMethod::NewtonFromSeeds {
                seeds: 2,
                from_zero: false,
                from_centre: true,
                ..
            }
        ),
        "{:?}",
        off.method
    );
    assert!(
        off.extremals
            .iter()
            .all(|e| e.shot.mu.iter().all(|m| (1.0..=3.0).contains(m)))
    );
    assert_eq!(one.extremals.len(), 1);
    assert!(near(&one.extremals[0]));
    // a scalar μ still brackets its sign changes
    let three = Problem::builder(
        cyclik_kinematics::PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap(),
        Circle::paper(),
    )
    .start(&[0.7854, -0.8488, -1.3143])
    .build()
    .unwrap();
    let b = search_extremals(&three, ExtremalOptions::default()).unwrap();
    // (sign changes at the jumps of Nᵀe too, refined to maxima of H, dropped)
    let ExtremalMethod::Brackets { brackets } = b.method else {
        panic!("{:?}", b.method)
    };
    assert!(brackets >= 5, "{brackets}");
    assert_eq!(b.extremals.len(), 5);
}
