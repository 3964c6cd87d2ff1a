//! The IDSIA nano-drone benchmark's preprocessing, as an option (off by default): zero-phase
//! Butterworth low-pass filters on the measured state and the rotor speeds, and the inputs
//! delayed by a few rows (its `processing/csv_to_processed.ipynb`: scipy's
//! `butter(4, cutoff, fs=fs, output="sos")` and `sosfiltfilt`, through sci-rs's port).

use super::table::{Column, FlightLog, TableError};
use crate::frames::EulerZyx;
use nalgebra::{Quaternion, UnitQuaternion};
use sci_rs::signal::filter::design::{butter_dyn, DigitalFilter, FilterBandType, FilterOutputType};
use sci_rs::signal::filter::sosfiltfilt_dyn;

/// The benchmark's preprocessing: each group's cut-off, Hz, the filters' order and the rows
/// the commands are delayed by (the defaults are the benchmark's).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct BenchmarkFilter {
    /// Butterworth order (default 4).
    pub order: usize,
    /// Position `x y z`, Hz (default 10).
    pub position_hz: f64,
    /// Attitude (the quaternion, or the Euler angles), Hz (default 12).
    pub attitude_hz: f64,
    /// Velocity `vx vy vz`, Hz (default 18).
    pub velocity_hz: f64,
    /// Body rates `p q r`, Hz (default 18).
    pub rates_hz: f64,
    /// The commands (`omega*`, `throttle*`, `pwm*`), Hz (default 20).
    pub commands_hz: f64,
    /// The commands delayed by this many rows, the first ones missing (default 3: the
    /// benchmark's alignment of its rotor speeds).
    pub command_delay_rows: usize,
}

impl Default for BenchmarkFilter {
    fn default() -> Self {
        Self {
            order: 4,
            position_hz: 10.0,
            attitude_hz: 12.0,
            velocity_hz: 18.0,
            rates_hz: 18.0,
            commands_hz: 20.0,
            command_delay_rows: 3,
        }
    }
}

/// `x` through the zero-phase Butterworth low-pass of `order` at `cutoff_hz`, sampled at
/// `fs_hz`: scipy's `sosfiltfilt(butter(order, cutoff_hz, fs=fs_hz, output="sos"), x)`.
pub fn zero_phase_lowpass(x: &[f64], order: usize, cutoff_hz: f64, fs_hz: f64) -> Vec<f64> {
    let DigitalFilter::Sos(sos) = butter_dyn(
        order,
        vec![cutoff_hz],
        Some(FilterBandType::Lowpass),
        Some(false),
        Some(FilterOutputType::Sos),
        Some(fs_hz),
    ) else {
        return x.to_vec();
    };
    sosfiltfilt_dyn(x.iter(), &sos.sos)
}

