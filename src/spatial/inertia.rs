use super::{Force, Motion, Transform, skew};
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::ops::{Add, AddAssign};

/// A rigid-body spatial inertia about the frame origin, stored as mass `m`, first
/// moment `h = m c` (c the centre of mass) and rotational inertia `rotational`
/// about the origin (= I_c - m [c]^2). This form adds componentwise and never divides
/// by the mass, so massless bodies with rotational inertia are exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    pub mass: f64,
    pub first_moment: Vector3<f64>,
    pub rotational: Matrix3<f64>,
}

impl Default for Inertia {
    fn default() -> Self {
        Inertia::ZERO
    }
}

impl Inertia {
    pub const ZERO: Inertia = Inertia {
        mass: 0.0,
        first_moment: Vector3::new(0.0, 0.0, 0.0),
        rotational: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// A body of mass `mass` with centre of mass `com` and rotational inertia
    /// `inertia_com` about its centre of mass (axes of the frame).
    pub fn from_com(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Self {
        let c = skew(&com);
        Inertia {
            mass,
            first_moment: com * mass,
            rotational: inertia_com - c * c * mass,
        }
    }

    /// The centre of mass, or `None` for a massless body.
    pub fn com(&self) -> Option<Vector3<f64>> {
        (self.mass > 0.0).then(|| self.first_moment / self.mass)
    }

    /// The rotational inertia about the centre of mass (about the origin when massless).
    pub fn rotational_at_com(&self) -> Matrix3<f64> {
        match self.com() {
            Some(c) => {
                let s = skew(&c);
                self.rotational + s * s * self.mass
            }
            None => self.rotational,
        }
    }

    /// The momentum `I v` of the body moving with twist `v`.
    #[inline]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            lin: v.lin * self.mass - self.first_moment.cross(&v.ang),
            ang: self.rotational * v.ang + self.first_moment.cross(&v.lin),
        }
    }

    /// The same inertia expressed in frame a, given `a_M_b` and this inertia in frame b.
    #[inline]
    pub fn transformed(&self, m: &Transform) -> Inertia {
        self.rotated(&m.rotation).translated(&m.translation)
    }

    /// The same inertia in a frame rotated by `r` about the origin: (m, R h, R I R^T),
    /// the symmetric product in six entries.
    #[inline]
    fn rotated(&self, r: &Matrix3<f64>) -> Inertia {
        let b = r * self.rotational;
        let entry =
            |i: usize, j: usize| b[(i, 0)] * r[(j, 0)] + b[(i, 1)] * r[(j, 1)] + b[(i, 2)] * r[(j, 2)];
        let (xx, yy, zz, xy, xz, yz) = (
            entry(0, 0),
            entry(1, 1),
            entry(2, 2),
            entry(0, 1),
            entry(0, 2),
            entry(1, 2),
        );
        Inertia {
            mass: self.mass,
            first_moment: r * self.first_moment,
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// The same inertia expressed in frame a, given it in frame b and `a_M_b` a pure
    /// translation t: the parallel-axis shift written without the centre of mass,
    /// I + (2 y.t + m t.t) 1 - t h^T - y t^T with y the first moment and h = y + m t.
    #[inline]
    pub fn translated(&self, t: &Vector3<f64>) -> Inertia {
        let y = &self.first_moment;
        let h = y + t * self.mass;
        let diagonal = 2.0 * y.dot(t) + self.mass * t.dot(t);
        let r = &self.rotational;
        let entry = |i: usize, j: usize| r[(i, j)] - t[i] * h[j] - y[i] * t[j];
        let (xx, yy, zz) = (
            entry(0, 0) + diagonal,
            entry(1, 1) + diagonal,
            entry(2, 2) + diagonal,
        );
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        Inertia {
            mass: self.mass,
            first_moment: h,
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// Writes the 6x6 matrix in (linear, angular) order, `[[m 1, -[h]], [[h], I]]`, into
    /// `out` (in place: a returned matrix would be copied).
    #[inline]
    pub fn write_matrix(&self, out: &mut Matrix6<f64>) {
        let h = skew(&self.first_moment);
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::from_diagonal_element(self.mass));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-h));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&h);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotational);
    }
}

impl Add for Inertia {
    type Output = Inertia;
    #[inline]
    fn add(self, o: Inertia) -> Inertia {
        Inertia {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl AddAssign for Inertia {
    #[inline]
    fn add_assign(&mut self, o: Inertia) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        self.rotational += o.rotational;
    }
}
