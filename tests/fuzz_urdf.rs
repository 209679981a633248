//! URDF fuzzing: the shipped robots, the test URDFs, the regression corpus
//! tests/fuzz/urdf/*.urdf and (with ROBOFMU_FUZZ_URDF_DIR) any folder of URDFs, each
//! mutated at random: a number made extreme (NaN, +-inf, 1e308, 5e-324, -1, 0), an
//! element deleted or doubled, a link reference or the root renamed, the text cut
//! short or given stray characters; beside the files, a long random chain (150 joints)
//! is mutated the same way. A number may also be made large but finite (1e5 to 1e300),
//! past the input limits. Every mutant must load or be refused with an error, never
//! panic, within a second; a robot that loads has a finite, positive definite mass
//! matrix and finite forward dynamics at q = 0.
//!
//! Cases: ROBOFMU_FUZZ_URDF_CASES (default 6000); seed: ROBOFMU_FUZZ_SEED.

mod common;

use common::fuzz_settings;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::dynamics::{aba, crba};
use robofmu::{Robot, Workspace};
use std::path::{Path, PathBuf};

const EXTREMES: [&str; 16] = [
    "nan", "inf", "-inf", "1e308", "-1e308", "5e-324", "-1", "0", "1e309", "Infinity", "1e5", "-1e5", "1e12",
    "-1e12", "2e300", "1e100",
];
/// Joints of the random chains fuzzed beside the files.
const LONG_CHAIN: usize = 150;
/// A load, refused or not, takes at most this long (a 1000-link chain loads in 0.05 s).
const LOAD_LIMIT: std::time::Duration = std::time::Duration::from_secs(1);

fn urdfs() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![
        root.join("robots"),
        root.join("tests/data"),
        root.join("tests/fuzz/urdf"),
    ];
    if let Ok(extra) = std::env::var("ROBOFMU_FUZZ_URDF_DIR") {
        dirs.push(extra.into());
    }
    let mut files = Vec::new();
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "urdf") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// Byte ranges of the quoted attribute values that hold numbers.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut at = 0;
    while let Some(open) = text[at..].find('"') {
        let start = at + open + 1;
        let Some(close) = text[start..].find('"') else {
            break;
        };
        let end = start + close;
        let value = &text[start..end];
        if !value.is_empty() && value.split_whitespace().all(|w| w.parse::<f64>().is_ok()) {
            out.push((start, end));
        }
        at = end + 1;
    }
    out
}

/// The spans of the elements named `name` (their start tag to their end).
fn elements(text: &str, name: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let open = format!("<{name} ");
    let close = format!("</{name}>");
    let mut at = 0;
    while let Some(k) = text[at..].find(&open) {
        let start = at + k;
        let end = match (
            text[start..].find("/>"),
            text[start..].find('>'),
            text[start..].find(&close),
        ) {
            (Some(e), Some(g), _) if e + 1 == g => start + e + 2,
            (_, _, Some(c)) => start + c + close.len(),
            _ => break,
        };
        out.push((start, end));
        at = end;
    }
    out
}

fn mutate(text: &str, rng: &mut StdRng) -> String {
    let mut out = text.to_owned();
    for _ in 0..rng.random_range(1..4) {
        out = match rng.random_range(0..8) {
            0..3 => {
                let spots = numbers(&out);
                if spots.is_empty() {
                    continue;
                }
                let (a, b) = spots[rng.random_range(0..spots.len())];
                let words = out[a..b].split_whitespace().count();
                let k = rng.random_range(0..words);
                let replaced: Vec<&str> = out[a..b]
                    .split_whitespace()
                    .enumerate()
                    .map(|(i, w)| {
                        if i == k {
                            EXTREMES[rng.random_range(0..EXTREMES.len())]
                        } else {
                            w
                        }
                    })
                    .collect();
                format!("{}{}{}", &out[..a], replaced.join(" "), &out[b..])
            }
            3 | 4 => {
                let name = [
                    "link", "joint", "inertial", "inertia", "mass", "origin", "axis", "limit", "parent",
                    "child",
                ][rng.random_range(0..10)];
                let spans = elements(&out, name);
                if spans.is_empty() {
                    continue;
                }
                let (a, b) = spans[rng.random_range(0..spans.len())];
                if rng.random_range(0..2) == 0 {
                    format!("{}{}", &out[..a], &out[b..])
                } else {
                    format!("{}{}{}", &out[..b], &out[a..b], &out[b..])
                }
            }
            5 => {
                let names: Vec<usize> = out.match_indices("link=\"").map(|(i, _)| i + 6).collect();
                if names.is_empty() {
                    continue;
                }
                let at = names[rng.random_range(0..names.len())];
                format!("{}x{}", &out[..at], &out[at..])
            }
            6 => {
                let cut = rng.random_range(0..out.len().max(1));
                let mut cut = cut;
                while !out.is_char_boundary(cut) {
                    cut -= 1;
                }
                out[..cut].to_owned()
            }
            _ => {
                let mut at = rng.random_range(0..out.len().max(1));
                while !out.is_char_boundary(at) {
                    at -= 1;
                }
                let stray = ["<", ">", "&", "\"", "]]>", "<rabot>", "\u{0}"][rng.random_range(0..7)];
                format!("{}{stray}{}", &out[..at], &out[at..])
            }
        };
    }
    out
}

