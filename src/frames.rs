//! Frames, attitude and the state every model reports.
//!
//! Earth frame: x forward, y left, z up. Body frame: x forward, y left, z up (thrust along
//! body +z). Attitude is Z-Y-X Euler angles (yaw, then pitch, then roll) and `R_zyx` maps
//! body to earth. Names carry the frame: `*_earth_*` or `*_body_*`, and `q_earth_body`
//! rotates body vectors into the earth frame.

use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3};

/// Z-Y-X Euler angles, passed by name so that roll, pitch and yaw cannot be swapped.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EulerZyx {
    /// Roll φ about body x, rad. Positive lifts the left side.
    pub roll_rad: f64,
    /// Pitch θ about body y, rad. Positive tips the nose down.
    pub pitch_rad: f64,
    /// Yaw ψ about earth z, rad. Positive turns the nose left.
    pub yaw_rad: f64,
}

impl EulerZyx {
    /// The rotation from body to earth, `q_earth_body = Rz(ψ) Ry(θ) Rx(φ)`.
    pub fn q_earth_body(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_euler_angles(self.roll_rad, self.pitch_rad, self.yaw_rad)
    }

    /// The rotation matrix `R_zyx` of eq 1 (with the eq 1 typo corrected).
    pub fn r_earth_body(&self) -> Matrix3<f64> {
        *self.q_earth_body().to_rotation_matrix().matrix()
    }

    /// Euler angles of a rotation, with yaw in (-π, π].
    pub fn from_q_earth_body(q_earth_body: &UnitQuaternion<f64>) -> Self {
        let (roll_rad, pitch_rad, yaw_rad) = q_earth_body.euler_angles();
        Self {
            roll_rad,
            pitch_rad,
            yaw_rad,
        }
    }

    /// The matrix `T` of eq 4: Euler-angle rates from body rates, `[φ̇ θ̇ ψ̇] = T [p q r]`.
    pub fn rate_matrix(&self) -> Matrix3<f64> {
        let (sp, cp) = self.roll_rad.sin_cos();
        let (st, ct) = self.pitch_rad.sin_cos();
        let tt = st / ct;
        Matrix3::new(1.0, sp * tt, cp * tt, 0.0, cp, -sp, 0.0, sp / ct, cp / ct)
    }
}

/// The state every model reports: position of the centre of mass in the earth frame,
/// Z-Y-X attitude, and velocities and rates in the body frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// Centre of mass in the earth frame (x forward, y left, z up), m.
    pub position_earth_m: Vector3<f64>,
    /// Attitude of the body frame relative to the earth frame.
    pub attitude: EulerZyx,
    /// Velocity of the centre of mass in body axes `[u v w]`, m/s.
    pub velocity_body_mps: Vector3<f64>,
    /// Angular velocity in body axes `[p q r]`, rad/s.
    pub rates_body_radps: Vector3<f64>,
}

/// Index of each quantity in [`State::to_vector`]: the CSV column order
/// `x y z φ θ ψ u v w p q r`.
pub mod idx {
    /// Index of x, m in the state vector.
    pub const X: usize = 0;
    /// Index of y, m in the state vector.
    pub const Y: usize = 1;
    /// Index of z, m in the state vector.
    pub const Z: usize = 2;
    /// Index of roll φ, rad in the state vector.
    pub const ROLL: usize = 3;
    /// Index of pitch θ, rad in the state vector.
    pub const PITCH: usize = 4;
    /// Index of yaw ψ, rad in the state vector.
    pub const YAW: usize = 5;
    /// Index of u, m/s in the state vector.
    pub const U: usize = 6;
    /// Index of v, m/s in the state vector.
    pub const V: usize = 7;
    /// Index of w, m/s in the state vector.
    pub const W: usize = 8;
    /// Index of p, rad/s in the state vector.
    pub const P: usize = 9;
    /// Index of q, rad/s in the state vector.
    pub const Q: usize = 10;
    /// Index of r, rad/s in the state vector.
    pub const R: usize = 11;
}

