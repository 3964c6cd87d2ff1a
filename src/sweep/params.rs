//! The parameters a sweep may vary, by name, and how each changes a scenario or its airframe.

use crate::airframe::Airframe;
use crate::control::PidGains;
use crate::scenario::{ControllerChoice, Scenario};

crate::text::message_error!(
    /// Why a run's parameters could not be drawn or applied; the run is then a failed run
    /// with this reason.
    ParameterError
);

/// A quantity of a run that a sweep sets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Parameter {
    /// Multiplies the airframe's mass.
    MassScale,
    /// Multiplies one diagonal entry of the inertia tensor (0: xx, 1: yy, 2: zz).
    InertiaScale(usize),
    /// Multiplies the whole inertia tensor (a heavier or lighter build of the same shape:
    /// unlike one moment alone, it never breaks the triangle inequality of a flat airframe).
    InertiaScaleAll,
    /// Moves the centre of mass along a body axis, m (the rotors stay where they are).
    ComOffset(usize),
    /// Multiplies rotor `i`'s (0-based) thrust per throttle.
    ThrustScale(usize),
    /// Multiplies rotor `i`'s reaction torque per throttle.
    YawTorqueScale(usize),
    /// Multiplies rotor `i`'s inflow coefficient.
    InflowScale(usize),
    /// Initial position along earth axis `a`, m.
    InitialPosition(usize),
    /// Initial roll, pitch or yaw, deg.
    InitialAttitude(usize),
    /// Initial body velocity component, m/s.
    InitialVelocity(usize),
    /// Initial body rate component, rad/s.
    InitialRate(usize),
    /// Amplitude of the scenario's pulse `k` (0-based).
    PulseAmplitude(usize),
    /// A cascaded-PID gain, by its scenario-file key.
    PidGain(&'static str),
    /// The steady wind along earth axis `a`, m/s.
    WindSteady(usize),
    /// Multiplies the scenario's steady wind (all three components).
    WindScale,
    /// Turns the scenario's steady wind about the earth's vertical, deg (counter-clockwise
    /// seen from above; with a wind along x, the direction it blows towards). With
    /// `WindScale` it draws a wind of any speed from any direction; the two commute.
    WindRotate,
    /// Every rotor's motor time constant (both ways), s.
    MotorTimeConstant,
    /// The seed of the scenario's sensor noise (a whole number >= 0).
    SensorSeed,
    /// The seed of the scenario's Dryden turbulence (a whole number >= 0).
    TurbulenceSeed,
}

const AXES: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["roll", "pitch", "yaw"];
const BODY_V: [&str; 3] = ["u", "v", "w"];
const BODY_W: [&str; 3] = ["p", "q", "r"];
const INERTIA: [&str; 3] = ["xx", "yy", "zz"];

impl Parameter {
    /// Every name a sweep file may use (pulses and rotors shown for the first one).
    pub fn known_names() -> Vec<String> {
        let mut v = vec!["airframe.mass_scale".to_string()];
        v.extend(INERTIA.map(|a| format!("airframe.inertia_{a}_scale")));
        v.push("airframe.inertia_scale".into());
        v.extend(AXES.map(|a| format!("airframe.com_offset_{a}_m")));
        for coeff in [
            "thrust_per_throttle_n_scale",
            "yaw_torque_per_throttle_nm_scale",
            "inflow_coeff_n_per_mps_scale",
        ] {
            v.push(format!("rotor1..rotor4.{coeff}"));
        }
        v.extend(AXES.map(|a| format!("initial.{a}_m")));
        v.extend(ANGLES.map(|a| format!("initial.{a}_deg")));
        v.extend(BODY_V.map(|a| format!("initial.{a}_mps")));
        v.extend(BODY_W.map(|a| format!("initial.{a}_radps")));
        v.push("pulse1...amplitude".into());
        v.extend(PidGains::numeric_keys().map(|k| format!("controller.pid.{k}")));
        v.extend(AXES.map(|a| format!("wind.steady_{a}_mps")));
        v.push("wind.steady_scale".into());
        v.push("wind.steady_rotate_deg".into());
        v.push("motors.time_constant_s".into());
        v.push("sensors.seed".into());
        v.push("wind.turbulence.seed".into());
        v
    }

