//! Why a run failed: the kind the summary counts, and the words the run table keeps.

use crate::models::ModelKind;
use std::fmt;

/// A run tipped past this roll or pitch, deg, has failed.
pub const FLIP_DEG: f64 = 90.0;
/// A closed-loop run that ends farther than this from its reference, m, has failed.
pub const LOST_M: f64 = 1.0;

/// What kind of failure a run had: what the summary counts runs by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum FailureKind {
    /// It stopped before its duration (a model without a ground reached it, say).
    Stopped,
    /// In a world that fails on collisions, a vehicle hit another or an obstacle.
    Collided,
    /// It tipped past [`FLIP_DEG`].
    Tipped,
    /// Closed loop, it ended farther than [`LOST_M`] from its reference.
    Lost,
    /// It gave no sample.
    NoSample,
    /// It could not be set up: the draw, the airframe or the scenario was refused.
    Setup,
}

impl fmt::Display for FailureKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FailureKind::Stopped => f.write_str("stopped early"),
            FailureKind::Collided => f.write_str("collided"),
            FailureKind::Tipped => write!(f, "tipped beyond {FLIP_DEG} deg"),
            FailureKind::Lost => write!(f, "ended beyond {LOST_M} m from its reference"),
            FailureKind::NoSample => f.write_str("no sample"),
            FailureKind::Setup => f.write_str("could not be set up"),
        }
    }
}

/// A failed run: its kind, and its words as the run table's `reason` column holds them. Made
/// only by the constructors below (which write the words) or read back from a table by
/// `Failure::from_reason` (which recognises them): the words and their reading are here
/// and nowhere else.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    kind: FailureKind,
    reason: String,
}

impl Failure {
    /// `model` stopped early, for `why`.
    pub fn stopped(model: ModelKind, why: &impl fmt::Display) -> Self {
        Self::of(FailureKind::Stopped, format!("{model}: {why}"))
    }

    /// On `model`, `vehicle` collided with `other` at `t_s`.
    pub fn collided(model: ModelKind, vehicle: &str, other: &str, t_s: f64) -> Self {
        Self::of(
            FailureKind::Collided,
            format!("{model}: collided: {vehicle} with {other} at t = {t_s} s"),
        )
    }

    /// `model` tipped to `tilt_deg`.
    pub fn tipped(model: ModelKind, tilt_deg: f64) -> Self {
        Self::of(
            FailureKind::Tipped,
            format!("{model}: tipped to {tilt_deg:.1} deg (beyond {FLIP_DEG})"),
        )
    }

    /// `model` ended `error_m` from its reference (in a world, `vehicle` did).
    pub fn lost(model: ModelKind, error_m: f64, vehicle: Option<&str>) -> Self {
        let mut reason =
            format!("{model}: ended {error_m:.3} m from its reference (beyond {LOST_M} m)");
        if let Some(v) = vehicle {
            reason += &format!(": vehicle '{v}'");
        }
        Self::of(FailureKind::Lost, reason)
    }

    /// `model` gave no sample.
    pub fn no_sample(model: ModelKind) -> Self {
        Self::of(FailureKind::NoSample, format!("{model}: no sample"))
    }

    /// The run could not be set up, for `why` (every model's row gets it).
    pub fn setup(why: String) -> Self {
        Self::of(FailureKind::Setup, why)
    }

    /// The one verdict on a model's run, for single vehicles and worlds alike, judged in
    /// this order (what comes first is the cause of what follows): it stopped early; it
    /// collided (`collision`: vehicle, other, time, where collisions fail a run); it tipped
    /// past [`FLIP_DEG`] (`tilt_deg`, its largest); it ended beyond [`LOST_M`] (`lost`: the
    /// error and, in a world, the vehicle, given for closed-loop runs); it gave no sample
    /// (a tilt that is not finite). `None`: it did not fail.
    pub(crate) fn judge(
        model: ModelKind,
        stopped: Option<&dyn fmt::Display>,
        collision: Option<(&str, &str, f64)>,
        tilt_deg: f64,
        lost: Option<(f64, Option<&str>)>,
    ) -> Option<Self> {
        if let Some(why) = stopped {
            Some(Self::stopped(model, &why))
        } else if let Some((vehicle, other, t_s)) = collision {
            Some(Self::collided(model, vehicle, other, t_s))
        } else if tilt_deg > FLIP_DEG {
            Some(Self::tipped(model, tilt_deg))
        } else if let Some((error_m, vehicle)) = lost.filter(|(e, _)| *e > LOST_M) {
            Some(Self::lost(model, error_m, vehicle))
        } else if !tilt_deg.is_finite() {
            Some(Self::no_sample(model))
        } else {
            None
        }
    }

    fn of(kind: FailureKind, reason: String) -> Self {
        Self { kind, reason }
    }

    /// The kind, which the summary counts.
    pub fn kind(&self) -> FailureKind {
        self.kind
    }

    /// The words, as the run table's `reason` column holds them.
    pub fn reason(&self) -> &str {
        &self.reason
    }

    /// The failure a run table's `reason` column holds, its kind recognised by the words the
    /// constructors write: a model's name in front for a run that ran, none for one that could
    /// not be set up.
    #[cfg_attr(not(feature = "cli"), allow(dead_code))]
    pub(crate) fn from_reason(reason: String) -> Self {
        let rest = match reason.split_once(": ") {
            Some((model, rest)) if model.parse::<ModelKind>().is_ok() => rest,
            _ => return Self::of(FailureKind::Setup, reason),
        };
        let kind = if rest.starts_with("tipped to ") {
            FailureKind::Tipped
        } else if rest.starts_with("ended ") && rest.contains(" from its reference (beyond ") {
            FailureKind::Lost
        } else if rest.starts_with("collided: ") {
            FailureKind::Collided
        } else if rest == "no sample" {
            FailureKind::NoSample
        } else {
            FailureKind::Stopped
        };
        Self::of(kind, reason)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::StopReason;

    #[test]
    fn every_failure_reads_back_from_its_words_as_itself() {
        // The run table keeps only the words, so a merged shard's summary counts what the
        // whole run's did only if each kind is recognised from them.
        let all = [
            Failure::stopped(ModelKind::Full, &StopReason::ReachedGround),
            Failure::stopped(
                ModelKind::Rapier,
                &"vehicle 'a' reached the ground at t = 1 s",
            ),
            Failure::collided(ModelKind::Rapier, "cf1", "wall", 0.093),
            Failure::tipped(ModelKind::Nonlinear, 93.14),
            Failure::lost(ModelKind::Linear, 1.066, None),
            Failure::lost(ModelKind::Full, 2.5, Some("b")),
            Failure::no_sample(ModelKind::Full),
            Failure::setup("airframe.mass_scale: -0.2 is not positive".into()),
            Failure::setup("the scenario's duration_s = 3 s: ...".into()),
        ];
        for f in all {
            assert_eq!(Failure::from_reason(f.reason().to_string()), f);
        }
        assert_eq!(
            Failure::tipped(ModelKind::Full, 93.14).reason(),
            "full: tipped to 93.1 deg (beyond 90)"
        );
        assert_eq!(
            FailureKind::Lost.to_string(),
            "ended beyond 1 m from its reference"
        );
    }
}
