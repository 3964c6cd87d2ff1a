//! The attitude a geometric controller asks for, shared by the SE(3) and the Mellinger
//! controllers: body z along the force it wants, body x toward the heading in the plane
//! normal to it (Lee, Leok and McClamroch 2010; Mellinger and Kumar 2011), and the `vee`
//! map of a skew matrix.

use nalgebra::{Matrix3, Vector3};

/// The rotation (body axes in earth coordinates, as columns) with body z along `force`
/// and body x toward the heading `(cos ψ, sin ψ, 0)` given as `(sin ψ, cos ψ)`. Where the
/// force vanishes, or points along the heading, the current attitude `r`'s own axis stands
/// in (its z, then its x).
pub(crate) fn desired_rotation(
    force: &Vector3<f64>,
    (sin, cos): (f64, f64),
    r: &Matrix3<f64>,
) -> Matrix3<f64> {
    let b3 = if force.norm() > 1e-12 {
        force.normalize()
    } else {
        r.column(2).into_owned()
    };
    let cross = b3.cross(&Vector3::new(cos, sin, 0.0));
    let b2 = if cross.norm() > 1e-9 {
        cross.normalize()
    } else {
        b3.cross(&r.column(0)).normalize()
    };
    let b1 = b2.cross(&b3);
    Matrix3::from_columns(&[b1, b2, b3])
}

/// The vector of a skew-symmetric matrix, `S = [v]×`.
pub(crate) fn vee(s: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(-s[(1, 2)], s[(0, 2)], -s[(0, 1)])
}
