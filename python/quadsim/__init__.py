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

from ._quadsim import (  # noqa: F401  (re-exported)
    Airframe,
    AirframeInvalid,
    BatchModel,
    CascadedPid,
    Model,
    QuadsimError,
    ScenarioInvalid,
    StepError,
    linearize,
)
from ._quadsim import run_scenario as _run_scenario

__all__ = [
    "Airframe",
    "AirframeInvalid",
    "BatchModel",
    "CascadedPid",
    "Model",
    "QuadsimError",
    "ScenarioInvalid",
    "StepError",
    "ScenarioResult",
    "linearize",
    "run_scenario",
]


class ScenarioResult(dict):
    """A run: ``{model name: {column: numpy array}}``, the CSV's columns (``t``, ``x``, ...,
    ``delta4`` and the optional ones), with ``to_pandas()`` and ``to_polars()``."""

    def to_pandas(self):
        """One tidy pandas DataFrame, as the CSV: a ``model`` column, then the others."""
        import pandas as pd  # optional dependency

        frames = []
        for model, cols in self.items():
            df = pd.DataFrame(cols)
            df.insert(0, "model", model)
            frames.append(df)
        return pd.concat(frames, ignore_index=True)

    def to_polars(self):
        """One tidy polars DataFrame, as the CSV."""
        import polars as pl  # optional dependency

        frames = [pl.DataFrame(cols).with_columns(pl.lit(model).alias("model")) for model, cols in self.items()]
        return pl.concat(frames).select(["model", *[c for c in frames[0].columns if c != "model"]])


def run_scenario(
    name_or_path: str,
    models: "_typing.Optional[_typing.Sequence[str]]" = None,
    **overrides: "_typing.Any",
) -> ScenarioResult:
    """Runs a built-in scenario (by name) or a scenario file (by path).

    ``overrides``: ``dt_s``, ``duration_s``, ``sample_s`` (seconds) and ``airframe`` (a URDF
    path), as the command line's ``--dt``, ``--duration``, ``--sample`` and ``--airframe``.
    Returns ``{model: {column: array}}`` with the CSV's column names.
    """
    known = {"dt_s", "duration_s", "sample_s", "airframe"}
    unknown = set(overrides) - known
    if unknown:
        raise TypeError(f"unknown override(s) {sorted(unknown)}; known: {sorted(known)}")
    out = _run_scenario(
        str(name_or_path), list(models) if models is not None else None, **overrides
    )
    return ScenarioResult(out)


from . import gym  # noqa: E402  (registers the environments)

gym.register_envs()
__all__.append("gym")


def __dir__():
    """quadsim's own names only (PEP 562): what ``__all__`` lists, not the helpers it imports."""
    return sorted(__all__)
