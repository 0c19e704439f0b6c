"""The spine-ejection model from Python: one simulation, or a design study of many.

- :func:`simulate` drives the model with a sampled seat acceleration and returns every FMU
  output at the sample times.
- :func:`frequency_response` gives the seated apparent mass and the seat-to-head
  transmissibility in vertical vibration (the CLI's ``spine-ejection frequency-response``) as
  a pandas DataFrame.
- :func:`sweep` runs a design study (the CLI's ``spine-ejection sweep`` spec, as a dict or a
  TOML file) and returns the CLI's results table as a pandas DataFrame; with a
  ``dask.distributed`` client the runs are split into partitions executed on the cluster's
  workers, and the table is the same, bit for bit.

The runs themselves are the Rust core's (``spine_ejection._native``), on all cores.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Union

import numpy as np

from . import _native

__all__ = ["simulate", "frequency_response", "sweep", "run_partition", "PARAMETERS"]

Spec = Union[Mapping[str, Any], str, "os.PathLike[str]"]


_INT64 = (-(2**63), 2**63 - 1)


def _plain(value: Any, name: str, where: str = "") -> Any:
    """A JSON-ready copy of a spec value (numpy scalars and arrays become Python ones).

    ``name`` is the parameter or factor the value belongs to, ``where`` its place inside that
    value (``[0]``, ``.uniform[1]``). JSON, and the TOML the core reads, have no NaN or
    infinity and no integer beyond 64 bits, so those are refused here, naming the key and the
    value, rather than by the core's parser in terms of the JSON text.
    """
    def refuse(why: str) -> ValueError:
        at = f" (at {where.lstrip('.')})" if where else ""
        return ValueError(f"`{name}`: {value!r}{at} {why}")

    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            k = str(k)
            if not name:
                out[k] = _plain(v, k)
            elif name == "factors" and not where:
                out[k] = _plain(v, k, "")
            else:
                out[k] = _plain(v, name, f"{where}.{k}")
        return out
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return _plain(value.item(), name, where)
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v, name, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, np.generic):
        return _plain(value.item(), name, where)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if value is None or not isinstance(value, (bool, int, float, str)):
        raise TypeError(f"`{name}`: {value!r} is not a number, boolean, string, list or table")
    if isinstance(value, float) and not math.isfinite(value):
        raise refuse("is not a finite number")
    if isinstance(value, int) and not isinstance(value, bool) and not (
            _INT64[0] <= value <= _INT64[1]):
        raise refuse("does not fit a 64-bit integer")
    return value


def simulate(times: Any, seat_acceleration: Any, **parameters: Any) -> dict[str, np.ndarray]:
    """Simulates one ejection driven by a sampled seat acceleration.

    Args:
        times: sample times (s), increasing, at most 4,464,285 of them (the CLI's cap, 4 GB
            of outputs); the occupant is at rest at ``times[0]``. Two samples at one time are a jump of the
            input there, with an output row for each side.
        seat_acceleration: seat acceleration (m/s², positive up) at ``times``, linear between
            samples. A pulse that jumps (the paper's ramp drops to 0 at its critical time) is
            followed exactly only with both values at the jump's time, as the CLI's ``eject``
            does: ``t = [..., tc, tc, ...]``, ``a = [..., k0*tc, 0.0, ...]``. Sampled on a plain
            grid, the jump is spread over one interval, a different input (DRI_max 19.01
            against 18.98 for the ramp of 2 m in 0.25 s at 1 ms).
        **parameters: FMU parameters by name (the list below), for example
            ``**{"L5_S1.k": 1.2e6}``, ``cushion=True``, ``solver="newmark"``; occupant scaling
            with ``**{"occupant.mass": 90}`` or ``**{"occupant.percentile": 5}``; ``subject``
            (a subject file) with ``subject_mass``. Any cushion setting (``cushion.k``,
            ``cushion.separation``, ``cushion.k_bottom``, ...) turns the cushion on, and
            ``cushion.bottom_out``/``cushion.k_bottom`` the bottoming too; with
            ``cushion=False`` (or ``cushion.bottoming=False``) it is refused.

{parameters}

    Returns:
        ``time`` and every FMU output (``Head_C1.compression`` ... ``L5_S1.force``,
        ``Head.force`` ... ``Pelvis.force``, ``seat_force``, ``head_acceleration``, ``DRI``,
        ``DRI_max``, ``cushion.compression`` with a cushion, ``cushion.force``, ``<disc>.risk``,
        ``risk_max``, ``risk_level``, ``DRI_injury_probability``), each an array at ``times``.

    Raises:
        ValueError: an unknown, non-finite or out-of-range parameter, or a bad input, named
            with its value in the message.
        MemoryError: the results of that many samples do not fit in memory.
        KeyboardInterrupt: Ctrl-C while the run is under way (the package stays usable).
    """
    t = np.ascontiguousarray(times, dtype=np.float64)
    a = np.ascontiguousarray(seat_acceleration, dtype=np.float64)
    if t.ndim != 1 or a.ndim != 1:
        raise ValueError("`times` and `seat_acceleration` must be one-dimensional")
    text = json.dumps(_plain(parameters, ""))
    return dict(_native.simulate(t, a, text, os.getcwd()))


def frequency_response(
    frequencies: Any = None,
    *,
    start: float = 0.5,
    stop: float = 30.0,
    step: float = 0.5,
    points: int | None = None,
    **parameters: Any,
):
    """The frequency response of the linear model in vertical vibration, exactly (the CLI's
    ``spine-ejection frequency-response``).

    Args:
        frequencies: the frequencies (Hz, finite, not negative); by default every ``step``
            from ``start`` to ``stop``, or ``points`` of them equally spaced on a logarithmic
            scale (``start`` above 0).
        **parameters: FMU parameters by name, as for :func:`simulate` (``cushion=True``,
            ``**{"occupant.mass": 90}``, ...). Gravity does not enter; the cushion's
            separation and bottoming, not being linear, are refused.

    Returns:
        A pandas DataFrame, one row per frequency, with the columns of the CLI's ``--csv``:
        ``frequency_hz``, ``apparent_mass_kg`` (seat force over seat acceleration),
        ``apparent_mass_phase_deg``, ``normalised_apparent_mass`` (over its static limit, the
        occupant's modelled mass), ``transmissibility`` (absolute head over seat
        acceleration) and ``transmissibility_phase_deg``.

    Raises:
        ValueError: a bad frequency or grid, or a parameter as for :func:`simulate`.
    """
    import pandas as pd

    grid = None
    if frequencies is not None:
        grid = np.ascontiguousarray(frequencies, dtype=np.float64)
        if grid.ndim != 1:
            raise ValueError("`frequencies` must be one-dimensional")
    text = json.dumps(_plain(parameters, ""))
    columns = _native.frequency_response(
        grid, float(start), float(stop), float(step), points, text, os.getcwd()
    )
    return pd.DataFrame(dict(columns))


def _parameter_list() -> str:
    """The docstring's list of the model's parameters, from the native parameter table."""
    lines = []
    families = {"m": "<body>.m", "k": "<disc>.k"}
    seen = set()
    for name, unit, kind, start, low, high, description in _native.parameters():
        family = name.rsplit(".", 1)[-1] if name.count(".") == 1 else None
        if family in families and name.split(".")[0][:1].isupper():
            if family in seen:
                continue
            seen.add(family)
            name, description = families[family], "one per level, e.g. " + description
        if name == "solver":
            kind = '``"exact"`` or ``"newmark"``'
        unit = f" ({unit})" if unit else ""
        bounds = f", {low:g} to {high:g}" if low is not None and high is not None else ""
        lines.append(f"            - ``{name}``{unit}, {kind}{bounds}: {description}")
    return "\n".join(lines)


#: The names of the model's parameters, in the FMU's order (from the native parameter table).
PARAMETERS: tuple[str, ...] = tuple(row[0] for row in _native.parameters())

if simulate.__doc__:
    simulate.__doc__ = simulate.__doc__.replace("{parameters}", _parameter_list())


def _study_source(spec: Spec) -> tuple[str, bool, str]:
    """(text, is_toml, base directory) of a spec given as a mapping or a file path."""
    if isinstance(spec, Mapping):
        return json.dumps(_plain(spec, "")), False, os.getcwd()
    if isinstance(spec, (str, os.PathLike)):
        path = Path(spec)
        try:
            text = path.read_text()
        except OSError as e:
            raise ValueError(f"cannot read study spec {path}: {e}") from None
        return text, path.suffix != ".json", str(path.resolve().parent)
    raise TypeError(f"`spec`: a dict shaped like the TOML spec, or its path; got {type(spec).__name__}")


def run_partition(text: str, is_toml: bool, base: str, start: int, stop: int) -> dict[str, np.ndarray]:
    """Runs ``start..stop`` of a study (the unit of work a Dask worker executes)."""
    return dict(_native.NativeStudy(text, is_toml, base).run_range(start, stop))


def sweep(spec: Spec, client: Any = None, partitions: int | None = None):
    """Runs a design study and returns its results table.

    Args:
        spec: a dict shaped like the TOML spec of ``spine-ejection sweep`` (``runs``,
            ``samples``, ``seed``, ``stop_time``, ``step``, ``solver``, ``subject``,
            ``subject_mass``, ``factors``), or the path of a TOML (or JSON) spec file. Relative
            file paths in a dict are taken from the current directory, in a file from its
            directory.
        client: a ``dask.distributed.Client``; the runs are then split into ``partitions``
            index ranges executed in Rust on the cluster's workers (which need this package
            installed and any pulse or subject files at the same paths).
        partitions: number of partitions for Dask [default: 4 per worker].

    Returns:
        A pandas DataFrame with the CLI's columns (``run``, the factors, ``<output>.max`` and
        ``<output>.min`` for every FMU output, the injury measures), one row per run in run
        order; the same values, bit for bit, however the runs were split.

    Raises:
        ValueError: a bad spec; the message names the key at fault and its value.
        KeyboardInterrupt: Ctrl-C while the runs are under way (the package stays usable).
    """
    import pandas as pd

    text, is_toml, base = _study_source(spec)
    study = _native.NativeStudy(text, is_toml, base)
    total = study.run_count
    if client is None:
        columns = dict(study.run_range(0, total))
    else:
        if partitions is None:
            partitions = 4 * max(1, len(client.scheduler_info().get("workers", {})))
        partitions = max(1, min(int(partitions), total))
        bounds = [total * i // partitions for i in range(partitions + 1)]
        futures = client.map(
            run_partition,
            [text] * partitions,
            [is_toml] * partitions,
            [base] * partitions,
            bounds[:-1],
            bounds[1:],
            pure=False,
        )
        parts = client.gather(futures)
        columns = {
            name: np.concatenate([part[name] for part in parts]) for name, _ in study.columns
        }
    return pd.DataFrame({name: columns[name] for name, _ in study.columns})
