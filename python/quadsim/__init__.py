"""quadsim: quadrotor flight dynamics in Rust, from Python.

One URDF airframe, four cross-validated models ('rapier', 'full', 'nonlinear', 'linear'),
the built-in scenarios, batched stepping, and Gymnasium environments (``quadsim/Hover-v0``,
registered on import).

States are 12 numbers: x y z (m, earth frame, z up), phi theta psi (rad, Z-Y-X Euler angles),
u v w (m/s, body axes), p q r (rad/s, body axes). Throttles are 4 numbers in [0, 1], rotor 1
rear right, counter-clockwise seen from above.
"""

from __future__ import annotations

import typing as _typing

import numpy as _np

from ._quadsim import (  # noqa: F401  (re-exported)
    Airframe,
    AirframeInvalid,
    BatchModel,
    CascadedPid,
    FlightLog,
    MinSnap,
    Model,
    QuadsimError,
    Se3Controller,
    ScenarioInvalid,
    StepError,
    linearize,
)
from ._quadsim import design_lqr as _design_lqr
from ._quadsim import predict_log as _predict_log
from ._quadsim import fit_logs as _fit_logs
from ._quadsim import run_scenario as _run_scenario

__all__ = [
    "Airframe",
    "AirframeInvalid",
    "BatchModel",
    "CascadedPid",
    "FlightLog",
    "MinSnap",
    "Model",
    "QuadsimError",
    "Se3Controller",
    "ScenarioInvalid",
    "StepError",
    "ScenarioResult",
    "design_lqr",
    "fit",
    "linearize",
    "predict",
    "run_scenario",
]


class ScenarioResult(dict):
    """A run: ``{model name: {column: numpy array}}``, the CSV's columns (``t``, ``x``, ...,
    ``delta4`` and the optional ones), with ``to_pandas()`` and ``to_polars()``. A world of
    vehicles (a scenario with ``[[vehicle]]`` tables) is ``{model: {vehicle: {column:
    array}}}``, and its tables have a ``vehicle`` column after ``model``, as its CSV."""

    def _tracks(self):
        """``(model, vehicle or None, columns)`` per track."""
        for model, cols in self.items():
            if cols and all(isinstance(v, dict) for v in cols.values()):
                for vehicle, vc in cols.items():
                    yield model, vehicle, vc
            else:
                yield model, None, cols

    def to_pandas(self):
        """One tidy pandas DataFrame, as the CSV: a ``model`` column (and a world's
        ``vehicle``), then the others."""
        import pandas as pd  # optional dependency

        frames = []
        for model, vehicle, cols in self._tracks():
            df = pd.DataFrame(cols)
            if vehicle is not None:
                df.insert(0, "vehicle", vehicle)
            df.insert(0, "model", model)
            frames.append(df)
        return pd.concat(frames, ignore_index=True)

    def to_polars(self):
        """One tidy polars DataFrame, as the CSV."""
        import polars as pl  # optional dependency

        frames = []
        for model, vehicle, cols in self._tracks():
            df = pl.DataFrame(cols)
            lead = [pl.lit(model).alias("model")]
            if vehicle is not None:
                lead.append(pl.lit(vehicle).alias("vehicle"))
            frames.append(df.select([*lead, *df.columns]))
        return pl.concat(frames)


def run_scenario(
    name_or_path: str,
    models: "_typing.Optional[_typing.Sequence[str]]" = None,
    **overrides: "_typing.Any",
) -> ScenarioResult:
    """Runs a built-in scenario (by name) or a scenario file (by path).

    ``overrides``: ``dt_s``, ``duration_s``, ``sample_s`` (seconds) and ``airframe`` (a URDF
    path), as the command line's ``--dt``, ``--duration``, ``--sample`` and ``--airframe``.
    Returns ``{model: {column: array}}`` with the CSV's column names; for a world of
    vehicles, ``{model: {vehicle: {column: array}}}``.
    """
    known = {"dt_s", "duration_s", "sample_s", "airframe"}
    unknown = set(overrides) - known
    if unknown:
        raise TypeError(f"unknown override(s) {sorted(unknown)}; known: {sorted(known)}")
    out = _run_scenario(
        str(name_or_path), list(models) if models is not None else None, **overrides
    )
    return ScenarioResult(out)


