//! The airframes built into the library: every file of `models/`, embedded at build time, so a
//! built-in airframe loads by name with no source tree in reach; and [`AirframeSource`], where
//! a run's airframe comes from.

use super::{Airframe, AirframeError};
use std::fmt;
use std::path::{Path, PathBuf};

/// One built-in airframe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BuiltinAirframe {
    /// The name it is reached by: the file stem (`quadrotor`, `crazyflie`, `cf2x`).
    pub name: &'static str,
    /// Its file in the repository, relative to the root (`models/quadrotor.urdf`).
    pub path: &'static str,
    /// The URDF text, byte for byte the file's.
    pub urdf: &'static str,
}

macro_rules! builtin {
    ($name:literal, $path:literal) => {
        BuiltinAirframe {
            name: $name,
            path: $path,
            urdf: include_str!(concat!("../../", $path)),
        }
    };
}

/// The built-in airframes, sorted by name: every `.urdf` of `models/` (a test checks that
/// none is missing). `cf2x`, `cf2p` and `racer` are gym-pybullet-drones' files, unmodified
/// (MIT licence, `models/gym-pybullet-drones/LICENSE`).
pub const BUILTIN_AIRFRAMES: &[BuiltinAirframe] = &[
    builtin!("cf2p", "models/gym-pybullet-drones/cf2p.urdf"),
    builtin!("cf2x", "models/gym-pybullet-drones/cf2x.urdf"),
    builtin!("crazyflie", "models/crazyflie.urdf"),
    builtin!("crazyflie_brushless", "models/crazyflie_brushless.urdf"),
    builtin!("gym_x", "models/gym_x.urdf"),
    builtin!("offset_body", "models/offset_body.urdf"),
    QUADROTOR,
    builtin!("quadrotor_drag", "models/quadrotor_drag.urdf"),
    builtin!("racer", "models/gym-pybullet-drones/racer.urdf"),
    builtin!("tumbling_body", "models/tumbling_body.urdf"),
];

const QUADROTOR: BuiltinAirframe = builtin!("quadrotor", "models/quadrotor.urdf");

/// The reference airframe's name (the model notes' airframe), used when a scenario names none.
pub const REFERENCE_AIRFRAME: &str = QUADROTOR.name;

impl BuiltinAirframe {
    /// The built-in airframe called `name`: its file stem, with or without `.urdf`.
    pub fn find(name: &str) -> Option<&'static BuiltinAirframe> {
        let stem = name.strip_suffix(".urdf").unwrap_or(name);
        BUILTIN_AIRFRAMES.iter().find(|b| b.name == stem)
    }

    /// The names of the built-in airframes, sorted.
    pub fn names() -> impl Iterator<Item = &'static str> {
        BUILTIN_AIRFRAMES.iter().map(|b| b.name)
    }

    /// The names, comma-separated, for errors that list them.
    fn known() -> String {
        Self::names().collect::<Vec<_>>().join(", ")
    }

    /// The built-in a bare name stands for (`cf2x`, `crazyflie.urdf`: one path component).
    fn by_bare_name(path: &Path) -> Option<&'static BuiltinAirframe> {
        (path.components().count() == 1)
            .then(|| path.to_str().and_then(BuiltinAirframe::find))
            .flatten()
    }

    /// The built-in whose repository path `path` ends with (`../models/quadrotor.urdf`, a
    /// built-in scenario's path in a copy saved elsewhere).
    fn by_path_suffix(path: &Path) -> Option<&'static BuiltinAirframe> {
        BUILTIN_AIRFRAMES.iter().find(|b| path.ends_with(b.path))
    }

    /// Reads and checks it; errors and summaries name it `models/NAME.urdf (built in)`.
    pub fn load(&self) -> Result<Airframe, AirframeError> {
        let label = self.label();
        let mut af = Airframe::from_urdf_str(self.urdf, &label)?;
        af.source = Some(label);
        Ok(af)
    }

    fn label(&self) -> PathBuf {
        PathBuf::from(format!("{} (built in)", self.path))
    }
}

