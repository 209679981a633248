//! The shipped robots' exported systems, run by the library's master, give the summaries
//! recorded in tests/data/simulate_summaries.json to 12 significant digits: a change of the
//! code's structure changes no number a user sees. Their loops allocate nothing, even when
//! what reports the progress does. A change meant to change them is recorded with
//! ROBOFMU_BLESS=1.

mod common;

use common::{export_closed_loop, library_of_this_build};
use robofmu::kinematics::TaskSpace;
use robofmu::master::allocation_count::CountingAllocator;
use robofmu::master::{Request, Scheme, simulate};
use robofmu::package::FmiVersion;
use robofmu::progress::Progress;
use serde_json::Value;
use std::path::Path;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

const STOP: f64 = 1.5;

/// A progress report that allocates at every call, as a progress bar's label does.
#[derive(Default)]
struct AllocatingProgress(Vec<String>);

impl Progress for AllocatingProgress {
    fn begin(&mut self, stage: &str, total: u64) {
        self.0.push(format!("{stage}: {total}"));
    }

    fn advance(&mut self, steps: u64) {
        self.0.push(steps.to_string());
    }
}
const DIGITS: f64 = 1e-12;

/// `recorded` with the values `actual` has at its keys.
fn refreshed(recorded: &Value, actual: &Value) -> Value {
    match (recorded, actual) {
        (Value::Object(r), Value::Object(a)) => Value::Object(
            r.iter()
                .map(|(key, value)| (key.clone(), refreshed(value, &a[key])))
                .collect(),
        ),
        _ => actual.clone(),
    }
}

/// Every number of `expected` within 12 digits in `actual`, everything else equal.
fn assert_close(expected: &Value, actual: &Value, at: &str) {
    match (expected, actual) {
        (Value::Number(e), Value::Number(a)) => {
            let (e, a) = (e.as_f64().unwrap(), a.as_f64().unwrap());
            assert!(
                (e - a).abs() <= DIGITS * e.abs().max(a.abs()),
                "{at}: {a:e}, recorded {e:e}"
            );
        }
        (Value::Object(e), Value::Object(a)) => {
            for (key, value) in e {
                let actual = a.get(key).unwrap_or_else(|| panic!("{at}.{key} is missing"));
                assert_close(value, actual, &format!("{at}.{key}"));
            }
        }
        (Value::Array(e), Value::Array(a)) => {
            assert_eq!(e.len(), a.len(), "{at}: length");
            for (k, (e, a)) in e.iter().zip(a).enumerate() {
                assert_close(e, a, &format!("{at}[{k}]"));
            }
        }
        _ => assert_eq!(expected, actual, "{at}"),
    }
}

#[test]
fn the_shipped_systems_run_as_recorded() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/simulate_summaries.json");
    let mut recorded: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let bless = std::env::var_os("ROBOFMU_BLESS").is_some();
    let library = library_of_this_build();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path();
    let export = |urdf, task| export_closed_loop(urdf, task, &library, out, &[FmiVersion::Fmi2]);
    let names = [
        export(None, TaskSpace::Pose),
        export(Some("robots/cicese_2dof.urdf"), "planar-xz".parse().unwrap()),
        export(Some("robots/ur5.urdf"), TaskSpace::Pose),
    ];
    for name in names {
        for system in ["System", "DrivenSystem"] {
            let key = format!("{name}_{system}");
            let path = out.join(format!("{key}.ssp"));
            let request = Request {
                system: &path,
                scheme: Scheme::GaussSeidel,
                step: None,
                stop: Some(STOP),
                design: None,
                settings: &[],
                record_every: None,
                // A replay's recording, which must add no allocation to the loop.
                record_interval: Some(1.0 / 60.0),
                settle: None,
                strict: false,
                retry: 0,
                isolation: None,
            };
            let mut progress = AllocatingProgress::default();
            let report = simulate(&request, &mut progress).unwrap();
            if bless {
                recorded[&key] = refreshed(&recorded[&key], &report.to_json());
            }
            assert_close(&recorded[&key], &report.to_json(), &key);
            assert!(!progress.0.is_empty(), "{key}: no progress reported");
            assert_eq!(report.statistics.allocations, 0, "{key}: the loop allocated");
        }
    }
    if bless {
        let text = serde_json::to_string_pretty(&recorded).unwrap();
        std::fs::write(&file, text + "\n").unwrap();
    }
}