class PredictResult(dict):
    """``flightlog predict``'s result for one log: ``rows`` (dicts of model, horizon_s,
    state, rmse in SI units), ``starts``, ``compared``, ``filled``, ``commands``,
    ``clamped_share``, ``thrust_ratio`` (the logged commands' thrust against what the vehicle
    felt, mass × az or its weight; None without commands) and ``thrust_warning`` (None, or
    why the airframe does not describe the vehicle)."""

    def rmse(self, model: str, horizon_s: float, state: str) -> float:
        """One RMSE (SI units: m, m/s, rad, rad/s)."""
        for r in self["rows"]:
            if r["model"] == model and r["horizon_s"] == horizon_s and r["state"] == state:
                return r["rmse"]
        raise KeyError((model, horizon_s, state))

    def to_pandas(self):
        """The rows as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self["rows"])


def predict(
    log: "_typing.Union[FlightLog, str, _typing.Any]",
    airframe: "_typing.Union[Airframe, str]",
    models: "_typing.Optional[_typing.Sequence[str]]" = None,
    horizons_s: "_typing.Optional[_typing.Sequence[float]]" = None,
    every_s: float = 0.1,
    dt_s: float = 0.001,
    min_height_m: float = 0.1,
    command_delay_s: float = 0.0,
) -> PredictResult:
    """Replays a flight log through the models, as ``flightlog predict`` does: from start
    points every ``every_s`` in the air, each model starts from the measured state and flies
    the logged commands open loop; the RMSE per model, horizon and state, and ``hold`` (the
    start state held) as the baseline. ``log`` is a FlightLog or a path (.csv, .parquet);
    ``airframe`` an Airframe, a built-in name or a URDF path; ``command_delay_s`` the time
    from a logged command to its effect (a fit's ``command_delay_s``)."""
    import os

    if not isinstance(log, FlightLog):
        log = FlightLog.read(os.fspath(log))
    if not isinstance(airframe, Airframe):
        name = os.fspath(airframe)
        airframe = Airframe.from_urdf(name) if os.path.isfile(name) else Airframe.builtin(name)
    return PredictResult(
        _predict_log(
            log,
            airframe,
            models=None if models is None else list(models),
            horizons_s=None if horizons_s is None else [float(h) for h in horizons_s],
            every_s=float(every_s),
            dt_s=float(dt_s),
            min_height_m=float(min_height_m),
            command_delay_s=float(command_delay_s),
        )
    )


class FitResult(dict):
    """``flightlog fit``'s result: ``estimates`` (dicts of name, unit, nominal, value,
    std_error, lower, upper, at_bound), ``correlations``, ``airframe`` (the fitted
    ``Airframe``), ``urdf`` (its text, as fitted.urdf), ``starts``, ``residuals``,
    ``evaluations``, ``termination``, ``notes``, ``distrust`` and ``trustworthy``,
    ``command_delay_s`` (the fitted delay, 0 when not fitted; pass it to ``predict``), and
    ``explained`` (dicts of airframe, axis, horizon_s, correlation, effective_gain, starts:
    what the logged commands explain of the rotation)."""

    def estimate(self, name: str) -> dict:
        """One estimate by name (``thrust_scale``, ``inertia_xx_scale``,
        ``motor_time_constant_s``, ...)."""
        for e in self["estimates"]:
            if e["name"] == name:
                return e
        raise KeyError(name)

    @property
    def airframe(self) -> "Airframe":
        """The fitted airframe."""
        return self["airframe"]

    def write_urdf(self, path: str) -> None:
        """Writes the fitted airframe as URDF (any command's ``--airframe``)."""
        import os

        with open(os.fspath(path), "w", encoding="utf-8") as f:
            f.write(self["urdf"])

    def to_pandas(self):
        """The estimates as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame(self["estimates"])


def _airframe_of(airframe: "_typing.Union[Airframe, str]") -> "Airframe":
    import os

    if isinstance(airframe, Airframe):
        return airframe
    name = os.fspath(airframe)
    return Airframe.from_urdf(name) if os.path.isfile(name) else Airframe.builtin(name)


def fit(
    logs: "_typing.Sequence[_typing.Union[FlightLog, str, _typing.Any]]",
    airframe: "_typing.Union[Airframe, str]",
    parameters: "_typing.Optional[_typing.Sequence[str]]" = None,
    model: str = "full",
    horizons_s: "_typing.Optional[_typing.Sequence[float]]" = None,
    every_s: float = 0.2,
    dt_s: float = 0.001,
    min_height_m: float = 0.1,
    max_evaluations: int = 400,
) -> FitResult:
    """Fits ``airframe`` to ``logs`` as ``flightlog fit`` does: the chosen ``parameters``
    (``thrust``, ``rotor_thrust``, ``torque``, ``inertia``, ``motor_lag``, ``rotor_drag``,
    ``body_drag``, ``inflow``, ``flapping``, ``centre_of_mass``, ``effectiveness``,
    ``delay``; by default thrust, torque, flapping, centre_of_mass and effectiveness, without
    flapping for an airframe without rotor speeds) by Levenberg-Marquardt on the multi-step prediction error of ``model``
    over ``horizons_s`` (default 0.02 to 0.1 s every 0.02), with standard errors clustered by
    start point. ``logs``: FlightLogs or paths (.csv, .parquet)."""
    import os

    if isinstance(logs, (FlightLog, str, os.PathLike)):
        logs = [logs]
    logs = [l if isinstance(l, FlightLog) else FlightLog.read(os.fspath(l)) for l in logs]
    return FitResult(
        _fit_logs(
            logs,
            _airframe_of(airframe),
            parameters=None if parameters is None else [str(p) for p in parameters],
            model=str(model),
            horizons_s=None if horizons_s is None else [float(h) for h in horizons_s],
            every_s=float(every_s),
            dt_s=float(dt_s),
            min_height_m=float(min_height_m),
            max_evaluations=int(max_evaluations),
        )
    )


def design_lqr(airframe, period_s: float = 0.004, **options: "_typing.Any") -> dict:
    """The LQR of ``scenario design lqr`` for ``airframe`` (an ``Airframe``, a URDF path or a
    built-in name such as ``"crazyflie"``), and the loop it closes on the airframe's full
    linear plant.

    ``options``: ``model`` (16: body states and rotor speeds, the default when every rotor
    lags; 12: body states only), ``integral`` (axes among ``"x" "y" "z" "yaw"``),
    ``integral_weights`` (``{axis: Q entry}``, default 100), ``computation_delay`` (bool),
    ``q`` (``{state name: Q entry}``), ``r`` (the diagonal of R), ``rotor_speeds``
    (``"observer"``, the default, or ``"telemetry"``: where the controller gets the speeds).

    Returns the design in the shape of the command's ``lqr_design.json`` (one type,
    ``DesignReport``, serialises both): ``airframe``, ``period_s``, ``design_model_states``,
    ``computation_delay``, ``rotor_speeds``, ``state_order``, ``input_order``, ``controller``,
    ``delta0``, ``omega0_radps``, the matrices ``Q R A B A_d B_d P K`` (numpy arrays),
    ``dare_residual``, ``eigenvalues_discrete`` and ``eigenvalues_continuous_per_s`` (complex
    numpy arrays, the design model's closed loop), ``loop`` (the loop that will fly:
    ``plant_states``, ``controller_states``, its eigenvalues likewise, ``spectral_radius``,
    ``stable``, ``margins``: one dict per rotor with ``rotor``, the gain margins up and down
    as factors and dB, ``phase_margin_deg``, ``crossover_radps``, ``delay_margin_s``,
    ``disk_margin_alpha``, ``disk_gain_range``, ``disk_phase_deg``, or None when the loop is
    unstable) and ``warnings``. An infinite margin is None, as it is null in the JSON.
    """
    from .gym import _airframe

    known = {"model", "integral", "integral_weights", "computation_delay", "q", "r", "rotor_speeds"}
    unknown = set(options) - known
    if unknown:
        raise TypeError(f"unknown option(s) {sorted(unknown)}; known: {sorted(known)}")
    if "integral" in options:
        options["integral"] = list(options["integral"])
    d = _design_lqr(_airframe(airframe), float(period_s), **options)
    for key in ("Q", "R", "A", "B", "A_d", "B_d", "P", "K", "delta0"):
        d[key] = _np.asarray(d[key], dtype=float)
    for part in (d, d["loop"]):
        for key in ("eigenvalues_discrete", "eigenvalues_continuous_per_s"):
            pairs = _np.asarray(part[key], dtype=float).reshape(-1, 2)
            part[key] = pairs[:, 0] + 1j * pairs[:, 1]
    return d


from . import gym  # noqa: E402  (registers the environments)

gym.register_envs()
__all__.append("gym")


def __dir__():
    """quadsim's own names only (PEP 562): what ``__all__`` lists, not the helpers it imports."""
    return sorted(__all__)
