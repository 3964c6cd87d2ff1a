//! The tidy CSV: one row per model per sample, written to disk as the samples come.

use super::output::{output_file_builder, ReportError};
use crate::models::ModelKind;
use crate::sim::{RunError, Sample, SampleSink};
use std::io::{BufWriter, Seek, Write};
use std::path::{Path, PathBuf};

/// The CSV header: state in SI units (angles in radians, earth z up, body-frame velocities
/// and rates), then the four throttles.
pub const CSV_HEADER: [&str; 18] = [
    "model", "t", "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "delta1",
    "delta2", "delta3", "delta4",
];

/// Extra CSV columns of scenarios with a ground: contact (0/1) and total normal force (N);
/// empty for models without a ground.
pub const CSV_CONTACT_HEADER: [&str; 2] = ["in_contact", "normal_force"];

/// Extra CSV columns of scenarios with wind: the wind, earth frame, m/s.
pub const CSV_WIND_HEADER: [&str; 3] = ["wind_x", "wind_y", "wind_z"];

/// Extra CSV columns of airframes with rotor speeds (`max_speed_radps`): rad/s.
pub const CSV_ROTOR_SPEED_HEADER: [&str; 4] = ["omega1", "omega2", "omega3", "omega4"];

/// Extra CSV columns of scenarios with `[sensors]`: the state as the controller gets it
/// (position, attitude and velocity from the motion capture, rates from the gyro, delayed by
/// the latency) and the accelerometer's specific force, body axes, m/s².
pub const CSV_MEASURED_HEADER: [&str; 15] = [
    "meas_x",
    "meas_y",
    "meas_z",
    "meas_phi",
    "meas_theta",
    "meas_psi",
    "meas_u",
    "meas_v",
    "meas_w",
    "meas_p",
    "meas_q",
    "meas_r",
    "meas_accel_x",
    "meas_accel_y",
    "meas_accel_z",
];

/// Which optional columns a CSV has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CsvColumns {
    /// A `vehicle` column after `model` (worlds of several vehicles).
    pub vehicle: bool,
    /// [`CSV_CONTACT_HEADER`] after the throttles.
    pub contact: bool,
    /// [`CSV_WIND_HEADER`] after those.
    pub wind: bool,
    /// [`CSV_ROTOR_SPEED_HEADER`] after those.
    pub rotor_speeds: bool,
    /// [`CSV_MEASURED_HEADER`] after those.
    pub measured: bool,
}

use crate::text::format_number;

impl CsvColumns {
    /// The header, `model` first, in the CSV's order.
    pub fn header(&self) -> Vec<&'static str> {
        let mut header: Vec<&str> = CSV_HEADER.to_vec();
        if self.vehicle {
            header.insert(1, "vehicle");
        }
        if self.contact {
            header.extend(CSV_CONTACT_HEADER);
        }
        if self.wind {
            header.extend(CSV_WIND_HEADER);
        }
        if self.rotor_speeds {
            header.extend(CSV_ROTOR_SPEED_HEADER);
        }
        if self.measured {
            header.extend(CSV_MEASURED_HEADER);
        }
        header
    }

    /// One sample's numbers in the order of [`CsvColumns::header`] after `model` and
    /// `vehicle` (`t` first);
    /// what the CSV leaves empty is NaN, `in_contact` is 0 or 1.
    pub fn values(&self, s: &Sample) -> Vec<f64> {
        let mut out = vec![s.t_s];
        out.extend(s.state.to_vector().iter());
        out.extend(s.throttles);
        if self.contact {
            match s.contact {
                Some(c) => out.extend([f64::from(u8::from(c.in_contact)), c.normal_force_n]),
                None => out.extend([f64::NAN; 2]),
            }
        }
        if self.wind {
            out.extend(s.wind_earth_mps.iter());
        }
        if self.rotor_speeds {
            out.extend(s.rotor_speeds_radps.unwrap_or([f64::NAN; 4]));
        }
        if self.measured {
            match &s.measured {
                Some(m) => {
                    out.extend(m.state.to_vector().iter());
                    out.extend(m.specific_force_body_mps2.iter());
                }
                None => out.extend([f64::NAN; 15]),
            }
        }
        out
    }
}

