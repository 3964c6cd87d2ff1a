//! Cheeseman-Bennett ground effect: extra thrust of a rotor near the ground.

use super::{BodyForce, BodyWrench, ForceContext, RotorThrust};
use crate::airframe::Airframe;
use nalgebra::Vector3;

/// Thrust near the ground over thrust far from it, `1 / (1 - (R / 4z)²)` for a rotor of
/// radius `R` at height `z`. The formula diverges as `z → R/4`; below `z = R/2` it is held at
/// its value there (4/3), the usual limit of its validity. Far from the ground it tends to 1
/// (1.0006 at z = 10 R).
pub fn ground_effect_factor(radius_m: f64, height_m: f64) -> f64 {
    let z = height_m.max(0.5 * radius_m);
    let k = radius_m / (4.0 * z);
    1.0 / (1.0 - k * k)
}

/// Ground effect as a [`BodyForce`]: each rotor with a radius gains `(k - 1) F_i` along body
/// +z at its hub, `k` the [`ground_effect_factor`] at the hub's height above z = 0. Rotors
/// without a radius get none (scenario files refuse `ground_effect` then).
#[derive(Debug, Clone)]
pub struct GroundEffect {
    thrust: RotorThrust,
}

impl GroundEffect {
    /// Ground effect on the rotors of `airframe`.
    pub fn new(airframe: &Airframe) -> Self {
        Self {
            thrust: RotorThrust::new(airframe),
        }
    }
}

impl BodyForce for GroundEffect {
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        let loads = self.thrust.loads(ctx);
        for (rotor, load) in self.thrust.rotors().iter().zip(loads) {
            let Some(radius) = rotor.radius_m else {
                continue;
            };
            let hub_height_m =
                ctx.position_earth_m.z + (ctx.r_earth_body.row(2) * rotor.position_body_m)[0];
            let extra = (ground_effect_factor(radius, hub_height_m) - 1.0) * load.thrust_n;
            wrench.add_force_at(&Vector3::new(0.0, 0.0, extra), &rotor.position_body_m);
        }
    }
}
