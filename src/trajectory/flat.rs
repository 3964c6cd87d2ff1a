//! Differential flatness (Mellinger and Kumar 2011): the position's derivatives to snap and
//! the heading's to its second give the collective thrust, the attitude, the body rates and
//! the angular accelerations, hence the moments, that fly them exactly. Earth z up, body z
//! up (quadsim's frames); the body x axis is the heading's direction `x_c = (cos ψ, sin ψ, 0)`
//! projected into the plane normal to the thrust, as the SE(3) controller builds it (Lee,
//! Leok and McClamroch 2010; RotorPy's `SE3Control`).

use nalgebra::{Matrix3, Rotation3, Vector3};

/// A trajectory's flat outputs at one time: RotorPy's `flat_output`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlatOutput {
    /// Position, earth frame, m (`x`).
    pub position_m: Vector3<f64>,
    /// Velocity, earth frame, m/s (`x_dot`).
    pub velocity_mps: Vector3<f64>,
    /// Acceleration, earth frame, m/s² (`x_ddot`).
    pub acceleration_mps2: Vector3<f64>,
    /// Jerk, earth frame, m/s³ (`x_dddot`).
    pub jerk_mps3: Vector3<f64>,
    /// Snap, earth frame, m/s⁴ (`x_ddddot`).
    pub snap_mps4: Vector3<f64>,
    /// Heading ψ, rad (`yaw`).
    pub yaw_rad: f64,
    /// Its rate, rad/s (`yaw_dot`).
    pub yaw_rate_radps: f64,
    /// Its acceleration, rad/s² (`yaw_ddot`).
    pub yaw_accel_radps2: f64,
}

/// Drag that keeps the vehicle flat (Faessler, Franchi and Scaramuzza 2018, with equal drag
/// along body x and y): the rotors' drag, linear in the velocity, `-c_p (v - (v · z_b) z_b)`
/// in the rotor plane (the H-force) and `-c_a (v · z_b) z_b` along the thrust axis (the
/// induced inflow's loss of thrust); and the body's, quadratic, the same with `|v| q_p` and
/// `|v| q_a` (RotorPy's parasitic drag). With `k(v) = c_p + q_p |v|` the thrust axis is along
/// `m (a + g e_z) + k(v) v` and the thrust is `|m (a + g e_z) + k(v) v| - (k(v) - c_a - q_a
/// |v|) (v · z_b)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Drag {
    /// `c_p`, the rotors' in the rotor plane, N/(m/s).
    pub rotor_in_plane_n_per_mps: f64,
    /// `c_a`, the rotors' along the thrust axis, N/(m/s).
    pub rotor_axial_n_per_mps: f64,
    /// `q_p`, the body's along body x and y, N/(m/s)².
    pub body_in_plane_n_per_mps2: f64,
    /// `q_a`, the body's along body z, N/(m/s)².
    pub body_axial_n_per_mps2: f64,
}

impl Drag {
    /// The in-plane drag `k(v) v` (N), which the thrust axis takes on, and its first and
    /// second time derivatives along a flat output (its velocity, acceleration and jerk).
    pub fn in_plane_n(&self, f: &FlatOutput) -> [Vector3<f64>; 3] {
        let (v, a, j) = (f.velocity_mps, f.acceleration_mps2, f.jerk_mps3);
        let (c, q) = (self.rotor_in_plane_n_per_mps, self.body_in_plane_n_per_mps2);
        let mut out = [c * v, c * a, c * j];
        let speed = v.norm();
        if q != 0.0 && speed > 1e-9 {
            // d/dt |v| = v·a/|v|; d²/dt² |v| = (|a|² + v·j)/|v| - (v·a)²/|v|³.
            let s1 = v.dot(&a) / speed;
            let s2 = (a.norm_squared() + v.dot(&j)) / speed - s1 * s1 / speed;
            out[0] += q * speed * v;
            out[1] += q * (speed * a + s1 * v);
            out[2] += q * (speed * j + 2.0 * s1 * a + s2 * v);
        }
        out
    }

    /// What the thrust loses to the difference between the in-plane and axial drag along
    /// `z_b`, `(k(v) - c_a - q_a |v|) (v · z_b)`, N.
    pub fn axial_correction_n(&self, velocity_mps: &Vector3<f64>, z_b: &Vector3<f64>) -> f64 {
        let speed = velocity_mps.norm();
        (self.rotor_in_plane_n_per_mps - self.rotor_axial_n_per_mps
            + (self.body_in_plane_n_per_mps2 - self.body_axial_n_per_mps2) * speed)
            * velocity_mps.dot(z_b)
    }
}

/// What flies a flat output exactly: the vehicle's state and inputs along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatState {
    /// Collective thrust along body +z, N.
    pub thrust_n: f64,
    /// The attitude: body axes in earth coordinates (its columns are body x, y, z).
    pub rotation_body_to_earth: Rotation3<f64>,
    /// Body rates, body frame, rad/s.
    pub rates_body_radps: Vector3<f64>,
    /// Angular acceleration, body frame, rad/s².
    pub angular_accel_body_radps2: Vector3<f64>,
    /// The moment that gives it, `J ω̇ + ω × J ω`, body frame, N·m.
    pub moment_body_nm: Vector3<f64>,
}

