//! The loop that will fly: a design's controller, as it runs (its rotor-speed observer or
//! telemetry, integrators and computation delay), closed around the full linear plant of the airframe
//! (the rotor speeds whenever its motors lag), sampled with a zero-order hold. Its
//! eigenvalues, its loop-at-a-time margins at the plant input, and the warnings they call
//! for.

use super::design::{plant, LqrDesign, SpeedSource, INTEGRAL_STATES};
use super::riccati::{eigenvalues, zero_order_hold};
use crate::airframe::{Airframe, N_ROTORS};
use crate::control::margins::{loop_margins, LoopMargins};
use nalgebra::{Complex, DMatrix, DVector};

/// The conventional least gain margin, dB.
pub const MIN_GAIN_MARGIN_DB: f64 = 6.0;
/// The conventional least phase margin, degrees.
pub const MIN_PHASE_MARGIN_DEG: f64 = 30.0;

/// The sampled loop of a design on the full linear plant.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopAnalysis {
    /// States of the plant the loop is closed on: 16 when the airframe's motors lag, else 12.
    pub plant_states: usize,
    /// States of the controller: the observer's 4 rotor speeds, the integrators, the command
    /// in flight.
    pub controller_states: usize,
    /// Eigenvalues `z` of the closed loop at the sampling instants.
    pub eigenvalues: Vec<Complex<f64>>,
    /// The largest `|z|`.
    pub spectral_radius: f64,
    /// Margins at the plant input, each throttle channel broken in turn with the others
    /// closed (`None` when the loop is unstable: margins then mean nothing).
    pub margins: Option<[LoopMargins; N_ROTORS]>,
    /// Whether the design model leaves out the motor lag that the plant has.
    pub lag_left_out: bool,
    /// What the loop calls for (empty when it is stable with conventional margins).
    pub warnings: Vec<String>,
}

impl LoopAnalysis {
    /// `s = ln z / T` of each eigenvalue, 1/s.
    pub fn continuous_eigenvalues(&self, period_s: f64) -> Vec<Complex<f64>> {
        self.eigenvalues.iter().map(|z| z.ln() / period_s).collect()
    }

    /// Whether every eigenvalue is inside the unit circle.
    pub fn stable(&self) -> bool {
        self.spectral_radius < 1.0
    }
}

/// The closed loop broken at plant input `channel`: `(A_open, b, c)` with the loop
/// `v = w` its nominal closing.
struct Interconnection {
    ap: DMatrix<f64>,
    bp: DMatrix<f64>,
    /// Controller: `x_c⁺ = A_c x_c + B_c y`, `y_c = Y_x x_c + Y_y y`, `y` the 12 body states
    /// (and the 4 rotor speeds with telemetry).
    ac: DMatrix<f64>,
    bc: DMatrix<f64>,
    yx: DMatrix<f64>,
    yy: DMatrix<f64>,
}

impl Interconnection {
    fn sizes(&self) -> (usize, usize) {
        (self.ap.nrows(), self.ac.nrows())
    }

    /// `C_p`: what the controller measures of the plant state, its first `y` entries (the
    /// body states, and the rotor speeds with telemetry).
    fn cp(&self) -> DMatrix<f64> {
        let (np, ny) = (self.ap.nrows(), self.yy.ncols());
        let mut c = DMatrix::zeros(ny, np);
        for i in 0..ny {
            c[(i, i)] = 1.0;
        }
        c
    }

    /// The loop with the plant's input channels in `mask` driven by the controller, the
    /// others not.
    fn open(&self, mask: &[f64; N_ROTORS]) -> DMatrix<f64> {
        let (np, nc) = self.sizes();
        let e = DMatrix::from_diagonal(&DVector::from_row_slice(mask));
        let cp = self.cp();
        let mut a = DMatrix::zeros(np + nc, np + nc);
        a.view_mut((0, 0), (np, np))
            .copy_from(&(&self.ap + &self.bp * &e * &self.yy * &cp));
        a.view_mut((0, np), (np, nc))
            .copy_from(&(&self.bp * &e * &self.yx));
        a.view_mut((np, 0), (nc, np)).copy_from(&(&self.bc * &cp));
        a.view_mut((np, np), (nc, nc)).copy_from(&self.ac);
        a
    }

    /// `(A_open, b, c)` for `channel` broken.
    fn broken(&self, channel: usize) -> (DMatrix<f64>, DVector<f64>, DVector<f64>) {
        let (np, nc) = self.sizes();
        let mut mask = [1.0; N_ROTORS];
        mask[channel] = 0.0;
        let a = self.open(&mask);
        let mut b = DVector::zeros(np + nc);
        b.rows_mut(0, np).copy_from(&self.bp.column(channel));
        let cp = self.cp();
        let mut c = DVector::zeros(np + nc);
        c.rows_mut(0, np)
            .copy_from(&(self.yy.row(channel) * &cp).transpose());
        c.rows_mut(np, nc)
            .copy_from(&self.yx.row(channel).transpose());
        (a, b, c)
    }
}

