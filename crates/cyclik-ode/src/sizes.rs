//! The state lengths a driver is compiled for: a system names them
//! ([`crate::System::SIZES`], [`crate::LaneSystem::DIM`]) and [`sized!`]
//! picks the driver of that length, every other length's copy left out at
//! compile time.

/// The longest state a driver is compiled for; a longer one runs the
/// driver sized at run time (same results, loops of unknown trip count).
pub(crate) const LONGEST: usize = 160;

#[cfg(test)]
thread_local! {
    /// The length the last driver started on this thread was compiled for
    /// (0: the run-time length), for the tests of the dispatch.
    pub(crate) static CHOSEN: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
}

/// Whether `sizes` names `d`, in a constant.
pub(crate) const fn names(sizes: &[usize], d: usize) -> bool {
    let mut i = 0;
    while i < sizes.len() {
        if sizes[i] == d && d <= LONGEST {
            return true;
        }
        i += 1;
    }
    false
}

/// `sized!(D => wanted, n, call)` returns `call` with the constant `D`
/// bound to `n` when `n` is one of 1 ..= [`LONGEST`] and `wanted` (a
/// constant expression in `D`, evaluated once the generics are known)
/// holds for it; else it falls through. Each length is tested in an inline
/// `const` block, so a length not wanted compiles to nothing: one copy of
/// the driver per wanted length, not one per length listed.
macro_rules! sized {
    ($d:ident => $wanted:expr, $n:expr, $call:expr) => {
        $crate::sizes::sized!(@each $d, $wanted, $n, $call;
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30
            31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57
            58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84
            85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108
            109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128
            129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148
            149 150 151 152 153 154 155 156 157 158 159 160)
    };
    (@each $d:ident, $wanted:expr, $n:expr, $call:expr; $($len:literal)*) => {
        $({
            const $d: usize = $len;
            if const { $wanted } {
                if $n == $d {
                    return $call;
                }
            }
        })*
    };
}
pub(crate) use sized;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_macro_lists_every_length_up_to_the_longest() {
        fn pick<const W: usize>(n: usize) -> Option<usize> {
            sized!(D => D == W, n, Some(D));
            None
        }
        assert_eq!(pick::<1>(1), Some(1));
        assert_eq!(pick::<LONGEST>(LONGEST), Some(LONGEST));
        assert_eq!(pick::<7>(8), None);
        assert!(names(&[7, 13], 13) && !names(&[7, 13], 14));
        assert!(!names(&[LONGEST + 1], LONGEST + 1));
    }

    fn decay(_t: f64, y: &[f64], dy: &mut [f64]) {
        for (d, v) in dy.iter_mut().zip(y) {
            *d = -v;
        }
    }

    /// The driver a solve ran: compiled for the length its system names,
    /// else the run-time one.
    fn chosen<S: crate::System<Stop = std::convert::Infallible>>(
        method: crate::Method,
        mut sys: S,
        len: usize,
    ) -> Option<usize> {
        let mut y = vec![1.0; len];
        crate::Integrator::new(method, len)
            .integrate(
                &mut sys,
                0.0,
                &mut y,
                1.0,
                &crate::Options::tol(1e-8),
                &mut crate::NoObserver,
            )
            .unwrap();
        CHOSEN.with(|c| c.get())
    }

    #[test]
    fn a_system_runs_the_driver_compiled_for_the_length_it_names() {
        use crate::{Method, OfLength};
        for method in [Method::Dopri5, Method::Dop853, Method::Vern7, Method::Vern9] {
            assert_eq!(
                chosen(method, decay, 7),
                Some(0),
                "{method:?}: a plain closure"
            );
            assert_eq!(
                chosen(method, OfLength::<7, _>(decay), 7),
                Some(7),
                "{method:?}"
            );
            assert_eq!(
                chosen(method, OfLength::<29, _>(decay), 29),
                Some(29),
                "{method:?}"
            );
            // beyond the longest length compiled: the run-time driver
            assert_eq!(
                chosen(method, OfLength::<{ LONGEST + 1 }, _>(decay), LONGEST + 1),
                Some(0),
                "{method:?}"
            );
        }
    }
}
