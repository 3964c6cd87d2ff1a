//! Fixed-step integrators, kept apart from the models: any [`OdeSystem`] can be stepped.

use std::ops::{Add, Mul};

/// A system `ẋ = f(t, x, u)`: the model is one function, the integrator another type.
pub trait OdeSystem {
    /// Flat state vector.
    type Vector: Copy + Add<Output = Self::Vector> + Mul<f64, Output = Self::Vector>;
    /// Input held constant over a step.
    type Input;
    /// `ẋ = f(t, x, u)`, `t` in seconds.
    fn derivative(&self, t_s: f64, x: &Self::Vector, u: &Self::Input) -> Self::Vector;
    /// Brings a stepped state back onto its manifold (for example renormalises a quaternion).
    fn project(&self, _x: &mut Self::Vector) {}
}

/// A one-step method.
pub trait Integrator {
    /// Advance `x` from time `t` by `dt` with `u` held constant.
    fn step<S: OdeSystem>(
        &self,
        system: &S,
        t: f64,
        x: &S::Vector,
        u: &S::Input,
        dt: f64,
    ) -> S::Vector;
}

/// Classical fourth-order Runge-Kutta: local error O(dt⁵), global O(dt⁴).
#[derive(Debug, Clone, Copy, Default)]
pub struct Rk4;

impl Integrator for Rk4 {
    #[inline]
    fn step<S: OdeSystem>(
        &self,
        system: &S,
        t: f64,
        x: &S::Vector,
        u: &S::Input,
        dt: f64,
    ) -> S::Vector {
        let half = t + dt / 2.0;
        let k1 = system.derivative(t, x, u);
        let k2 = system.derivative(half, &(*x + k1 * (dt / 2.0)), u);
        let k3 = system.derivative(half, &(*x + k2 * (dt / 2.0)), u);
        let k4 = system.derivative(t + dt, &(*x + k3 * dt), u);
        let mut next = *x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        system.project(&mut next);
        next
    }
}

/// Explicit Euler, first order: for comparison and tests.
#[derive(Debug, Clone, Copy, Default)]
pub struct ExplicitEuler;

impl Integrator for ExplicitEuler {
    fn step<S: OdeSystem>(
        &self,
        system: &S,
        t: f64,
        x: &S::Vector,
        u: &S::Input,
        dt: f64,
    ) -> S::Vector {
        let mut next = *x + system.derivative(t, x, u) * dt;
        system.project(&mut next);
        next
    }
}

#[cfg(test)]
mod tests {
    //! Analytic references: `ẋ = -x` has `x(t) = e^{-t}`; `ẋ = cos t` has `x(t) = sin t`.
    use super::*;
    use nalgebra::Vector1;

    struct Decay;
    impl OdeSystem for Decay {
        type Vector = Vector1<f64>;
        type Input = ();
        fn derivative(&self, _: f64, x: &Self::Vector, _: &()) -> Self::Vector {
            -x
        }
    }

    struct Forced;
    impl OdeSystem for Forced {
        type Vector = Vector1<f64>;
        type Input = ();
        fn derivative(&self, t: f64, _: &Self::Vector, _: &()) -> Self::Vector {
            Vector1::new(t.cos())
        }
    }

    #[test]
    fn rk4_sees_the_time_of_each_stage() {
        // A time-dependent right-hand side: RK4 reduces to Simpson's rule, whose error over
        // [0, 1] in 10 steps is below h⁴/2880 max|cos⁽⁴⁾| = 3.5e-8; passing a wrong stage time
        // (t instead of t + dt/2, say) makes it first order, ~5e-2.
        let mut x = Vector1::new(0.0);
        for k in 0..10 {
            x = Rk4.step(&Forced, k as f64 * 0.1, &x, &(), 0.1);
        }
        assert!((x[0] - 1f64.sin()).abs() < 3.5e-8, "{}", x[0]);
    }

    fn error_at_one<I: Integrator>(i: I, n: usize) -> f64 {
        let dt = 1.0 / n as f64;
        let mut x = Vector1::new(1.0);
        for _ in 0..n {
            x = i.step(&Decay, 0.0, &x, &(), dt);
        }
        (x[0] - (-1.0f64).exp()).abs()
    }

    #[test]
    fn rk4_is_fourth_order() {
        // Halving dt divides a fourth-order global error by 2⁴ = 16; allow 14..18 for the
        // higher-order terms still present at dt = 0.1.
        let ratio = error_at_one(Rk4, 10) / error_at_one(Rk4, 20);
        assert!((14.0..18.0).contains(&ratio), "RK4 error ratio {ratio}");
    }

    #[test]
    fn euler_is_first_order() {
        // First order: halving dt halves the error; 1.8..2.2 at dt = 0.01.
        let ratio = error_at_one(ExplicitEuler, 100) / error_at_one(ExplicitEuler, 200);
        assert!((1.8..2.2).contains(&ratio), "Euler error ratio {ratio}");
    }
}
