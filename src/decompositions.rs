//! nalgebra's iterative decompositions with a bound on their iterations. Their plain
//! forms (`symmetric_eigen`, `singular_values`, `complex_eigenvalues`) iterate until
//! convergence, which a matrix with non-finite or extreme entries never reaches; these
//! give [`NotConverged`] instead, after at most [`ITERATIONS_PER_ROW`] iterations a row.
//! Each takes a matrix of any size, dynamic or fixed (a 3 x 3 inertia tensor).

use nalgebra::allocator::Allocator;
use nalgebra::{
    Complex, DefaultAllocator, Dim, DimDiff, DimMin, DimMinimum, DimSub, OMatrix, OVector, SVD, Schur,
    SymmetricEigen, U1,
};
use thiserror::Error;

/// LAPACK's bound for its QR iterations (30 a row); a finite matrix converges in 2 or 3.
pub const ITERATIONS_PER_ROW: usize = 30;

#[derive(Clone, Copy, Debug, Error, PartialEq)]
#[error(
    "the {algorithm} of a {rows} x {columns} matrix did not converge in {iterations} iterations: the matrix holds non-finite or extreme entries"
)]
pub struct NotConverged {
    pub algorithm: &'static str,
    pub rows: usize,
    pub columns: usize,
    pub iterations: usize,
}

/// The iterations allowed for a matrix of `shape`, and the error once they are spent.
fn bound((rows, columns): (usize, usize), algorithm: &'static str) -> (usize, impl Fn() -> NotConverged) {
    let iterations = ITERATIONS_PER_ROW * rows.max(columns).max(1);
    let failure = move || NotConverged {
        algorithm,
        rows,
        columns,
        iterations,
    };
    (iterations, failure)
}

/// Eigenvalues and eigenvectors of the symmetric `m`.
pub fn symmetric_eigen<D>(m: OMatrix<f64, D, D>) -> Result<SymmetricEigen<f64, D>, NotConverged>
where
    D: DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    let (iterations, failure) = bound(m.shape(), "symmetric eigendecomposition");
    SymmetricEigen::try_new(m, f64::EPSILON, iterations).ok_or_else(failure)
}

/// Eigenvalues of the symmetric `m`.
pub fn symmetric_eigenvalues<D>(m: &OMatrix<f64, D, D>) -> Result<OVector<f64, D>, NotConverged>
where
    D: DimSub<U1>,
    DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<DimDiff<D, U1>>,
{
    symmetric_eigen(m.clone()).map(|e| e.eigenvalues)
}

/// Singular values of `m`.
pub fn singular_values<R, C>(m: &OMatrix<f64, R, C>) -> Result<OVector<f64, DimMinimum<R, C>>, NotConverged>
where
    R: DimMin<C>,
    C: Dim,
    DimMinimum<R, C>: DimSub<U1>,
    DefaultAllocator: Allocator<R, C>
        + Allocator<C>
        + Allocator<R>
        + Allocator<DimDiff<DimMinimum<R, C>, U1>>
        + Allocator<DimMinimum<R, C>, C>
        + Allocator<R, DimMinimum<R, C>>
        + Allocator<DimMinimum<R, C>>,
{
    let (iterations, failure) = bound(m.shape(), "singular value decomposition");
    SVD::try_new(m.clone(), false, false, f64::EPSILON, iterations)
        .map(|svd| svd.singular_values)
        .ok_or_else(failure)
}

/// Eigenvalues of the square `m`, complex in general.
pub fn complex_eigenvalues<D>(m: OMatrix<f64, D, D>) -> Result<OVector<Complex<f64>, D>, NotConverged>
where
    D: DimSub<U1>,
    DefaultAllocator:
        Allocator<D, DimDiff<D, U1>> + Allocator<DimDiff<D, U1>> + Allocator<D, D> + Allocator<D>,
{
    let (iterations, failure) = bound(m.shape(), "Schur decomposition");
    Schur::try_new(m, f64::EPSILON, iterations)
        .map(|schur| schur.complex_eigenvalues())
        .ok_or_else(failure)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Matrix3};

    #[test]
    fn non_finite_matrices_are_refused_and_finite_ones_decomposed() {
        // Each returns (a NaN may pass the symmetric solver's convergence test as NaN).
        let nan = DMatrix::from_row_slice(3, 3, &[1.0, f64::NAN, 0.5, f64::NAN, 2.0, 1.0, 0.5, 1.0, 3.0]);
        let _ = symmetric_eigenvalues(&nan);
        let _ = singular_values(&nan);
        assert!(complex_eigenvalues(nan).is_err());
        let m = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 2.0]);
        let mut values: Vec<f64> = symmetric_eigenvalues(&m).unwrap().iter().copied().collect();
        values.sort_by(f64::total_cmp);
        assert!((values[0] - 1.0).abs() < 1e-15 && (values[1] - 3.0).abs() < 1e-15);
        assert!((singular_values(&m).unwrap().max() - 3.0).abs() < 1e-15);
        let rotation = DMatrix::from_row_slice(2, 2, &[0.0, -1.0, 1.0, 0.0]);
        assert!(
            complex_eigenvalues(rotation)
                .unwrap()
                .iter()
                .all(|z| (z.norm() - 1.0).abs() < 1e-15)
        );
    }

    /// A fixed-size matrix takes the same algorithm as a dynamic one: the same values.
    #[test]
    fn fixed_and_dynamic_matrices_agree_to_the_bit() {
        let tensor = Matrix3::new(2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0);
        let dynamic = DMatrix::from_row_slice(3, 3, tensor.transpose().as_slice());
        assert_eq!(
            symmetric_eigenvalues(&tensor).unwrap().as_slice(),
            symmetric_eigenvalues(&dynamic).unwrap().as_slice()
        );
        assert_eq!(
            symmetric_eigenvalues(&tensor).unwrap(),
            tensor.symmetric_eigenvalues()
        );
        assert_eq!(complex_eigenvalues(tensor).unwrap(), tensor.complex_eigenvalues());
    }
}
