//! Wind, in the earth frame: a steady part, discrete "1 - cosine" gusts and Dryden
//! turbulence. Sampled once per step and held over it (as RotorPy does); every aerodynamic
//! term sees the air-relative velocity `v - Rᵀ w`.

mod dryden;

pub use dryden::{Dryden, DrydenParams};
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// A discrete gust `w(t) = (peak / 2) (1 - cos(2π (t - start) / duration))` while it lasts
/// (MIL-F-8785C's discrete gust shape), zero outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gust {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s (> 0).
    pub duration_s: f64,
    /// Its peak, reached halfway, earth frame, m/s.
    pub peak_earth_mps: Vector3<f64>,
}

impl Gust {
    /// Its velocity at `t_s`, earth frame, m/s.
    pub fn velocity_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        let tau = t_s - self.start_s;
        if !(0.0..=self.duration_s).contains(&tau) {
            return Vector3::zeros();
        }
        self.peak_earth_mps * (0.5 * (1.0 - (TAU * tau / self.duration_s).cos()))
    }
}

/// The wind a vehicle flies through.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WindField {
    /// Steady wind, earth frame, m/s (default 0).
    pub steady_earth_mps: Vector3<f64>,
    /// Gusts on top of it (default none).
    pub gusts: Vec<Gust>,
    /// Dryden turbulence on top of both (default none).
    pub turbulence: Option<Dryden>,
}

impl WindField {
    /// The wind at `t_s`, earth frame, m/s.
    pub fn velocity_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        let w = self
            .gusts
            .iter()
            .fold(self.steady_earth_mps, |w, g| w + g.velocity_earth_mps(t_s));
        match &self.turbulence {
            Some(d) => w + d.velocity_earth_mps(t_s),
            None => w,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gust_rises_to_its_peak_halfway_and_is_gone_after() {
        let g = Gust {
            start_s: 3.0,
            duration_s: 1.0,
            peak_earth_mps: Vector3::new(0.0, 3.0, 0.0),
        };
        let w = WindField {
            steady_earth_mps: Vector3::new(2.0, 0.0, 0.0),
            gusts: vec![g],
            turbulence: None,
        };
        assert_eq!(w.velocity_earth_mps(2.9), Vector3::new(2.0, 0.0, 0.0));
        assert!(
            (w.velocity_earth_mps(3.5).y - 3.0).abs() < 1e-15,
            "peak halfway"
        );
        assert!(
            (w.velocity_earth_mps(3.25).y - 1.5).abs() < 1e-15,
            "half at a quarter"
        );
        assert!(w.velocity_earth_mps(4.0).y.abs() < 1e-15);
        assert_eq!(w.velocity_earth_mps(4.1).y, 0.0);
    }
}