/// The controller of `design` as a linear system, and the truth plant of `airframe`.
fn interconnection(design: &LqrDesign, airframe: &Airframe) -> Interconnection {
    let layout = design.layout;
    let t = design.period_s;
    // The truth: the rotor speeds whenever the airframe has them (`plant` falls back to the
    // 12 body states otherwise).
    let (a, b) = plant(airframe, true);
    let truth_speeds = a.nrows() == 16;
    let (ap, bp) = zero_order_hold(&a, &b, t);
    // Measured: the body states, and the rotor speeds with telemetry. Controller states:
    // observer speeds (without telemetry), integrators, command in flight.
    let telemetry =
        layout.speeds && truth_speeds && design.options.rotor_speeds == SpeedSource::Telemetry;
    let ny = if telemetry { 16 } else { 12 };
    let n_obs = if layout.speeds && !telemetry {
        N_ROTORS
    } else {
        0
    };
    let (n_int, n_del) = (
        layout.integrators(),
        if layout.delay { N_ROTORS } else { 0 },
    );
    let nc = n_obs + n_int + n_del;
    let k = &design.k;
    // u_c = -K_x y - K_ω ω̂ - K_ξ ξ - K_d d = U_y y + U_x x_c.
    let uy = -k.columns(0, ny);
    let mut ux = DMatrix::zeros(N_ROTORS, nc);
    if n_obs > 0 {
        ux.columns_mut(0, n_obs)
            .copy_from(&(-k.columns(12, N_ROTORS)));
    }
    let kz0 = layout.integral_start();
    if n_int + n_del > 0 {
        ux.columns_mut(n_obs, n_int + n_del)
            .copy_from(&(-k.columns(kz0, n_int + n_del)));
    }
    // What goes to the plant: the command in flight with the delay, else u_c.
    let (yx, yy) = if layout.delay {
        let mut yx = DMatrix::zeros(N_ROTORS, nc);
        for i in 0..N_ROTORS {
            yx[(i, n_obs + n_int + i)] = 1.0;
        }
        (yx, DMatrix::zeros(N_ROTORS, ny))
    } else {
        (ux.clone(), uy.clone())
    };
    let mut ac = DMatrix::zeros(nc, nc);
    let mut bc = DMatrix::zeros(nc, ny);
    if n_obs > 0 {
        // The observer: the motor block of the design's own 16-state model (the motors the
        // controller believes in), held over the period, driven by what it sends.
        let (phi, gamma) = zero_order_hold(
            &design.a.view((12, 12), (N_ROTORS, N_ROTORS)).into_owned(),
            &design.b.view((12, 0), (N_ROTORS, N_ROTORS)).into_owned(),
            t,
        );
        let rows = &phi * DMatrix::<f64>::identity(N_ROTORS, N_ROTORS).resize(N_ROTORS, nc, 0.0)
            + &gamma * &yx;
        ac.rows_mut(0, n_obs).copy_from(&rows);
        bc.rows_mut(0, n_obs).copy_from(&(&gamma * &yy));
    }
    let mut row = n_obs;
    for (on, state) in layout.integral.iter().zip(INTEGRAL_STATES) {
        if *on {
            ac[(row, row)] = 1.0;
            bc[(row, state)] = t;
            row += 1;
        }
    }
    if n_del > 0 {
        ac.rows_mut(row, n_del).copy_from(&ux);
        bc.rows_mut(row, n_del).copy_from(&uy);
    }
    Interconnection {
        ap,
        bp,
        ac,
        bc,
        yx,
        yy,
    }
}

/// The sampled loop of `design`'s controller on `airframe`'s full linear plant.
pub fn analyse(design: &LqrDesign, airframe: &Airframe) -> LoopAnalysis {
    let ic = interconnection(design, airframe);
    let (np, nc) = ic.sizes();
    let closed = ic.open(&[1.0; N_ROTORS]);
    let eig = eigenvalues(&closed).unwrap_or_default();
    let radius = if eig.is_empty() {
        f64::NAN
    } else {
        eig.iter().map(|z| z.norm()).fold(0.0, f64::max)
    };
    let stable = radius < 1.0;
    let margins = stable.then(|| {
        std::array::from_fn(|j| {
            let (a, b, c) = ic.broken(j);
            loop_margins(&a, &b, &c, design.period_s)
        })
    });
    let lag_left_out = np == 16 && !design.layout.speeds;
    let tau = airframe
        .rotors
        .iter()
        .map(|r| r.motor_time_constant_s)
        .fold(0.0, f64::max);
    let mut warnings = Vec::new();
    let why = if lag_left_out {
        format!(
            "; the design model leaves out the motor lag (τ = {tau} s): design on the 16-state model (the default)"
        )
    } else {
        String::new()
    };
    if !stable {
        let worst = eig
            .iter()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .map(|z| z.ln() / design.period_s)
            .unwrap_or_default();
        warnings.push(format!(
            "LQR: the sampled loop on the {np}-state plant is unstable: |z| = {radius:.5}, s = {:.3} ± {:.2}i 1/s (it grows ×2 every {:.2} s){why}",
            worst.re,
            worst.im.abs(),
            std::f64::consts::LN_2 / worst.re.max(f64::MIN_POSITIVE)
        ));
    } else if let Some(m) = &margins {
        let mut low = Vec::new();
        for (j, c) in m.iter().enumerate() {
            let gm = c.gain_up_db().min(-c.gain_down_db());
            if gm < MIN_GAIN_MARGIN_DB {
                low.push(format!("rotor {}: gain margin {gm:.1} dB", j + 1));
            }
            if let Some(pm) = c.phase_deg {
                if pm < MIN_PHASE_MARGIN_DEG {
                    low.push(format!("rotor {}: phase margin {pm:.1}°", j + 1));
                }
            }
        }
        if !low.is_empty() {
            warnings.push(format!(
                "LQR: margins below the conventional {MIN_GAIN_MARGIN_DB} dB and {MIN_PHASE_MARGIN_DEG}° ({}){why}",
                low.join(", ")
            ));
        }
    }
    LoopAnalysis {
        plant_states: np,
        controller_states: nc,
        eigenvalues: eig,
        spectral_radius: radius,
        margins,
        lag_left_out,
        warnings,
    }
}