/// One row of the CSV for `model` at `s`.
fn row(
    model: ModelKind,
    vehicle: Option<&str>,
    s: &Sample,
    columns: CsvColumns,
    out: &mut Vec<String>,
) {
    out.clear();
    out.push(model.name().to_string());
    if let Some(v) = vehicle {
        out.push(v.to_string());
    }
    out.push(format_number(s.t_s));
    out.extend(s.state.to_vector().iter().map(|v| format_number(*v)));
    out.extend(s.throttles.iter().map(|v| format_number(*v)));
    if columns.contact {
        match s.contact {
            Some(c) => {
                out.push(if c.in_contact { "1" } else { "0" }.into());
                out.push(format_number(c.normal_force_n));
            }
            None => out.extend([String::new(), String::new()]),
        }
    }
    if columns.wind {
        out.extend(s.wind_earth_mps.iter().map(|v| format_number(*v)));
    }
    if columns.rotor_speeds {
        match s.rotor_speeds_radps {
            Some(w) => out.extend(w.iter().map(|v| format_number(*v))),
            None => out.extend(std::iter::repeat_n(String::new(), 4)),
        }
    }
    if columns.measured {
        match &s.measured {
            Some(m) => {
                out.extend(m.state.to_vector().iter().map(|v| format_number(*v)));
                out.extend(m.specific_force_body_mps2.iter().map(|v| format_number(*v)));
            }
            None => out.extend(std::iter::repeat_n(String::new(), 15)),
        }
    }
}

/// The CSV of a run of several models, streamed: each model's rows go to its own temporary
/// file in the output folder as they are made (models may be stepped in lockstep), and
/// [`CsvParts::finish`] joins them, model by model, into one file.
pub struct CsvParts {
    dir: PathBuf,
    columns: CsvColumns,
    parts: Vec<(ModelKind, csv::Writer<BufWriter<tempfile::NamedTempFile>>)>,
    record: Vec<String>,
}

impl CsvParts {
    /// Parts in `dir` (which must exist) for these models, in this order.
    pub fn new(dir: &Path, models: &[ModelKind], columns: CsvColumns) -> Result<Self, ReportError> {
        let mut parts = Vec::new();
        for m in models {
            let f = output_file_builder()
                .prefix(&format!(".quadsim-{m}-"))
                .suffix(".csv.part")
                .tempfile_in(dir)
                .map_err(|error| ReportError::io(dir, error))?;
            let w = csv::WriterBuilder::new()
                .has_headers(false)
                .from_writer(BufWriter::new(f));
            parts.push((*m, w));
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            columns,
            parts,
            record: Vec::new(),
        })
    }

    /// Header plus every part, in model order, into a new temporary file of the output
    /// folder (the parts are deleted).
    pub fn finish(self) -> Result<tempfile::NamedTempFile, ReportError> {
        let dir = &self.dir;
        let io = |error| ReportError::io(dir, error);
        let out = output_file_builder()
            .prefix(".quadsim-")
            .suffix(".csv.tmp")
            .tempfile_in(dir)
            .map_err(io)?;
        let mut w = BufWriter::new(out);
        let header = self.columns.header();
        writeln!(w, "{}", header.join(",")).map_err(io)?;
        for (_, part) in self.parts {
            let mut f = part
                .into_inner()
                .map_err(|e| io(e.into_error()))?
                .into_inner()
                .map_err(|e| io(e.into_error()))?;
            f.as_file_mut().rewind().map_err(io)?;
            std::io::copy(f.as_file_mut(), &mut w).map_err(io)?;
        }
        let out = w.into_inner().map_err(|e| io(e.into_error()))?;
        out.as_file().sync_all().map_err(io)?;
        Ok(out)
    }
}

impl CsvParts {
    /// Writes `vehicle`'s `sample` on `model` (a CSV with the `vehicle` column).
    pub fn sample_of(
        &mut self,
        model: ModelKind,
        vehicle: &str,
        sample: &Sample,
    ) -> Result<(), RunError> {
        let Some((_, w)) = self.parts.iter_mut().find(|(m, _)| *m == model) else {
            return Ok(());
        };
        row(model, Some(vehicle), sample, self.columns, &mut self.record);
        w.write_record(&self.record)
            .map_err(|e| RunError::Sink(format!("{}: {e}", self.dir.display())))
    }
}

impl SampleSink for CsvParts {
    fn sample(&mut self, model: ModelKind, sample: &Sample) -> Result<(), RunError> {
        let Some((_, w)) = self.parts.iter_mut().find(|(m, _)| *m == model) else {
            return Ok(());
        };
        row(model, None, sample, self.columns, &mut self.record);
        w.write_record(&self.record)
            .map_err(|e| RunError::Sink(format!("{}: {e}", self.dir.display())))
    }
}

/// The parts' folder (the writers hold no printable state).
impl std::fmt::Debug for CsvParts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CsvParts({})", self.dir.display())
    }
}