    /// The parameter called `name`, or `None`.
    pub fn parse(name: &str) -> Option<Self> {
        let axis = |list: &[&str], prefix: &str, suffix: &str| {
            list.iter()
                .position(|a| name == format!("{prefix}{a}{suffix}"))
        };
        if name == "airframe.mass_scale" {
            return Some(Self::MassScale);
        }
        if name == "airframe.inertia_scale" {
            return Some(Self::InertiaScaleAll);
        }
        if name == "motors.time_constant_s" {
            return Some(Self::MotorTimeConstant);
        }
        if name == "sensors.seed" {
            return Some(Self::SensorSeed);
        }
        if name == "wind.turbulence.seed" {
            return Some(Self::TurbulenceSeed);
        }
        if name == "wind.steady_scale" {
            return Some(Self::WindScale);
        }
        if name == "wind.steady_rotate_deg" {
            return Some(Self::WindRotate);
        }
        if let Some(i) = axis(&INERTIA, "airframe.inertia_", "_scale") {
            return Some(Self::InertiaScale(i));
        }
        if let Some(i) = axis(&AXES, "airframe.com_offset_", "_m") {
            return Some(Self::ComOffset(i));
        }
        if let Some(i) = axis(&AXES, "initial.", "_m") {
            return Some(Self::InitialPosition(i));
        }
        if let Some(i) = axis(&ANGLES, "initial.", "_deg") {
            return Some(Self::InitialAttitude(i));
        }
        if let Some(i) = axis(&BODY_V, "initial.", "_mps") {
            return Some(Self::InitialVelocity(i));
        }
        if let Some(i) = axis(&BODY_W, "initial.", "_radps") {
            return Some(Self::InitialRate(i));
        }
        if let Some(i) = axis(&AXES, "wind.steady_", "_mps") {
            return Some(Self::WindSteady(i));
        }
        if let Some(key) = name.strip_prefix("controller.pid.") {
            return PidGains::numeric_keys()
                .find(|k| *k == key)
                .map(Self::PidGain);
        }
        if let Some(rest) = name.strip_prefix("rotor") {
            let (n, coeff) = rest.split_once('.')?;
            let i = match n {
                "1" => 0,
                "2" => 1,
                "3" => 2,
                "4" => 3,
                _ => return None,
            };
            return match coeff {
                "thrust_per_throttle_n_scale" => Some(Self::ThrustScale(i)),
                "yaw_torque_per_throttle_nm_scale" => Some(Self::YawTorqueScale(i)),
                "inflow_coeff_n_per_mps_scale" => Some(Self::InflowScale(i)),
                _ => None,
            };
        }
        if let Some(rest) = name.strip_prefix("pulse") {
            let (k, field) = rest.split_once('.')?;
            let k: usize = k.parse().ok()?;
            return (field == "amplitude" && (1..=10_000).contains(&k))
                .then(|| Self::PulseAmplitude(k - 1));
        }
        None
    }

    /// Whether this parameter changes the airframe (applied after it is loaded).
    pub fn is_airframe(&self) -> bool {
        matches!(
            self,
            Self::MassScale
                | Self::InertiaScale(_)
                | Self::InertiaScaleAll
                | Self::ComOffset(_)
                | Self::ThrustScale(_)
                | Self::YawTorqueScale(_)
                | Self::InflowScale(_)
                | Self::MotorTimeConstant
        )
    }

    /// Whether this parameter is a world's as a whole, not one vehicle's: the wind, which
    /// blows on every vehicle, and the sensors' seed (vehicle i's noise has seed + i).
    pub fn is_world_wide(&self) -> bool {
        matches!(
            self,
            Self::SensorSeed
                | Self::TurbulenceSeed
                | Self::WindSteady(_)
                | Self::WindScale
                | Self::WindRotate
        )
    }