/// The flat 12-vector `x y z φ θ ψ u v w p q r`.
pub type StateVector = SVector<f64, 12>;

impl State {
    /// At rest at `position_earth_m`, level, facing +x.
    pub fn at_rest(position_earth_m: Vector3<f64>) -> Self {
        Self {
            position_earth_m,
            ..Self::default()
        }
    }

    /// Flatten to `x y z φ θ ψ u v w p q r` (see [`idx`]).
    pub fn to_vector(&self) -> StateVector {
        let p = &self.position_earth_m;
        let a = &self.attitude;
        let v = &self.velocity_body_mps;
        let w = &self.rates_body_radps;
        StateVector::from_column_slice(&[
            p.x,
            p.y,
            p.z,
            a.roll_rad,
            a.pitch_rad,
            a.yaw_rad,
            v.x,
            v.y,
            v.z,
            w.x,
            w.y,
            w.z,
        ])
    }

    /// Inverse of [`State::to_vector`].
    pub fn from_vector(x: &StateVector) -> Self {
        Self {
            position_earth_m: Vector3::new(x[idx::X], x[idx::Y], x[idx::Z]),
            attitude: EulerZyx {
                roll_rad: x[idx::ROLL],
                pitch_rad: x[idx::PITCH],
                yaw_rad: x[idx::YAW],
            },
            velocity_body_mps: Vector3::new(x[idx::U], x[idx::V], x[idx::W]),
            rates_body_radps: Vector3::new(x[idx::P], x[idx::Q], x[idx::R]),
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.to_vector().iter().all(|v| v.is_finite())
    }
}

/// Keeps a yaw angle read from a rotation continuous across ±π, so that a vehicle that keeps
/// turning reports 3.3 rad rather than jumping to -2.98 rad.
#[derive(Debug, Clone, Copy)]
pub struct YawUnwrap {
    last_rad: f64,
}

impl YawUnwrap {
    /// Start from a known yaw (it may lie outside (-π, π]).
    pub fn new(initial_yaw_rad: f64) -> Self {
        Self {
            last_rad: initial_yaw_rad,
        }
    }

    /// The yaw nearest the last one that differs from `wrapped_rad` by a multiple of 2π.
    pub fn unwrap(&mut self, wrapped_rad: f64) -> f64 {
        self.last_rad += wrap_pi(wrapped_rad - self.last_rad);
        self.last_rad
    }
}

/// An angle brought into (-π, π], rad.
pub fn wrap_pi(angle_rad: f64) -> f64 {
    let a = angle_rad.rem_euclid(std::f64::consts::TAU);
    if a > std::f64::consts::PI {
        a - std::f64::consts::TAU
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_round_trip_and_eq1_entry() {
        let e = EulerZyx {
            roll_rad: 0.3,
            pitch_rad: -0.2,
            yaw_rad: 1.1,
        };
        let back = EulerZyx::from_q_earth_body(&e.q_earth_body());
        assert!((back.roll_rad - e.roll_rad).abs() < 1e-12, "{back:?}");
        assert!((back.pitch_rad - e.pitch_rad).abs() < 1e-12, "{back:?}");
        assert!((back.yaw_rad - e.yaw_rad).abs() < 1e-12, "{back:?}");
        // Corrected eq 1 entry R[0][1] = s(φ)s(θ)c(ψ) - c(φ)s(ψ).
        let r = e.r_earth_body();
        let (sp, cp) = e.roll_rad.sin_cos();
        let (st, _) = e.pitch_rad.sin_cos();
        let (ss, cs) = e.yaw_rad.sin_cos();
        let expected = sp * st * cs - cp * ss;
        assert!((r[(0, 1)] - expected).abs() < 1e-15, "R01 = {}", r[(0, 1)]);
    }

    #[test]
    fn yaw_unwrap_crosses_pi() {
        let mut u = YawUnwrap::new(3.0);
        let y = u.unwrap(-3.0); // 3.0 -> 3.283 rad, wrapped to -3.0
        assert!((y - (std::f64::consts::TAU - 3.0)).abs() < 1e-12, "{y}");
    }
}
