//! "Did you mean": the names closest to one that is not among them (a robot's links and
//! joints, a system's components and their variables).

/// The candidates closest to `name` (compared without case, `-` as `_`), if within a
/// normalised edit distance of 0.3: the nearest ones only, at most three.
pub fn close_names<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let folded = |s: &str| s.to_lowercase().replace('-', "_");
    let wanted = folded(name);
    let mut scored: Vec<(f64, &str)> = candidates
        .into_iter()
        .filter(|c| *c != name)
        .map(|c| {
            let distance = 1.0 - strsim::normalized_levenshtein(&wanted, &folded(c));
            (distance, c)
        })
        .filter(|(distance, _)| *distance <= 0.3)
        .collect();
    scored.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(b.1)));
    scored.dedup_by(|a, b| a.1 == b.1);
    let nearest = scored.first().map_or(0.0, |s| s.0);
    scored
        .into_iter()
        .take_while(|s| s.0 <= nearest + 1e-12)
        .take(3)
        .map(|(_, c)| c.to_string())
        .collect()
}

/// " (did you mean 'a' or 'b'?)" for a message, or nothing.
pub fn did_you_mean(close: &[String]) -> String {
    match close {
        [] => String::new(),
        [one] => format!(" (did you mean '{one}'?)"),
        [first @ .., last] => {
            let first: Vec<String> = first.iter().map(|c| format!("'{c}'")).collect();
            format!(" (did you mean {} or '{last}'?)", first.join(", "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_and_typos_are_close_and_other_names_are_not() {
        let links = ["panda_link0", "panda_link8", "panda_hand", "base_link"];
        assert_eq!(close_names("Panda_Link8", links), ["panda_link8"]);
        assert_eq!(close_names("panda_link9", links), ["panda_link0", "panda_link8"]);
        assert_eq!(close_names("panda_hnad", links), ["panda_hand"]);
        assert!(close_names("gripper", links).is_empty());
        assert_eq!(did_you_mean(&[]), "");
        assert_eq!(
            did_you_mean(&["a".into(), "b".into(), "c".into()]),
            " (did you mean 'a', 'b' or 'c'?)"
        );
    }
}