impl Airframe {
    /// A built-in airframe by name (`quadrotor`, `crazyflie`, `cf2x`, ...; see
    /// [`BUILTIN_AIRFRAMES`]). An unknown name is an error that lists the known ones.
    pub fn builtin(name: &str) -> Result<Self, AirframeError> {
        match BuiltinAirframe::find(name) {
            Some(b) => b.load(),
            None => Err(AirframeError::UnknownBuiltin {
                name: name.to_string(),
                known: BuiltinAirframe::known(),
            }),
        }
    }
}

/// Where an airframe comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AirframeSource {
    /// A URDF file.
    File(PathBuf),
    /// One of [`BUILTIN_AIRFRAMES`].
    Builtin(&'static BuiltinAirframe),
}

impl AirframeSource {
    /// The reference airframe (`models/quadrotor.urdf`, built in).
    pub fn reference() -> Self {
        AirframeSource::Builtin(&QUADROTOR)
    }

    /// What a user typed (`--airframe`): an existing file is that file; otherwise a built-in
    /// name (`cf2x`, `crazyflie.urdf`) is the built-in; otherwise the file, and loading
    /// reports that it cannot be read.
    pub fn named(airframe: &Path) -> Self {
        if airframe.is_file() {
            return AirframeSource::File(airframe.to_path_buf());
        }
        match BuiltinAirframe::by_bare_name(airframe) {
            Some(b) => AirframeSource::Builtin(b),
            None => AirframeSource::File(airframe.to_path_buf()),
        }
    }

    /// Where a scenario's `airframe` points: the file relative to the scenario file, or
    /// relative to the current folder. Failing both, a path into the project's `models/`
    /// (such as a built-in's `../models/quadrotor.urdf`, in a copy saved elsewhere) or a
    /// built-in's name is the built-in airframe; a built-in scenario always takes the
    /// built-in. When nothing matches, the path relative to the file is returned, and loading
    /// reports it.
    pub fn resolve(airframe: &Path, scenario_file: &Path, builtin: bool) -> Self {
        let embedded = || {
            BuiltinAirframe::by_path_suffix(airframe)
                .or_else(|| BuiltinAirframe::by_bare_name(airframe))
                .map(AirframeSource::Builtin)
        };
        if builtin {
            if let Some(b) = embedded() {
                return b;
            }
        }
        if airframe.is_absolute() {
            return AirframeSource::File(airframe.to_path_buf());
        }
        let beside = scenario_file
            .parent()
            .unwrap_or(Path::new("."))
            .join(airframe);
        if beside.is_file() {
            return AirframeSource::File(beside);
        }
        if airframe.is_file() {
            return AirframeSource::File(airframe.to_path_buf());
        }
        embedded().unwrap_or(AirframeSource::File(beside))
    }

    /// Reads and checks the airframe.
    pub fn load(&self) -> Result<Airframe, AirframeError> {
        match self {
            // A bare name that is neither a file nor a built-in: say both.
            AirframeSource::File(p) => Airframe::from_urdf(p).map_err(|e| match e {
                AirframeError::Io { ref error, .. }
                    if error.kind() == std::io::ErrorKind::NotFound
                        && p.components().count() == 1 =>
                {
                    AirframeError::NotFileNorBuiltin {
                        name: p.display().to_string(),
                        known: BuiltinAirframe::known(),
                    }
                }
                e => e,
            }),
            AirframeSource::Builtin(b) => b.load(),
        }
    }

    /// How errors and summaries name it.
    pub fn label(&self) -> PathBuf {
        match self {
            AirframeSource::File(p) => p.clone(),
            AirframeSource::Builtin(b) => b.label(),
        }
    }
}

impl fmt::Display for AirframeSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.label().display())
    }
}
