use super::{Force, Inertia};
use nalgebra::{Matrix3, Vector3};

/// A rotation about a coordinate axis e_k, by its sine and cosine: (I, J, k) cyclic,
/// it sends e_I to c e_I + s e_J and e_J to c e_J - s e_I, and touches only
/// coordinates I and J of a vector, where a general rotation costs a 3x3 product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turn {
    pub axis: usize,
    pub sin: f64,
    pub cos: f64,
}

impl Turn {
    pub const IDENTITY: Turn = Turn {
        axis: 2,
        sin: 0.0,
        cos: 1.0,
    };

    /// The rotation `rotation` as a turn about a coordinate axis, if it is one exactly
    /// (row and column k are e_k, the rest a 2-D rotation), e.g. a URDF rpy of
    /// multiples of pi/2 about one axis.
    pub fn from_rotation(rotation: &Matrix3<f64>) -> Option<Turn> {
        (0..3).find_map(|axis| {
            let unit = Vector3::ith(axis, 1.0);
            if rotation.column(axis) != unit || rotation.row(axis).transpose() != unit {
                return None;
            }
            let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
            let (cos, sin) = (rotation[(i, i)], rotation[(j, i)]);
            (rotation[(j, j)] == cos && rotation[(i, j)] == -sin).then_some(Turn { axis, sin, cos })
        })
    }

    /// The turn back.
    #[inline]
    pub fn inverse(&self) -> Turn {
        Turn {
            sin: -self.sin,
            ..*self
        }
    }

    #[inline]
    pub fn rotate(&self, v: &Vector3<f64>) -> Vector3<f64> {
        match self.axis {
            0 => self.rotate_in::<1, 2>(v),
            1 => self.rotate_in::<2, 0>(v),
            _ => self.rotate_in::<0, 1>(v),
        }
    }

    #[inline]
    pub fn rotate_force(&self, f: &Force) -> Force {
        match self.axis {
            0 => self.rotate_force_in::<1, 2>(f),
            1 => self.rotate_force_in::<2, 0>(f),
            _ => self.rotate_force_in::<0, 1>(f),
        }
    }

    /// R Y R^T: the first moment and column k of the rotational inertia turn as
    /// vectors, entry kk stays, and the symmetric 2x2 block of I and J turns twice.
    #[inline]
    pub fn rotate_inertia(&self, y: &Inertia) -> Inertia {
        match self.axis {
            0 => self.rotate_inertia_in::<1, 2, 0>(y),
            1 => self.rotate_inertia_in::<2, 0, 1>(y),
            _ => self.rotate_inertia_in::<0, 1, 2>(y),
        }
    }

    // The coordinates are constants, so that every entry stays in a register.
    #[inline(always)]
    fn rotate_in<const I: usize, const J: usize>(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let mut out = *v;
        out[I] = self.cos * v[I] - self.sin * v[J];
        out[J] = self.sin * v[I] + self.cos * v[J];
        out
    }

    #[inline(always)]
    fn rotate_force_in<const I: usize, const J: usize>(&self, f: &Force) -> Force {
        Force {
            lin: self.rotate_in::<I, J>(&f.lin),
            ang: self.rotate_in::<I, J>(&f.ang),
        }
    }

    #[inline(always)]
    fn rotate_inertia_in<const I: usize, const J: usize, const K: usize>(&self, y: &Inertia) -> Inertia {
        let (s, c) = (self.sin, self.cos);
        let r = &y.rotational;
        let column = self.rotate_in::<I, J>(&r.column(K).into_owned());
        // The 2x2 block [[a, b], [b, d]] by the double angle: cos 2q = c^2 - s^2, sin 2q = 2cs.
        let (a, b, d) = (r[(I, I)], r[(I, J)], r[(J, J)]);
        let (cos2, sin2) = (c * c - s * s, 2.0 * c * s);
        let (mean, half) = (0.5 * (a + d), 0.5 * (a - d));
        let (spread, off) = (half * cos2 - b * sin2, half * sin2 + b * cos2);
        let mut rotational = Matrix3::zeros();
        rotational[(I, I)] = mean + spread;
        rotational[(J, J)] = mean - spread;
        rotational[(I, J)] = off;
        rotational[(J, I)] = off;
        rotational[(K, K)] = r[(K, K)];
        rotational[(I, K)] = column[I];
        rotational[(K, I)] = column[I];
        rotational[(J, K)] = column[J];
        rotational[(K, J)] = column[J];
        Inertia {
            mass: y.mass,
            first_moment: self.rotate_in::<I, J>(&y.first_moment),
            rotational,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Transform;

    #[test]
    fn turns_act_as_their_rotations() {
        let body = Inertia::from_com(
            2.5,
            Vector3::new(0.1, -0.3, 0.2),
            Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25),
        );
        let force = Force {
            lin: Vector3::new(1.0, -2.0, 0.5),
            ang: Vector3::new(-0.3, 0.7, 1.1),
        };
        for axis in 0..3 {
            for angle in [-2.0, 0.4, std::f64::consts::FRAC_PI_2] {
                let mut rpy = [0.0; 3];
                rpy[axis] = angle;
                let rotation = Transform::from_xyz_rpy([0.0; 3], rpy);
                let turn = Turn::from_rotation(&rotation.rotation).expect("a coordinate turn");
                assert_eq!(turn.axis, axis);
                let (y, expected) = (turn.rotate_inertia(&body), body.transformed(&rotation));
                assert!((y.first_moment - expected.first_moment).amax() < 1e-15);
                assert!((y.rotational - expected.rotational).amax() < 1e-15);
                let f = turn.rotate_force(&force);
                assert!((f.to_vector() - rotation.act_force(&force).to_vector()).amax() < 1e-15);
            }
        }
        let general = Transform::from_xyz_rpy([0.0; 3], [0.3, 0.2, 0.0]).rotation;
        assert_eq!(Turn::from_rotation(&general), None);
        let t = Vector3::new(0.2, -0.1, 0.4);
        let shifted = body.translated(&t);
        let expected = body.transformed(&Transform::new(Matrix3::identity(), t));
        assert!((shifted.rotational - expected.rotational).amax() < 1e-15);
        assert!((shifted.first_moment - expected.first_moment).amax() < 1e-15);
    }
}
