//! How many n x n decompositions (eigenvalues, Cholesky factors) the defaults afford at
//! each step: as many as the short chains of real arms need, and for a long chain so
//! many that their cost, about n^3 each, stays near that of 600 at n = 100. The
//! configurations along a path are then those evenly spread along it, the first kept.

/// The budget in units of n^3 (flops over a constant): 600 decompositions at n = 100.
const DENSE_WORK: f64 = 6e8;

/// How many of `wanted` dense n x n decompositions to do, at least `least`.
pub fn dense_count(n: usize, wanted: usize, least: usize) -> usize {
    let affordable = (DENSE_WORK / (n as f64).powi(3)) as usize;
    affordable.clamp(least.min(wanted), wanted)
}

/// Configurations along a path for dense work at n joints: all of them for a short
/// chain, else at least 3 evenly spread, the first (the start) among them.
pub fn spread(configurations: &[Vec<f64>], n: usize) -> impl Iterator<Item = &Vec<f64>> {
    let count = dense_count(n, configurations.len(), 3).max(1);
    let stride = configurations.len().div_ceil(count).max(1);
    configurations.iter().step_by(stride)
}
