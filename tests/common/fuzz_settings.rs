//! What the fuzz tests read from the environment: how many cases to run and the seed.

#![allow(dead_code)]

/// The value of environment variable `name`, or `default` where it is unset or does
/// not parse.
pub fn from_env<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// ROBOFMU_FUZZ_SEED, so that a failing run can be repeated.
pub fn seed() -> u64 {
    from_env("ROBOFMU_FUZZ_SEED", 20261215)
}
