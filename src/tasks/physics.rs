//! gym-pybullet-drones' physics modes (its `Physics` enum) as an explicit choice for the hover
//! task, and quadsim's own reading of an airframe.

use crate::airframe::Airframe;
use crate::forces::ForceOptions;
use std::str::FromStr;

/// gym-pybullet-drones' gravity, m/s² (`BaseAviary.G`).
pub const GYM_GRAVITY_MPS2: f64 = 9.8;

/// Which forces act on the vehicle, named after gym-pybullet-drones' `Physics` modes.
///
/// The `pyb*` modes rebuild the rotors from the airframe's gym-pybullet-drones
/// `<properties>` with its g = 9.8 m/s² (thrust `k_f rpm²`, reaction torque `k_m rpm²`,
/// `rpm_max² = thrust2weight · m g / 4k_f`), without quadsim's inflow, rotor drag and motor
/// lag, and add PyBullet's default damping of the body ([`crate::forces::PybulletDamping`]),
/// which gym-pybullet-drones leaves on; they need an airframe in that dialect (cf2x, cf2p,
/// racer). Where they still differ from gym-pybullet-drones: rapier's integrator is not
/// Bullet's (RK4 on the analytic models), the contact with the ground is rapier's, and the
/// drag of the first physics step of a control step uses the current action where PyBullet
/// uses the previous one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Physics {
    /// `Physics.PYB`: thrust and reaction torque only (and PyBullet's damping), g = 9.8
    /// (HoverAviary's default).
    #[default]
    Pyb,
    /// `Physics.PYB_DRAG`: plus `BaseAviary._drag` ([`crate::forces::GymDrag`]), g = 9.8.
    PybDrag,
    /// `Physics.PYB_GND`: plus `BaseAviary._groundEffect` ([`crate::forces::GymGroundEffect`]),
    /// g = 9.8.
    PybGnd,
    /// `Physics.PYB_DW`: plus downwash from the other vehicles; with one vehicle there is
    /// none, so it flies as `Pyb`; g = 9.8.
    PybDw,
    /// `Physics.PYB_GND_DRAG_DW`: ground effect, drag and downwash, g = 9.8.
    PybGndDragDw,
    /// quadsim's own reading of the airframe: its rotor drag, inflow and motor lag where the
    /// airframe has them, at the airframe's gravity (9.80665 m/s² unless it says otherwise).
    Quadsim,
}

impl Physics {
    /// Every mode, in gym-pybullet-drones' order, then quadsim's.
    pub const ALL: [Physics; 6] = [
        Physics::Pyb,
        Physics::PybDrag,
        Physics::PybGnd,
        Physics::PybDw,
        Physics::PybGndDragDw,
        Physics::Quadsim,
    ];

    /// Its name, as gym-pybullet-drones' `Physics` values spell it (and `quadsim`).
    pub fn name(&self) -> &'static str {
        match self {
            Physics::Pyb => "pyb",
            Physics::PybDrag => "pyb_drag",
            Physics::PybGnd => "pyb_gnd",
            Physics::PybDw => "pyb_dw",
            Physics::PybGndDragDw => "pyb_gnd_drag_dw",
            Physics::Quadsim => "quadsim",
        }
    }

    /// The mode an airframe flies by default: `Pyb` for one in gym-pybullet-drones' dialect
    /// (as HoverAviary), `Quadsim` for any other (it has no `<properties>` to rebuild from).
    pub fn default_for(airframe: &Airframe) -> Self {
        if airframe.gym.is_some() {
            Physics::Pyb
        } else {
            Physics::Quadsim
        }
    }

    /// Whether it has the downwash between vehicles (`pyb_dw`, `pyb_gnd_drag_dw`): a world
    /// of several vehicles turns it on; a vehicle alone has none above it.
    pub fn downwash(&self) -> bool {
        matches!(self, Physics::PybDw | Physics::PybGndDragDw)
    }

    /// The gravity it flies with, m/s².
    pub fn gravity_mps2(&self, airframe: &Airframe) -> f64 {
        match self {
            Physics::Quadsim => airframe.gravity_mps2,
            _ => GYM_GRAVITY_MPS2,
        }
    }

    /// The airframe as this mode flies it, and the extra forces it adds; or why it cannot.
    pub fn apply(&self, airframe: &Airframe) -> Result<(Airframe, ForceOptions), String> {
        if *self == Physics::Quadsim {
            return Ok((airframe.clone(), ForceOptions::default()));
        }
        let Some(p) = airframe.gym else {
            return Err(format!(
                "physics '{}' rebuilds the rotors from gym-pybullet-drones' <properties>, which airframe {} does not have: use physics 'quadsim'",
                self.name(),
                airframe.name
            ));
        };
        let g = GYM_GRAVITY_MPS2;
        let mut af = airframe.clone();
        af.gravity_mps2 = g;
        af.body_drag_coeff_n_per_mps2 = None;
        // gym-pybullet-drones: max_rpm² = thrust2weight · m g / (4 k_f); full throttle is
        // k_f max_rpm² per rotor, and δ = (rpm / max_rpm)².
        let max_rpm = (p.thrust2weight * af.mass_kg * g / (4.0 * p.kf)).sqrt();
        let max_thrust_n = p.kf * max_rpm * max_rpm;
        for r in &mut af.rotors {
            r.thrust_per_throttle_n = max_thrust_n;
            r.yaw_torque_per_throttle_nm = p.km * max_rpm * max_rpm;
            r.inflow_coeff_n_per_mps = 0.0;
            r.inflow_yaw_torque_coeff_nm_per_mps = 0.0;
            r.inflow_coeff_kg_per_rad = None;
            r.rotor_drag_coeff_kg_per_rad = 0.0;
            r.flapping_coeff_kg_m_per_rad = 0.0;
            r.motor_time_constant_s = 0.0;
            r.motor_time_constant_down_s = 0.0;
            r.max_speed_radps = Some(2.0 * std::f64::consts::PI * max_rpm / 60.0);
        }
        let forces = ForceOptions {
            gym_drag: matches!(self, Physics::PybDrag | Physics::PybGndDragDw),
            gym_ground_effect: matches!(self, Physics::PybGnd | Physics::PybGndDragDw),
            pybullet_damping: true,
            ..ForceOptions::default()
        };
        Ok((af, forces))
    }
}

impl FromStr for Physics {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Physics::ALL
            .iter()
            .find(|p| p.name() == s)
            .copied()
            .ok_or_else(|| {
                format!(
                    "unknown physics '{s}'; known: {}",
                    Physics::ALL.map(|p| p.name()).join(", ")
                )
            })
    }
}

impl std::fmt::Display for Physics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