/// A robot that loaded can be computed with.
fn check_usable(robot: &Robot) -> Result<(), String> {
    let n = robot.dof();
    let mut ws = Workspace::new(robot);
    let zeros = vec![0.0; n];
    let m = crba(robot, &mut ws, &zeros).clone();
    if m.iter().any(|x| !x.is_finite()) {
        return Err(format!("M(0) is not finite: {m}"));
    }
    if m.clone().cholesky().is_none() {
        return Err(format!("M(0) is not positive definite: {m}"));
    }
    let qdd = aba(robot, &mut ws, &zeros, &zeros, &zeros);
    if qdd.iter().any(|x| !x.is_finite()) {
        return Err(format!("aba at rest is not finite: {qdd}"));
    }
    Ok(())
}

#[test]
fn mutated_urdfs_load_or_are_refused_never_panic() {
    let cases: usize = fuzz_settings::from_env("ROBOFMU_FUZZ_URDF_CASES", 6000);
    let seed = fuzz_settings::seed();
    let files = urdfs();
    assert!(files.len() >= 4, "{files:?}");
    // A tree with several leaves is fuzzed along a chain to each of them.
    let originals: Vec<(PathBuf, String, Option<String>)> = files
        .into_iter()
        .flat_map(|f| {
            let text = std::fs::read_to_string(&f).unwrap();
            let tips = match Robot::from_urdf_str(&text, None) {
                Err(robofmu::model::ModelError::AmbiguousTip(leaves)) => {
                    leaves.into_iter().map(Some).collect()
                }
                _ => vec![None],
            };
            tips.into_iter().map(move |tip| (f.clone(), text.clone(), tip))
        })
        .chain((1..=1).map(|seed| {
            let name = PathBuf::from(format!("random_chain({LONG_CHAIN}, {seed})"));
            (name, common::random_chain::random_chain(LONG_CHAIN, seed), None)
        }))
        .collect();
    let mut rng = StdRng::seed_from_u64(seed);
    let (mut loaded, mut refused) = (0, 0);
    for case in 0..cases {
        let (file, text, tip) = &originals[case % originals.len()];
        let mutant = if case < originals.len() {
            text.clone()
        } else {
            mutate(text, &mut rng)
        };
        let start = std::time::Instant::now();
        let result = std::panic::catch_unwind(|| {
            Robot::from_urdf_str(&mutant, tip.as_deref()).map(|r| (check_usable(&r), r.dof()))
        });
        assert!(
            start.elapsed() < LOAD_LIMIT,
            "case {case} (seed {seed}) from {}: loading took {:?}",
            file.display(),
            start.elapsed()
        );
        match result {
            Err(_) => panic!(
                "case {case} (seed {seed}) from {}: loading panicked; the URDF:\n{mutant}",
                file.display()
            ),
            Ok(Ok((Err(e), _))) => panic!(
                "case {case} (seed {seed}) from {}: it loaded but {e}; the URDF:\n{mutant}",
                file.display()
            ),
            Ok(Ok((Ok(()), _))) => loaded += 1,
            Ok(Err(e)) => {
                assert!(!e.to_string().is_empty());
                refused += 1;
            }
        }
    }
    eprintln!("{cases} URDFs: {loaded} loaded, {refused} refused with an error");
}
