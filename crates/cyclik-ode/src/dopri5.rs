//! Dormand–Prince 5(4) (Solving ODE I, §II.5, the code dopri5.f) with
//! Shampine's 4th-order continuous extension; FSAL.

use crate::Stats;
use crate::adaptive::{Pair, fsal_stages};
use crate::observer::DenseRef;
use crate::stage::Runner;
use crate::work::Work;
use crate::{OdeError, System};

const DOPRI5_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DOPRI5_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // the weights b: stage 6 is the FSAL evaluation at the new point
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b − b̂ of DOPRI5 (7 stages, the last being FSAL).
const DOPRI5_E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Shampine's 4th-order continuous extension of DOPRI5: y(t_old + θh) =
/// y_old + h Σ_s K_s Σ_p P[s][p] θ^(p+1).
const DOPRI5_P: [[f64; 4]; 7] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [
        0.0,
        -1754552775.0 / 470086768.0,
        14199869525.0 / 1410260304.0,
        -10690763975.0 / 1880347072.0,
    ],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [
        0.0,
        -282668133.0 / 205662961.0,
        2019193451.0 / 616988883.0,
        -1453857185.0 / 822651844.0,
    ],
    [
        0.0,
        40617522.0 / 29380423.0,
        -110615467.0 / 29380423.0,
        69997945.0 / 29380423.0,
    ],
];

/// The DOPRI5 pair.
pub(crate) struct Dopri5;

/// Stages per step (stage 6 is the FSAL evaluation at the new point).
const STAGES: usize = 6;

impl Pair for Dopri5 {
    fn err_order(&self) -> f64 {
        4.0
    }

    fn factor_bounds(&self) -> (f64, f64) {
        (0.2, 10.0)
    }

    fn stages<const DIM: usize, S: System + ?Sized, X: Runner>(
        &self,
        w: &mut Work,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<usize, OdeError<S::Stop>> {
        fsal_stages::<DIM, _, X>(w, sys, t, y, h, STAGES, |s| {
            (DOPRI5_C[s], &DOPRI5_A[s][..s])
        })
    }

    fn errors<const DIM: usize, const K: usize>(&self, w: &Work, h: f64) -> [f64; K] {
        crate::adaptive::rms_errors::<DIM, K>(w, h, crate::stage::Row::Dense(&DOPRI5_E))
    }

    fn new_point_finite<const DIM: usize>(&self, w: &Work) -> bool {
        let n = w.n::<DIM>();
        w.k[STAGES * n..(STAGES + 1) * n]
            .iter()
            .all(|v| v.is_finite())
    }

    fn accept<const DIM: usize, S: System + ?Sized>(
        &self,
        w: &mut Work,
        _sys: &mut S,
        _t: f64,
        _y: &[f64],
        _h: f64,
        dense: bool,
        _last: bool,
        _stats: &mut Stats,
    ) -> Result<bool, OdeError<S::Stop>> {
        if dense {
            let n = w.n::<DIM>();
            for p in 0..4 {
                for i in 0..n {
                    let mut acc = 0.0;
                    for s in 0..7 {
                        acc += w.k[s * n + i] * DOPRI5_P[s][p];
                    }
                    w.dense[p * n + i] = acc;
                }
            }
        }
        Ok(true)
    }

    fn dense<'a>(&self, w: &'a Work, h: f64) -> DenseRef<'a> {
        DenseRef::Poly4 { q: &w.dense, h }
    }

    fn advance<const DIM: usize>(&self, w: &mut Work, _last: bool) {
        // FSAL: the last stage is the first of the next step
        let n = w.n::<DIM>();
        w.k.copy_within(STAGES * n..(STAGES + 1) * n, 0);
    }
}
