//! Sine and cosine for the hot path, one home for both routes: [`sin_cos`]
//! for one value and [`sin_cos_lanes`] for K lanes, bit for bit the same
//! (one argument reduction, the same fdlibm kernels).

/// sin x and cos x together, to about 1 ulp, for the hot path.
///
/// Sines and cosines are 40 % of a shot's time through the libm call; this
/// shares one argument reduction between the two and inlines. Reduction by
/// the nearest multiple n of π/2 with a two-part π/2 (Cody–Waite: the first
/// part has 33 significant bits, so n·(π/2)₁ is exact for |n| < 2²⁰), then the
/// fdlibm kernels on [−π/4, π/4]. Arguments with |x| ≥ 2¹⁹ (and non-finite
/// ones) go to the standard library.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
    const PIO2_1: f64 = 1.570_796_326_734_125_6; // first 33 bits of π/2
    const PIO2_1T: f64 = 6.077_100_506_506_192e-11; // π/2 − PIO2_1
    if !(x.abs() < 524_288.0) {
        return (x.sin(), x.cos());
    }
    // round to nearest by the 1.5·2⁵² trick: f64::round is a libm call on
    // the baseline x86-64 target (no SSE4.1)
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let n = (x * FRAC_2_PI + SHIFT) - SHIFT;
    let r = (x - n * PIO2_1) - n * PIO2_1T;
    let (s, c) = (kernel_sin(r), kernel_cos(r));
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// fdlibm's __kernel_sin on [−π/4, π/4] (tail term dropped).
#[inline(always)]
pub(crate) fn kernel_sin(x: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_2e-1;
    const S2: f64 = 8.333_333_333_322_49e-3;
    const S3: f64 = -1.984_126_982_985_795e-4;
    const S4: f64 = 2.755_731_370_707_006_8e-6;
    const S5: f64 = -2.505_076_025_340_686_3e-8;
    const S6: f64 = 1.589_690_995_211_55e-10;
    let z = x * x;
    let v = z * x;
    let r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    x + v * (S1 + z * r)
}

/// fdlibm's __kernel_cos on [−π/4, π/4] (tail term dropped).
#[inline(always)]
pub(crate) fn kernel_cos(x: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_2e-2;
    const C2: f64 = -1.388_888_888_887_411e-3;
    const C3: f64 = 2.480_158_728_947_673e-5;
    const C4: f64 = -2.755_731_435_139_066_3e-7;
    const C5: f64 = 2.087_572_321_298_175e-9;
    const C6: f64 = -1.135_964_755_778_819_5e-11;
    let z = x * x;
    let r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

/// [`sin_cos`](crate::sin_cos) of each lane, branch-free: the same reduction
/// and kernels, the quadrant taken from the low bits of the rounding trick's
/// sum and applied by selects and sign flips (exact), so each lane is bit for
/// bit the scalar result. When any lane has |x| ≥ 2¹⁹ or is not finite, every
/// lane goes through the scalar function.
#[inline(always)]
pub fn sin_cos_lanes<const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
    const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
    const PIO2_1: f64 = 1.570_796_326_734_125_6;
    const PIO2_1T: f64 = 6.077_100_506_506_192e-11;
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let (mut s, mut c) = ([0.0; K], [0.0; K]);
    let mut wide = false;
    for v in &x {
        wide |= !(v.abs() < 524_288.0);
    }
    if wide {
        for l in 0..K {
            (s[l], c[l]) = crate::sin_cos(x[l]);
        }
        return (s, c);
    }
    for l in 0..K {
        // SHIFT + n has unit ulp, so its low mantissa bits are n mod 4
        let shifted = x[l] * FRAC_2_PI + SHIFT;
        let n = shifted - SHIFT;
        let quad = shifted.to_bits();
        let r = (x[l] - n * PIO2_1) - n * PIO2_1T;
        let (ks, kc) = (kernel_sin(r), kernel_cos(r));
        let odd = quad & 1 == 1;
        let (a, b) = if odd { (kc, ks) } else { (ks, kc) };
        // quadrant 0: (s, c), 1: (c, −s), 2: (−s, −c), 3: (−c, s)
        let sign_s = (quad & 2) << 62;
        let sign_c = (quad.wrapping_add(1) & 2) << 62;
        s[l] = f64::from_bits(a.to_bits() ^ sign_s);
        c[l] = f64::from_bits(b.to_bits() ^ sign_c);
    }
    (s, c)
}
