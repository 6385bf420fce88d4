//! Observers of accepted steps: [`Observer`], the [`StepView`] they see with
//! its continuous extension, [`Sampler`] and [`NoObserver`].

/// One accepted step, as an [`Observer`] sees it.
pub struct StepView<'a> {
    /// start of the step
    pub t_old: f64,
    /// end of the step
    pub t: f64,
    /// state at `t_old`
    pub y_old: &'a [f64],
    /// state at `t`
    pub y: &'a [f64],
    pub(crate) dense: Option<DenseRef<'a>>,
}

/// The continuous extension of one step, in the form its method builds.
pub(crate) enum DenseRef<'a> {
    /// Dopri5: y_old + h Σ_p q_p θ^(p+1), with q stored row per power (4 rows)
    Poly4 { q: &'a [f64], h: f64 },
    /// Dop853: Hairer's nested form with 7 coefficient rows
    Dop853 { f: &'a [f64] },
    /// Verner: y_old + Σ_p q_p θ^(p+1), h folded into q (`rows` rows, one per power)
    Poly { q: &'a [f64], rows: usize },
}

impl StepView<'_> {
    /// Whether [`StepView::interpolate`] is available (the observer asked for it
    /// and the method has a continuous extension).
    pub fn has_dense(&self) -> bool {
        self.dense.is_some()
    }

    /// The continuous extension at `t` in [t_old, t], written into `out`.
    /// Returns false (and leaves `out` alone) when there is no dense output.
    pub fn interpolate(&self, t: f64, out: &mut [f64]) -> bool {
        let n = self.y.len();
        let h = self.t - self.t_old;
        let x = if h != 0.0 { (t - self.t_old) / h } else { 1.0 };
        match &self.dense {
            None => return false,
            Some(DenseRef::Poly4 { q, h }) => {
                for i in 0..n {
                    // Horner in θ: θ (q0 + θ (q1 + θ (q2 + θ q3)))
                    let mut acc = 0.0;
                    for p in (0..4).rev() {
                        acc = acc * x + q[p * n + i];
                    }
                    out[i] = self.y_old[i] + h * x * acc;
                }
            }
            Some(DenseRef::Poly { q, rows }) => {
                for i in 0..n {
                    // Horner in θ: θ (q0 + θ (q1 + … + θ q_{rows−1}))
                    let mut acc = 0.0;
                    for p in (0..*rows).rev() {
                        acc = acc * x + q[p * n + i];
                    }
                    out[i] = self.y_old[i] + x * acc;
                }
            }
            Some(DenseRef::Dop853 { f }) => {
                // y_old + x(F0 + (1−x)(F1 + x(F2 + (1−x)(F3 + …))))
                let rows = 7;
                for i in 0..n {
                    let mut acc = 0.0;
                    for r in (0..rows).rev() {
                        acc += f[r * n + i];
                        acc *= if r % 2 == 0 { x } else { 1.0 - x };
                    }
                    out[i] = self.y_old[i] + acc;
                }
            }
        }
        true
    }
}

/// Sees every accepted step.
pub trait Observer {
    /// Whether the observer needs the continuous extension (it costs DOP853
    /// three extra evaluations per step, Vern7 five and Vern9 nine, plus the
    /// derivative at the end of the last step; DOPRI5 none).
    fn wants_dense(&self) -> bool {
        false
    }
    /// Called after each accepted step.
    fn step(&mut self, step: &StepView<'_>);
}

/// An observer that observes nothing: the cheapest.
pub struct NoObserver;

impl Observer for NoObserver {
    fn step(&mut self, _: &StepView<'_>) {}
}

/// Samples the solution at requested times (sorted ascending, within the
/// interval) from the dense output.
#[derive(Clone, Debug, Default)]
pub struct Sampler {
    times: Vec<f64>,
    next: usize,
    /// `values[k]` is the state at `times[k]`
    pub values: Vec<Vec<f64>>,
}

impl Sampler {
    /// A sampler for the given (ascending) times.
    pub fn new(times: Vec<f64>) -> Self {
        Self {
            values: Vec::with_capacity(times.len()),
            times,
            next: 0,
        }
    }
    /// The requested times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }
}

impl Observer for Sampler {
    fn wants_dense(&self) -> bool {
        true
    }
    fn step(&mut self, s: &StepView<'_>) {
        let (lo, hi) = (s.t_old.min(s.t), s.t_old.max(s.t));
        while self.next < self.times.len() {
            let t = self.times[self.next];
            if t > hi {
                break; // a later step's
            }
            let mut v = vec![0.0; s.y.len()];
            if t < lo || !s.interpolate(t, &mut v) {
                // before the interval, or no dense output: nearest end point
                v.copy_from_slice(if (t - s.t_old).abs() < (t - s.t).abs() {
                    s.y_old
                } else {
                    s.y
                });
            }
            self.values.push(v);
            self.next += 1;
        }
    }
}

/// Several observers at once.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn wants_dense(&self) -> bool {
        self.0.wants_dense() || self.1.wants_dense()
    }
    fn step(&mut self, s: &StepView<'_>) {
        self.0.step(s);
        self.1.step(s);
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn wants_dense(&self) -> bool {
        (**self).wants_dense()
    }
    fn step(&mut self, s: &StepView<'_>) {
        (**self).step(s)
    }
}