impl FlatOutput {
    /// The state and inputs that fly this flat output, for a rigid body of `mass_kg` and
    /// inertia `inertia_body_kgm2` (body frame) under gravity `gravity_mps2`; `None` where
    /// flatness has no answer: the thrust vanishes (free fall: `a = -g`), or the thrust axis
    /// lies along the heading direction (body x undefined).
    pub fn state(
        &self,
        mass_kg: f64,
        inertia_body_kgm2: &Matrix3<f64>,
        gravity_mps2: f64,
    ) -> Option<FlatState> {
        self.state_with_drag(mass_kg, inertia_body_kgm2, gravity_mps2, &Drag::default())
    }

    /// [`Self::state`] for a vehicle under `drag` (Faessler et al. 2018, eqs 11-17 with equal
    /// drag along body x and y): the thrust axis is along `a + g e_z + k(v) v / m`, and its
    /// derivatives take those of `k(v) v / m`, exactly; the thrust is less by
    /// [`Drag::axial_correction_n`].
    pub fn state_with_drag(
        &self,
        mass_kg: f64,
        inertia_body_kgm2: &Matrix3<f64>,
        gravity_mps2: f64,
        drag: &Drag,
    ) -> Option<FlatState> {
        self.state_with_heading(
            mass_kg,
            inertia_body_kgm2,
            gravity_mps2,
            drag,
            &drag.in_plane_n(self),
            self.yaw_rad.sin_cos(),
        )
    }

    /// [`Self::state_with_drag`] with `drag`'s [`Drag::in_plane_n`] and the heading's `(sin
    /// ψ, cos ψ)` given (the SE(3) controller has them already).
    pub(crate) fn state_with_heading(
        &self,
        mass_kg: f64,
        inertia_body_kgm2: &Matrix3<f64>,
        gravity_mps2: f64,
        drag: &Drag,
        in_plane_n: &[Vector3<f64>; 3],
        (sin, cos): (f64, f64),
    ) -> Option<FlatState> {
        // Mass-normalised thrust direction t = a + g e3 + k(v) v / m along z_b: c = |t|; its
        // derivatives j and s.
        let [d0, d1, d2] = in_plane_n.map(|d| d / mass_kg);
        let t = self.acceleration_mps2 + Vector3::new(0.0, 0.0, gravity_mps2) + d0;
        let (j, s) = (self.jerk_mps3 + d1, self.snap_mps4 + d2);
        let c = t.norm();
        if c < 1e-9 * gravity_mps2.max(1.0) {
            return None;
        }
        let z_b = t / c;
        let c_dot = z_b.dot(&j);
        let z_b_dot = (j - c_dot * z_b) / c;
        let c_ddot = z_b_dot.dot(&j) + z_b.dot(&s);
        let z_b_ddot = (s - c_ddot * z_b - 2.0 * c_dot * z_b_dot) / c;
        // The heading direction and its derivatives.
        let (psi_dot, psi_ddot) = (self.yaw_rate_radps, self.yaw_accel_radps2);
        let x_c = Vector3::new(cos, sin, 0.0);
        let x_c_perp = Vector3::new(-sin, cos, 0.0);
        let x_c_dot = psi_dot * x_c_perp;
        let x_c_ddot = psi_ddot * x_c_perp - psi_dot * psi_dot * x_c;
        // y_b = u / |u| with u = z_b × x_c; x_b = y_b × z_b.
        let u = z_b.cross(&x_c);
        let n = u.norm();
        if n < 1e-9 {
            return None;
        }
        let y_b = u / n;
        let x_b = y_b.cross(&z_b);
        // ż_b = ω_y x_b - ω_x y_b; ẏ_b = -ω_z x_b + ω_x z_b (Ṙ = R [ω]×).
        let omega_x = -y_b.dot(&z_b_dot);
        let omega_y = x_b.dot(&z_b_dot);
        let u_dot = z_b_dot.cross(&x_c) + z_b.cross(&x_c_dot);
        let omega_z = -x_b.dot(&u_dot) / n;
        let omega = Vector3::new(omega_x, omega_y, omega_z);
        // Once more: z̈_b = ω̇_y x_b - ω̇_x y_b + ω_x ω_z x_b + ω_y ω_z y_b - (ω_x² + ω_y²) z_b,
        // and ω_z = -x_b · u̇ / n differentiated, with ẋ_b = ω_z y_b - ω_y z_b, ṅ = y_b · u̇.
        let alpha_y = x_b.dot(&z_b_ddot) - omega_x * omega_z;
        let alpha_x = -y_b.dot(&z_b_ddot) + omega_y * omega_z;
        let u_ddot = z_b_ddot.cross(&x_c) + 2.0 * z_b_dot.cross(&x_c_dot) + z_b.cross(&x_c_ddot);
        let x_b_dot = omega_z * y_b - omega_y * z_b;
        let n_dot = y_b.dot(&u_dot);
        let alpha_z = -(x_b_dot.dot(&u_dot) + x_b.dot(&u_ddot)) / n - omega_z * n_dot / n;
        let alpha = Vector3::new(alpha_x, alpha_y, alpha_z);
        let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x_b, y_b, z_b]));
        Some(FlatState {
            thrust_n: mass_kg * c - drag.axial_correction_n(&self.velocity_mps, &z_b),
            rotation_body_to_earth: rotation,
            rates_body_radps: omega,
            angular_accel_body_radps2: alpha,
            moment_body_nm: inertia_body_kgm2 * alpha + omega.cross(&(inertia_body_kgm2 * omega)),
        })
    }
}