    /// Sets this parameter to `value` on `scenario`; an error names what the scenario lacks.
    pub fn apply_to_scenario(
        &self,
        scenario: &mut Scenario,
        value: f64,
    ) -> Result<(), ParameterError> {
        let s = &mut scenario.initial;
        match *self {
            Self::InitialPosition(a) => s.position_earth_m[a] = value,
            Self::InitialAttitude(0) => s.attitude.roll_rad = value.to_radians(),
            Self::InitialAttitude(1) => s.attitude.pitch_rad = value.to_radians(),
            Self::InitialAttitude(_) => s.attitude.yaw_rad = value.to_radians(),
            Self::InitialVelocity(a) => s.velocity_body_mps[a] = value,
            Self::InitialRate(a) => s.rates_body_radps[a] = value,
            Self::PulseAmplitude(k) => {
                let n = scenario.pulses.len();
                let p = scenario.pulses.get_mut(k).ok_or_else(|| {
                    format!("pulse{}.amplitude: the scenario has {n} pulse(s)", k + 1)
                })?;
                p.amplitude = value;
            }
            Self::PidGain(key) => {
                let plan = scenario.controller.as_mut().ok_or_else(|| {
                    format!("controller.pid.{key}: the scenario has no controller")
                })?;
                let ControllerChoice::Pid(g) = &mut plan.choice else {
                    return Err(format!(
                        "controller.pid.{key}: the scenario's controller is not the cascaded PID"
                    )
                    .into());
                };
                if let Some(v) = g.numeric_mut(key) {
                    *v = value;
                }
                if key == "period_s" {
                    plan.period_s = value;
                }
            }
            Self::SensorSeed | Self::TurbulenceSeed => {
                if !(value.is_finite()
                    && value >= 0.0
                    && value.fract() == 0.0
                    && value < 2f64.powi(53))
                {
                    return Err(format!("a seed must be a whole number >= 0, got {value}").into());
                }
                let seed = value as u64;
                if *self == Self::SensorSeed {
                    let s = scenario
                        .sensors
                        .as_mut()
                        .ok_or("sensors.seed: the scenario has no [sensors]")?;
                    s.seed = seed;
                } else {
                    let d = scenario
                        .wind
                        .as_mut()
                        .and_then(|w| w.turbulence.as_mut())
                        .ok_or("wind.turbulence.seed: the scenario has no [wind.turbulence]")?;
                    let mut p = *d.params();
                    p.seed = seed;
                    *d = crate::wind::Dryden::new(p);
                }
            }
            Self::WindSteady(a) => {
                scenario
                    .wind
                    .get_or_insert_with(Default::default)
                    .steady_earth_mps[a] = value;
            }
            Self::WindScale | Self::WindRotate => {
                let name = if *self == Self::WindScale {
                    "wind.steady_scale"
                } else {
                    "wind.steady_rotate_deg"
                };
                let w = scenario
                    .wind
                    .as_mut()
                    .ok_or_else(|| format!("{name}: the scenario has no [wind] to change"))?;
                let v = &mut w.steady_earth_mps;
                if *self == Self::WindScale {
                    *v *= value;
                } else {
                    let (s, c) = value.to_radians().sin_cos();
                    (v.x, v.y) = (c * v.x - s * v.y, s * v.x + c * v.y);
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Sets this parameter to `value` on `airframe`.
    pub fn apply_to_airframe(&self, airframe: &mut Airframe, value: f64) {
        match *self {
            Self::MassScale => airframe.mass_kg *= value,
            Self::InertiaScale(a) => airframe.inertia_body_kgm2[(a, a)] *= value,
            Self::InertiaScaleAll => airframe.inertia_body_kgm2 *= value,
            Self::ComOffset(a) => {
                airframe.com_base_m[a] += value;
                for r in &mut airframe.rotors {
                    r.position_body_m[a] -= value;
                }
            }
            Self::ThrustScale(i) => airframe.rotors[i].thrust_per_throttle_n *= value,
            Self::YawTorqueScale(i) => airframe.rotors[i].yaw_torque_per_throttle_nm *= value,
            Self::InflowScale(i) => airframe.rotors[i].inflow_coeff_n_per_mps *= value,
            Self::MotorTimeConstant => {
                for r in &mut airframe.rotors {
                    r.motor_time_constant_s = value;
                    r.motor_time_constant_down_s = value;
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_name_parses_and_unknown_ones_do_not() {
        for name in Parameter::known_names() {
            let name = name
                .replace("rotor1..rotor4", "rotor3")
                .replace("pulse1...", "pulse1.");
            assert!(Parameter::parse(&name).is_some(), "{name}");
        }
        for bad in [
            "airframe.mass",
            "rotor5.thrust_per_throttle_n_scale",
            "pulse0.amplitude",
            "controller.pid.anti_windup",
            "initial.roll_rad",
        ] {
            assert!(Parameter::parse(bad).is_none(), "{bad}");
        }
    }
}
