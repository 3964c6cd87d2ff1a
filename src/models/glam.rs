//! The glam ↔ nalgebra boundary: rapier 0.36 and parry 0.31 compute in glam, quadsim in
//! nalgebra, and every conversion between the two is here.

use nalgebra::{Isometry3, Matrix3, Quaternion, UnitQuaternion, Vector3};
use rapier3d::math::{Matrix, Pose, Rotation, Vector};

/// nalgebra vector → rapier vector.
#[inline]
pub(crate) fn vec_to_rapier(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// nalgebra 3×3 matrix → rapier matrix.
#[inline]
pub(crate) fn mat_to_rapier(m: &Matrix3<f64>) -> Matrix {
    // Both are column-major.
    Matrix::from_cols_array(&[
        m[(0, 0)],
        m[(1, 0)],
        m[(2, 0)],
        m[(0, 1)],
        m[(1, 1)],
        m[(2, 1)],
        m[(0, 2)],
        m[(1, 2)],
        m[(2, 2)],
    ])
}

/// rapier vector → nalgebra vector.
#[inline]
pub(crate) fn vec_from_rapier(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// nalgebra rotation → rapier rotation.
#[inline]
pub(crate) fn rot_to_rapier(q: &UnitQuaternion<f64>) -> Rotation {
    Rotation::from_xyzw(q.i, q.j, q.k, q.w)
}

/// rapier rotation → nalgebra rotation.
#[inline]
pub(crate) fn rot_from_rapier(q: &Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(q.w, q.x, q.y, q.z))
}

/// nalgebra isometry → rapier pose.
#[inline]
pub(crate) fn pose_to_rapier(p: &Isometry3<f64>) -> Pose {
    Pose::from_parts(
        vec_to_rapier(&p.translation.vector),
        rot_to_rapier(&p.rotation),
    )
}
