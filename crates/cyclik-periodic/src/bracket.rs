//! A sign change of a scalar function refined inside its bracket by
//! Chandrupatla's method (T. R. Chandrupatla, "A new hybrid quadratic/bisection
//! algorithm for finding the zero of a nonlinear function without using
//! derivatives", Advances in Engineering Software 28, 1997): inverse quadratic
//! interpolation through the two ends and the point dropped last when the
//! three points allow it, bisection when not. It needs no derivative, so a
//! refinement costs plain shots, not shots with their sensitivities, and it
//! keeps the sign change inside the bracket, so a jump (a sign change that is
//! no zero) ends in a collapsed bracket.
//!
//! The method is a state machine: [`Bracket::next`] says where to evaluate,
//! [`Bracket::feed`] takes the value there, and the caller evaluates (and
//! decides when a value is small enough).

/// A bracket [a, b] (in either order) of a sign change, with the point last
/// dropped from it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bracket {
    /// the end evaluated last
    a: f64,
    fa: f64,
    /// the other end (f(b) of the other sign)
    b: f64,
    fb: f64,
    /// the point dropped last: beyond a, outside [a, b]
    c: f64,
    fc: f64,
    /// the next point is a + t (b − a)
    t: f64,
    /// the bracket is collapsed when it is narrower than `rel`·(1 + |x|)
    rel: f64,
}

impl Bracket {
    /// The bracket [lo, hi] with f(lo), f(hi) of opposite signs (neither
    /// zero), and optionally a point `outer` outside it with its value of the
    /// sign of the end it is next to (a neighbouring sample): with it, the
    /// first step interpolates quadratically; without, it is the secant's.
    /// Collapsed below `rel`·(1 + |x|) (at least a few ulps).
    pub(crate) fn new(lo: (f64, f64), hi: (f64, f64), outer: Option<(f64, f64)>, rel: f64) -> Self {
        let (lo, hi) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
        let rel = rel.max(4.0 * f64::EPSILON);
        // the outer point lies beyond a; a is the end next to it
        let (a, b, c) = match outer {
            Some(o) if o.0 < lo.0 && o.1.signum() == lo.1.signum() => (lo, hi, o),
            Some(o) if o.0 > hi.0 && o.1.signum() == hi.1.signum() => (hi, lo, o),
            _ => (lo, hi, (f64::NAN, f64::NAN)),
        };
        let mut br = Self {
            a: a.0,
            fa: a.1,
            b: b.0,
            fb: b.1,
            c: c.0,
            fc: c.1,
            t: 0.5,
            rel,
        };
        let tlim = br.tol() / (br.b - br.a).abs();
        let secant = br.fa / (br.fa - br.fb);
        let t = br.interpolated().unwrap_or(secant);
        br.t = if t.is_finite() { t } else { 0.5 }.clamp(tlim.min(0.5), (1.0 - tlim).max(0.5));
        br
    }

    /// Where to evaluate next (inside the bracket).
    pub(crate) fn next(&self) -> f64 {
        self.a + self.t * (self.b - self.a)
    }

    /// The ends of the bracket, in increasing order.
    #[cfg(test)]
    pub(crate) fn ends(&self) -> (f64, f64) {
        (self.a.min(self.b), self.a.max(self.b))
    }

    /// Takes f at [`Bracket::next`]; false when the bracket has collapsed
    /// (or f is exactly zero there): the sign change is then a point to
    /// within the tolerance.
    pub(crate) fn feed(&mut self, f: f64) -> bool {
        let x = self.next();
        if f.signum() == self.fa.signum() {
            (self.c, self.fc) = (self.a, self.fa);
        } else {
            (self.c, self.fc) = (self.b, self.fb);
            (self.b, self.fb) = (self.a, self.fa);
        }
        (self.a, self.fa) = (x, f);
        let tlim = self.tol() / (self.b - self.c).abs();
        if f == 0.0 || !(tlim <= 0.5) || self.a == self.b {
            return false;
        }
        self.t = self.interpolated().unwrap_or(0.5).clamp(tlim, 1.0 - tlim);
        true
    }

    /// The collapse tolerance at the end of least |f|.
    fn tol(&self) -> f64 {
        let x = if self.fa.abs() < self.fb.abs() {
            self.a
        } else {
            self.b
        };
        self.rel * (1.0 + x.abs())
    }

    /// The inverse quadratic interpolation's t, when the three points allow
    /// it (Chandrupatla's test that f is monotone enough between them).
    fn interpolated(&self) -> Option<f64> {
        let (a, b, c, fa, fb, fc) = (self.a, self.b, self.c, self.fa, self.fb, self.fc);
        let xi = (a - b) / (c - b);
        let phi = (fa - fb) / (fc - fb);
        (phi * phi < xi && (1.0 - phi) * (1.0 - phi) < 1.0 - xi).then(|| {
            fa / (fb - fa) * fc / (fb - fc) + (c - a) / (b - a) * fa / (fc - fa) * fb / (fc - fb)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::Bracket;

    /// Runs the bracket on f to |f| ≤ ftol or collapse; (x, evaluations, zero found).
    fn run(f: impl Fn(f64) -> f64, mut br: Bracket, ftol: f64) -> (f64, usize, bool) {
        for k in 1..=100 {
            let x = br.next();
            let fx = f(x);
            if fx.abs() <= ftol {
                return (x, k, true);
            }
            if !br.feed(fx) {
                return (br.next(), k, false);
            }
        }
        panic!("no end in 100 evaluations");
    }

    #[test]
    fn finds_the_root_of_cos_x_minus_x_in_few_evaluations() {
        let f = |x: f64| x.cos() - x;
        let root = 0.739_085_133_215_160_6;
        for outer in [None, Some((0.0, f(0.0)))] {
            let br = Bracket::new((0.5, f(0.5)), (1.0, f(1.0)), outer, 1e-14);
            let (x, k, zero) = run(f, br, 1e-15);
            assert!(zero && (x - root).abs() < 1e-14, "x = {x}");
            assert!(k <= 6, "{k} evaluations (outer point {outer:?})");
        }
    }

    #[test]
    fn stays_in_the_bracket_and_collapses_on_a_jump() {
        // a sign change that is no zero: f jumps at 0.3
        let f = |x: f64| if x < 0.3 { -1.0 - x } else { 2.0 + x * x };
        let mut br = Bracket::new((0.0, f(0.0)), (1.0, f(1.0)), Some((-0.1, f(-0.1))), 1e-12);
        let mut k = 0;
        loop {
            let x = br.next();
            let (lo, hi) = br.ends();
            assert!(lo < x && x < hi, "{x} outside [{lo}, {hi}]");
            k += 1;
            if !br.feed(f(x)) {
                break;
            }
            assert!(k < 100);
        }
        let (lo, hi) = br.ends();
        assert!(lo <= 0.3 && 0.3 <= hi && hi - lo < 3e-12, "[{lo}, {hi}]");
    }

    #[test]
    fn a_steep_function_still_converges() {
        // exp grows by e^40 over the bracket: interpolation is refused until
        // the bracket is small, then takes over
        let f = |x: f64| (40.0 * x).exp() - 1e10;
        let root = 1e10f64.ln() / 40.0;
        let br = Bracket::new((0.0, f(0.0)), (1.0, f(1.0)), None, 1e-15);
        let (x, k, _) = run(f, br, 0.0);
        assert!((x - root).abs() < 1e-13, "x = {x}, root {root}");
        assert!(k <= 60, "{k} evaluations");
    }
}
