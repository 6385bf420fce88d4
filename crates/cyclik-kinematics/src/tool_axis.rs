//! The tool-axis task (m = 5): the task point's position and the direction
//! of a tool axis, the rotation about that axis left free.
//!
//! The axis is â in the tool frame, a(q) = R(q)·â in the base frame, held
//! at a₀. Its rate ȧ = ω × a is zero exactly when ω has no component
//! across a₀, so the two orientation rows of the Jacobian are the angular
//! velocity's components along e₁ = (a₀ × x̂)/‖a₀ × x̂‖ (ŷ in place of x̂
//! when ‖a₀ × x̂‖ < 1e-6) and e₂ = a₀ × e₁, and J̇q̇ likewise from the
//! angular acceleration. The task's value on those rows is the rotation
//! vector that turns a₀ into a(q), along e₁ and e₂: zero on the task.

use crate::tip::Tip;
use crate::vec3::{self, M3, V3};
use crate::{Jacobian, MAX_TASK, Real};

/// A tool axis held in a direction (see the module's essay). Built from
/// the axis in the tool frame by [`ToolAxis::new`]; the held direction is
/// set from a posture by [`ToolAxis::held_at`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolAxis {
    axis: V3<f64>,
    held: V3<f64>,
    e1: V3<f64>,
    e2: V3<f64>,
}

impl ToolAxis {
    /// The axis `axis` of the tool frame (finite, non-zero; normalised),
    /// held for now along that same direction of the base frame.
    pub fn new(axis: V3<f64>) -> Option<Self> {
        let axis = unit(&axis)?;
        Some(Self::holding(axis, axis))
    }

    /// `held` finite and within 1e-9 of unit length.
    fn holding(axis: V3<f64>, held: V3<f64>) -> Self {
        let unit = vec3::scale(1.0 / vec3::dot(&held, &held).sqrt(), &held);
        let across = |e: V3<f64>| {
            let c = vec3::cross(&unit, &e);
            let l = vec3::dot(&c, &c).sqrt();
            (l >= 1e-6).then(|| vec3::scale(1.0 / l, &c))
        };
        let e1 = across([1.0, 0.0, 0.0])
            .or_else(|| across([0.0, 1.0, 0.0]))
            .expect("a unit vector is across x̂ or ŷ");
        let e2 = vec3::cross(&unit, &e1);
        Self { axis, held, e1, e2 }
    }

    /// The same axis held along `held` (base frame; normalised unless it
    /// is a unit vector to 1e-9, as a chain's rotation R gives it,
    /// `held_at(R·â)`: then kept as it is, so that the posture it came from
    /// deviates by exactly 0); `None` when `held` is not finite or is 0.
    pub fn held_at(&self, held: V3<f64>) -> Option<Self> {
        let len = vec3::dot(&held, &held).sqrt();
        let held = if (len - 1.0).abs() <= 1e-9 {
            held
        } else {
            unit(&held)?
        };
        Some(Self::holding(self.axis, held))
    }

    /// The same task with e₁, e₂ turned by `angle` about a₀ (radians): the
    /// rows change, the motions that follow the task do not.
    pub fn turn_basis(&self, angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self {
            e1: vec3::add(&vec3::scale(c, &self.e1), &vec3::scale(s, &self.e2)),
            e2: vec3::sub(&vec3::scale(c, &self.e2), &vec3::scale(s, &self.e1)),
            ..*self
        }
    }

    /// â, the unit axis in the tool frame.
    pub fn axis(&self) -> V3<f64> {
        self.axis
    }

    /// a₀, the held direction in the base frame.
    pub fn held(&self) -> V3<f64> {
        self.held
    }

    /// (e₁, e₂), the basis across a₀ the orientation rows are taken on.
    pub fn basis(&self) -> (V3<f64>, V3<f64>) {
        (self.e1, self.e2)
    }

    /// The rotation vector that turns a₀ into R·â, along e₁ and e₂ (the
    /// task's value on its orientation rows).
    pub fn deviation(&self, r: &M3<f64>) -> [f64; 2] {
        let a = vec3::mul_mv(r, &self.axis);
        let c = vec3::cross(&self.held, &a);
        let s = vec3::dot(&c, &c).sqrt();
        let angle = s.atan2(vec3::dot(&self.held, &a));
        let w = if s > 0.0 {
            vec3::scale(angle / s, &c)
        } else {
            // a = a₀ (no deviation), or a = −a₀: any axis across a₀
            vec3::scale(angle, &self.e1)
        };
        [vec3::dot(&w, &self.e1), vec3::dot(&w, &self.e2)]
    }

    /// A pose tip's rates (J with 6 rows, J̇q̇ with 6 entries) as the tool
    /// axis task's: the angular rows along e₁ and e₂.
    #[inline(always)]
    pub(crate) fn rows<T: Real>(&self, tip: Tip<T>) -> Tip<T> {
        let (jac6, a6) = (&tip.jacobian, &tip.jdot_qd);
        let n = jac6.cols;
        let mut jac = Jacobian::zeros(5, n);
        let e = [vec3::lift::<T>(&self.e1), vec3::lift::<T>(&self.e2)];
        for j in 0..n {
            for k in 0..3 {
                jac.a[k][j] = jac6.a[k][j];
            }
            let w = [jac6.a[3][j], jac6.a[4][j], jac6.a[5][j]];
            jac.a[3][j] = vec3::dot(&e[0], &w);
            jac.a[4][j] = vec3::dot(&e[1], &w);
        }
        let mut a = [T::zero(); MAX_TASK];
        a[..3].copy_from_slice(&a6[..3]);
        let alpha = [a6[3], a6[4], a6[5]];
        a[3] = vec3::dot(&e[0], &alpha);
        a[4] = vec3::dot(&e[1], &alpha);
        Tip {
            jacobian: jac,
            jdot_qd: a,
            ..tip
        }
    }
}

/// v/‖v‖, scaled by its largest entry first (so that 1e-200 and 1e200
/// normalise); `None` when v is not finite or is 0.
fn unit(v: &V3<f64>) -> Option<V3<f64>> {
    let big = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(big.is_finite() && big > 0.0) {
        return None;
    }
    let w = vec3::scale(1.0 / big, v);
    Some(vec3::scale(1.0 / vec3::dot(&w, &w).sqrt(), &w))
}
