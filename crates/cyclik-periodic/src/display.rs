//! Numbers as people read them, for messages and reports.

/// A number for people: 8 significant digits, in fixed notation between
/// 1e-4 and 1e6 and in exponent notation outside (so that neither 2.455e0
/// nor 0.0000000000001 is printed), "0" for zero, "not finite" otherwise.
pub fn human(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return "not finite".into();
    }
    let a = v.abs();
    if (1e-4..1e6).contains(&a) {
        let digits = (7 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{v:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{v:.7e}");
        // 1.2340000e-9 → 1.234e-9
        match s.split_once('e') {
            Some((m, e)) => {
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.')
                } else {
                    m
                };
                format!("{m}e{e}")
            }
            None => s,
        }
    }
}

/// A vector for people: (a, b, c) with [`human`] numbers.
pub fn human_vec(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| human(*x)).collect();
    format!("({})", parts.join(", "))
}
