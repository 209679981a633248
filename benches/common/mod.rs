//! What the benches share with scripts/bench: where they write for it, and the chain
//! sizes it asks for.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// target/bench ($CARGO_TARGET_DIR/bench when it is set), made if missing.
pub fn output_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| manifest.join("target"), |t| manifest.join(t));
    let dir = target.join("bench");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The numbers of joints in ROBOFMU_BENCH_CHAINS ("2,6,12", none where it is unset): the
/// seeded chains of tests/common/random_chain.rs to bench, each named `chain<n>`.
pub fn chain_sizes() -> Vec<usize> {
    std::env::var("ROBOFMU_BENCH_CHAINS")
        .unwrap_or_default()
        .split(',')
        .filter(|n| !n.trim().is_empty())
        .map(|n| {
            n.trim()
                .parse()
                .expect("ROBOFMU_BENCH_CHAINS holds numbers of joints")
        })
        .collect()
}