impl BenchmarkFilter {
    /// `log` preprocessed: each group filtered (a column with a missing value is filtered in
    /// its finite stretches, each long enough for the filter's padding; shorter stretches are
    /// left as they are), the quaternion kept unit and in one hemisphere and the Euler angles
    /// taken from it, and the commands delayed. Refused: a log whose rate does not exceed
    /// twice the highest cut-off.
    pub fn apply(&self, log: &FlightLog) -> Result<FlightLog, TableError> {
        let t = log.t_s();
        let mut d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        d.sort_by(f64::total_cmp);
        let step = d.get(d.len() / 2).copied().unwrap_or(f64::NAN);
        let fs = 1.0 / step;
        let highest = [
            self.position_hz,
            self.attitude_hz,
            self.velocity_hz,
            self.rates_hz,
            self.commands_hz,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        if !(fs.is_finite() && fs > 2.0 * highest && self.order >= 1 && self.order <= 10) {
            return Err(TableError::Invalid(format!(
                "the benchmark's filter needs a log sampled faster than twice its highest cut-off ({highest} Hz) and an order of 1 to 10; this log's rate is {fs:.3} Hz"
            )));
        }
        let cutoff = |name: &str| -> Option<f64> {
            match name {
                "x" | "y" | "z" => Some(self.position_hz),
                "vx" | "vy" | "vz" => Some(self.velocity_hz),
                "p" | "q" | "r" => Some(self.rates_hz),
                "qw" | "qx" | "qy" | "qz" | "roll" | "pitch" | "yaw" => Some(self.attitude_hz),
                n if is_command(n) => Some(self.commands_hz),
                _ => None,
            }
        };
        let mut columns: Vec<Column> = log.columns().to_vec();
        // The quaternion's columns, when the log has all four.
        let q_idx: Option<[usize; 4]> = ["qw", "qx", "qy", "qz"]
            .iter()
            .map(|n| columns.iter().position(|c| c.name == *n))
            .collect::<Option<Vec<usize>>>()
            .and_then(|v| v.try_into().ok());
        let has_q = q_idx.is_some();
        // The quaternion in one hemisphere (q and -q are one attitude) before it is filtered.
        if let Some(idx) = q_idx {
            let mut last: Option<[f64; 4]> = None;
            for k in 0..t.len() {
                let q: [f64; 4] = std::array::from_fn(|i| columns[idx[i]].values[k]);
                if q.iter().any(|v| !v.is_finite()) {
                    continue;
                }
                if let Some(l) = last {
                    if (0..4).map(|i| l[i] * q[i]).sum::<f64>() < 0.0 {
                        for &i in &idx {
                            columns[i].values[k] = -columns[i].values[k];
                        }
                    }
                }
                last = Some(std::array::from_fn(|i| columns[idx[i]].values[k]));
            }
        }
        for c in &mut columns {
            let Some(hz) = cutoff(&c.name) else { continue };
            // With a quaternion, the Euler angles are recomputed from it below.
            if has_q && matches!(c.name.as_str(), "roll" | "pitch" | "yaw") {
                continue;
            }
            if matches!(c.name.as_str(), "roll" | "pitch" | "yaw") {
                let mut unwrap = crate::frames::YawUnwrap::new(0.0);
                for v in c.values.iter_mut().filter(|v| v.is_finite()) {
                    *v = unwrap.unwrap(*v);
                }
            }
            c.values = filtered_stretches(&c.values, self.order, hz, fs);
        }
        if let Some([w, x, y, z]) = q_idx {
            let mut euler: [Vec<f64>; 3] = Default::default();
            for k in 0..t.len() {
                let q = UnitQuaternion::from_quaternion(Quaternion::new(
                    columns[w].values[k],
                    columns[x].values[k],
                    columns[y].values[k],
                    columns[z].values[k],
                ));
                for (i, c) in [w, x, y, z].into_iter().enumerate() {
                    columns[c].values[k] = [q.w, q.i, q.j, q.k][i];
                }
                let e = EulerZyx::from_q_earth_body(&q);
                euler[0].push(e.roll_rad);
                euler[1].push(e.pitch_rad);
                euler[2].push(e.yaw_rad);
            }
            for (name, values) in ["roll", "pitch", "yaw"].into_iter().zip(euler) {
                if let Some(c) = columns.iter_mut().find(|c| c.name == name) {
                    c.values = values;
                }
            }
        }
        let n = self.command_delay_rows.min(t.len());
        for c in columns.iter_mut().filter(|c| is_command(&c.name)) {
            let mut delayed = vec![f64::NAN; n];
            delayed.extend_from_slice(&c.values[..t.len() - n]);
            c.values = delayed;
        }
        FlightLog::new(t.to_vec(), columns)
    }
}

/// A command column: `omega1..4`, `throttle1..4` or `pwm1..4`.
fn is_command(name: &str) -> bool {
    ["omega", "throttle", "pwm"].iter().any(|p| {
        name.strip_prefix(p)
            .is_some_and(|i| matches!(i, "1" | "2" | "3" | "4"))
    })
}

/// `x` filtered in each stretch of finite values long enough for sosfiltfilt's odd padding
/// (3 × (2 × sections + 1) samples on each side); shorter stretches and missing values stay.
fn filtered_stretches(x: &[f64], order: usize, cutoff_hz: f64, fs_hz: f64) -> Vec<f64> {
    let sections = order.div_ceil(2);
    let pad = 3 * (2 * sections + 1);
    let mut out = x.to_vec();
    let mut k = 0;
    while k < x.len() {
        if !x[k].is_finite() {
            k += 1;
            continue;
        }
        let start = k;
        while k < x.len() && x[k].is_finite() {
            k += 1;
        }
        if k - start > pad {
            out[start..k].copy_from_slice(&zero_phase_lowpass(
                &x[start..k],
                order,
                cutoff_hz,
                fs_hz,
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_filter_passes_the_slow_and_stops_the_fast_without_delay() {
        // At 100 Hz, a 4th-order Butterworth at 10 Hz passes 1 Hz with gain 1 - 1e-8 and no
        // phase (forward and backward), and takes 40 Hz down by (40/10)^(-4·2) ≈ 1.5e-5 (its
        // magnitude squared twice over, |H|² = 1/(1 + (f/fc)^8)). Away from the ends (the
        // padding's transient), the slow sine comes back within 1e-6 and the fast one under
        // 1e-3 of its amplitude.
        let fs = 100.0;
        let n = 1000;
        let slow: Vec<f64> = (0..n)
            .map(|k| (2.0 * std::f64::consts::PI * 1.0 * k as f64 / fs).sin())
            .collect();
        let fast: Vec<f64> = (0..n)
            .map(|k| (2.0 * std::f64::consts::PI * 40.0 * k as f64 / fs).sin())
            .collect();
        let (s, f) = (
            zero_phase_lowpass(&slow, 4, 10.0, fs),
            zero_phase_lowpass(&fast, 4, 10.0, fs),
        );
        for k in 100..n - 100 {
            assert!(
                (s[k] - slow[k]).abs() < 1e-6,
                "{k}: {} against {}",
                s[k],
                slow[k]
            );
            assert!(f[k].abs() < 1e-3, "{k}: {}", f[k]);
        }
    }
}
