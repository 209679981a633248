//! The torque panel's axis and limit lines: the axis spans the torques, not the limits
//! (a limit ten times the torques would flatten them), and a limit is drawn only when it
//! lies within half the torques' range beyond them; the others are named as off scale.
//! Joints with the same limit share one line.

/// One limit value and the joints that have it, with the side(s) the axis shows.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitGroup {
    /// 0-based joint indices.
    pub joints: Vec<usize>,
    /// tau_max > 0: the limits are +-value.
    pub value: f64,
    pub upper_drawn: bool,
    pub lower_drawn: bool,
}

#[derive(Debug)]
pub struct TorqueScale {
    /// The axis range, padded.
    pub range: (f64, f64),
    pub groups: Vec<LimitGroup>,
}

/// A limit this far beyond the data (in the data's range) is still drawn.
const REACH: f64 = 0.5;
/// The axis' margin around what it shows, in its range.
const PAD: f64 = 0.05;

/// The axis of torques spanning `data` (lo, hi) and the groups of the finite `limits`
/// (tau_max per joint), in the order the values first appear.
pub fn torque_scale(data: (f64, f64), limits: &[f64]) -> TorqueScale {
    let (lo, hi) = data;
    // A flat run still gets a readable axis.
    let span = (hi - lo).max(1e-9 * lo.abs().max(hi.abs()).max(1e-300));
    let within = |v: f64| v >= lo - REACH * span && v <= hi + REACH * span;
    let mut groups: Vec<LimitGroup> = Vec::new();
    for (j, &limit) in limits.iter().enumerate() {
        if !limit.is_finite() {
            continue;
        }
        match groups
            .iter_mut()
            .find(|g| (g.value - limit).abs() <= 1e-9 * limit.abs())
        {
            Some(group) => group.joints.push(j),
            None => groups.push(LimitGroup {
                joints: vec![j],
                value: limit,
                upper_drawn: within(limit),
                lower_drawn: within(-limit),
            }),
        }
    }
    let drawn = groups.iter().flat_map(|g| {
        [(g.upper_drawn, g.value), (g.lower_drawn, -g.value)]
            .into_iter()
            .filter(|(d, _)| *d)
            .map(|(_, v)| v)
    });
    let (lo, hi) = drawn.fold((lo, hi.max(lo + span)), |(a, b), v| (a.min(v), b.max(v)));
    let pad = PAD * (hi - lo);
    TorqueScale {
        range: (lo - pad, hi + pad),
        groups,
    }
}

impl LimitGroup {
    /// What the drawn line(s) state, e.g. "|tau[1-4]| ≤ 87" (None: nothing drawn).
    pub fn drawn_label(&self, name: &str) -> Option<String> {
        self.statement(name, self.upper_drawn, self.lower_drawn)
    }

    /// What the axis cannot show, e.g. "tau[2] ≥ -35".
    pub fn off_scale_label(&self, name: &str) -> Option<String> {
        self.statement(name, !self.upper_drawn, !self.lower_drawn)
    }

    fn statement(&self, name: &str, upper: bool, lower: bool) -> Option<String> {
        let joints = joint_set(name, &self.joints);
        let value = format_value(self.value);
        match (upper, lower) {
            (true, true) => Some(format!("|{joints}| ≤ {value}")),
            (true, false) => Some(format!("{joints} ≤ {value}")),
            (false, true) => Some(format!("{joints} ≥ −{value}")),
            (false, false) => None,
        }
    }
}

/// `name[1-4, 6]` for the 0-based joints [0, 1, 2, 3, 5].
fn joint_set(name: &str, joints: &[usize]) -> String {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for &j in joints {
        match runs.last_mut() {
            Some((_, last)) if *last + 1 == j => *last = j,
            _ => runs.push((j, j)),
        }
    }
    let runs: Vec<String> = runs
        .iter()
        .map(|&(a, b)| match b - a {
            0 => format!("{}", a + 1),
            1 => format!("{}, {}", a + 1, b + 1),
            _ => format!("{}-{}", a + 1, b + 1),
        })
        .collect();
    format!("{name}[{}]", runs.join(", "))
}

/// Four significant digits, no trailing zeros: 87, 0.4, 186.4.
pub fn format_value(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs().log10().floor();
    if !(-4.0..6.0).contains(&magnitude) {
        return format!("{v:.3e}");
    }
    let decimals = (3.0 - magnitude).max(0.0) as usize;
    let text = format!("{v:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axis_spans_the_torques_and_far_limits_are_off_scale() {
        // The Panda's shape: 87 N m at joints 1-4, 12 N m at 5-7, torques in -10..22.
        let limits = [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0];
        let scale = torque_scale((-10.0, 22.0), &limits);
        assert_eq!(scale.groups.len(), 2);
        let (far, near) = (&scale.groups[0], &scale.groups[1]);
        assert_eq!(
            (far.joints.as_slice(), far.upper_drawn, far.lower_drawn),
            (&[0, 1, 2, 3][..], false, false)
        );
        assert_eq!(
            (near.joints.as_slice(), near.upper_drawn, near.lower_drawn),
            (&[4, 5, 6][..], true, true)
        );
        assert_eq!(far.off_scale_label("tau").as_deref(), Some("|tau[1-4]| ≤ 87"));
        assert_eq!(far.drawn_label("tau"), None);
        assert_eq!(near.drawn_label("tau").as_deref(), Some("|tau[5-7]| ≤ 12"));
        let (lo, hi) = scale.range;
        assert!(lo <= -12.0 && hi >= 22.0 && hi - lo <= 1.1 * 34.0, "{lo}..{hi}");
    }

    #[test]
    fn a_limit_near_one_side_is_drawn_there_and_the_other_side_named() {
        // A gravity-holding joint: torques 25..37 against +-40.
        let scale = torque_scale((25.0, 37.0), &[40.0, f64::INFINITY]);
        let group = &scale.groups[0];
        assert!(group.upper_drawn && !group.lower_drawn);
        assert_eq!(group.drawn_label("tau").as_deref(), Some("tau[1] ≤ 40"));
        assert_eq!(group.off_scale_label("tau").as_deref(), Some("tau[1] ≥ −40"));
        assert_eq!(scale.groups.len(), 1, "an infinite limit has no line");
        assert!(scale.range.1 >= 40.0 && scale.range.0 <= 25.0 && scale.range.0 > 0.0);
    }

    #[test]
    fn small_torques_keep_their_own_axis() {
        // SO-101: 0.4 N m torques, 3 N m limits.
        let scale = torque_scale((0.0, 0.41), &[3.0; 5]);
        assert!(scale.range.1 - scale.range.0 < 0.5, "{:?}", scale.range);
        assert_eq!(
            scale.groups[0].off_scale_label("tau").as_deref(),
            Some("|tau[1-5]| ≤ 3")
        );
    }

    #[test]
    fn joint_sets_and_values_read_short() {
        assert_eq!(joint_set("tau", &[0, 1, 2, 3, 5]), "tau[1-4, 6]");
        assert_eq!(joint_set("tau", &[0, 1, 4]), "tau[1, 2, 5]");
        assert_eq!(format_value(87.0), "87");
        assert_eq!(format_value(186.4), "186.4");
        assert_eq!(format_value(0.40000001), "0.4");
        assert_eq!(format_value(2.5e7), "2.500e7");
    }
}
