//! What the commands say of the joint limits: the mode and the joints on
//! their limits in the JSON, the warning of `report`, the arcs of `respect`
//! in the text, and the one line when no motion inside was found.

use crate::failure::Failure;
use crate::format::human;
use crate::json::ActiveLimitJson;
use cyclik::periodic::{LimitArc, WithinReached};
use cyclik::{LimitsMode, SpecProblem, StartInfo};

/// The JSON's `limits` (the mode; null for an arm without limits) and
/// `active_limits` of a motion.
pub(crate) fn fill(
    limits: &mut Option<&'static str>,
    active: &mut Vec<ActiveLimitJson>,
    p: &SpecProblem,
    info: &StartInfo,
    (mu, arcs): super::trajectory::Motion<'_>,
) -> Result<(), Failure> {
    if info.limits.iter().all(Option::is_none) {
        return Ok(());
    }
    *limits = Some(info.limits_mode.name());
    if info.limits_mode == LimitsMode::Ignore {
        return Ok(());
    }
    *active = cyclik::bounds::active_limits(p, mu, arcs, &info.narrowed_limits())?
        .into_iter()
        .map(|a| ActiveLimitJson {
            joint: info.joint_names[a.joint].clone(),
            side: a.side.name(),
            t: a.t,
            enter: a.arc.map(|a| a.0),
            leave: a.arc.map(|a| a.1),
        })
        .collect();
    Ok(())
}

/// The one-line warning of `limits = report` when the motion leaves the
/// limits.
pub(crate) fn report_warning(info: &StartInfo, violation: Option<f64>) -> Option<String> {
    let v = violation.filter(|v| *v > 0.0)?;
    (info.limits_mode == LimitsMode::Report).then(|| {
        format!(
            "the motion leaves the joints' limits by up to {} rad (limits report returns it unchanged; limits respect keeps it inside)",
            human(v)
        )
    })
}

/// The text lines of the arcs respect put the motion on (labels `width`
/// wide); nothing when it changed nothing.
pub(crate) fn arcs_text(
    info: &StartInfo,
    arcs: &[LimitArc],
    unconstrained: Option<f64>,
    width: usize,
) -> String {
    if arcs.is_empty() {
        return String::new();
    }
    let mut o = format!(
        "  {:<width$}{}\n",
        "on the limits",
        cyclik::bounds::arcs_line(arcs, &info.joint_names)
    );
    if let Some(c) = unconstrained {
        o.push_str(&format!(
            "  {:<width$}{}  (the free extremal, which leaves the limits)\n",
            "free cost",
            human(c)
        ));
    }
    o
}

/// Why no motion inside the limits was found, in one line (`others`: the
/// other extremals tried after the free one).
pub(crate) fn not_inside(
    info: &StartInfo,
    r: &WithinReached,
    free_cost: f64,
    others: usize,
) -> String {
    format!(
        "no closed motion inside the joint limits was found: joint {} ({}) stays {} rad beyond its {} limit {}of the way from the free extremal's peaks (cost {}) to the limits{}; limits report returns the free motion with its violation, a larger period or another q0 may fit inside",
        r.joint + 1,
        info.joint_names[r.joint],
        human(r.excess.max(0.0)),
        r.side.name(),
        if r.fraction > 0.0 {
            format!("{:.0} % ", 100.0 * r.fraction)
        } else {
            "at the start ".to_string()
        },
        human(free_cost),
        if others > 0 {
            format!(", nor from any of the other {others} extremals of the default mu range")
        } else {
            String::new()
        }
    )
}

/// Why no fully periodic motion inside the limits was found, in one line.
pub(crate) fn periodic_not_inside(
    info: &StartInfo,
    r: &cyclik::periodic::PeriodicReached,
    free_cost: f64,
) -> String {
    let closest = match &r.closest {
        Some(c) => format!(
            "; the closest stayed {} rad beyond joint {} ({})'s {} limit",
            human(c.excess.max(0.0)),
            c.joint + 1,
            info.joint_names[c.joint],
            c.side.name()
        ),
        None => String::new(),
    };
    format!(
        "no fully periodic motion inside the joint limits was found: of {} starts tried on the self-motion set, {} lie inside the limits and none of them gave a closed motion inside{closest} (the free optimum costs {}); limits report returns the free motion with its violation, a larger period or a smaller limit_margin may fit inside",
        r.points,
        r.inside,
        human(free_cost)
    )
}

/// The text's stationary-kind line of a periodic motion respect kept inside.
pub(crate) fn periodic_kind_line(w: &cyclik::periodic::PeriodicWithin) -> String {
    if w.route.is_none() {
        // the search near the free optimum's start (redundancy above 1)
        let (kind, how) = match w.kind {
            Some(k) => (k.name().to_string(), "g = 0 by Newton".to_string()),
            None if w.at_edge => (
                "least found".to_string(),
                "Newton stopped where the start meets a limit".to_string(),
            ),
            None => (
                "no stationary point".to_string(),
                format!("Newton stopped at |g| = {} before g = 0", human(w.g_norm)),
            ),
        };
        format!(
            "{kind} inside the limits, near the free optimum's start ({} of {} starts tried gave a motion inside; {how})",
            w.feasible, w.points
        )
    } else if w.at_edge {
        format!(
            "minimum at the edge of the starts inside the limits (least of {} of {} starts along the self-motion loop, refined): the start rests on a limit",
            w.feasible, w.points
        )
    } else {
        format!(
            "minimum inside the limits (least of {} of {} starts along the self-motion loop, refined)",
            w.feasible, w.points
        )
    }
}
