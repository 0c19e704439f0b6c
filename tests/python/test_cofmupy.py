"""cofmupy 1.0.0 (a co-simulation master) runs both packaged FMUs unpatched, with its default
parameters: it reads every output with fmi2GetReal / fmi3GetFloat64, so every output, risk_level
included, must be a Real.

cofmupy 1.0.0 pins fmpy==0.3.20, which cannot share a virtual environment with this suite's
fmpy==0.3.32 (tests/python/requirements.txt), so cofmupy runs in a subprocess: under this
interpreter when it imports cofmupy, else under SPINE_COFMUPY_PYTHON (tests/run-all.sh makes a
venv from tests/python/requirements-cofmupy.txt). Without either the test skips and says why.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import pytest

from conftest import fmu3_path, fmu_path

COFMUPY_VERSION = "1.0.0"
STEPS = 50
STEP = 1e-3

# Run by the interpreter that has cofmupy: the FMU alone with cofmupy's defaults (Jacobi, not
# iterative, no initialization values), stepped by cofmupy's master with a constant +10 g seat
# acceleration; the outputs as cofmupy recorded them.
RUN = r"""
import json, sys
from importlib.metadata import version
from cofmupy import Coordinator

path, steps, step = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
coordinator = Coordinator()
coordinator.start({"fmus": [{"id": "spine", "path": path}]})
for _ in range(steps):
    coordinator.master.do_step(step, input_dict={"spine": {"seat_acceleration": [98.0665]}})
results = coordinator.get_results()
outputs = {key[1]: values for key, values in results.items() if key != "time"}
rows = [{name: float(values[k]) for name, values in outputs.items()} for k in range(steps)]
print(json.dumps({"version": version("cofmupy"), "rows": rows}))
"""


def cofmupy_python() -> str:
    """An interpreter with cofmupy COFMUPY_VERSION, or a skip that says what is missing."""
    candidates = [sys.executable]
    if os.environ.get("SPINE_COFMUPY_PYTHON"):
        candidates.insert(0, os.environ["SPINE_COFMUPY_PYTHON"])
    probe = "from importlib.metadata import version; import cofmupy; print(version('cofmupy'))"
    found = []
    for python in candidates:
        run = subprocess.run([python, "-c", probe], capture_output=True, text=True)
        if run.returncode == 0:
            if run.stdout.strip() == COFMUPY_VERSION:
                return python
            found.append(f"{python} has cofmupy {run.stdout.strip()}")
    pytest.skip(
        f"cofmupy {COFMUPY_VERSION} does not import ({'; '.join(found) or 'not installed'}): "
        f"it pins fmpy==0.3.20, which conflicts with this suite's fmpy pin, so install it in "
        f"its own venv (pip install -r tests/python/requirements-cofmupy.txt) and set "
        f"SPINE_COFMUPY_PYTHON to that venv's python"
    )


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_cofmupy_runs_the_fmu_with_its_defaults(version):
    python = cofmupy_python()
    path = fmu_path() if version == "2.0" else fmu3_path()
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p packaging` first",
                    pytrace=False)
    run = subprocess.run([python, "-c", RUN, str(path), str(STEPS), str(STEP)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, f"cofmupy failed on {path.name}:\n{run.stderr[-3000:]}"
    result = json.loads(run.stdout.strip().splitlines()[-1])
    assert result["version"] == COFMUPY_VERSION
    rows = result["rows"]
    assert len(rows) == STEPS
    assert "risk_level" in rows[0], "cofmupy did not read risk_level as an output"
    for k, row in enumerate(rows):
        bad = [name for name, value in row.items() if not math.isfinite(value)]
        assert not bad, f"step {k + 1}: outputs not finite: {bad}"
    # 50 ms of +10 g compress the spine: a level is at risk, and risk_level names it.
    last = rows[-1]
    assert last["risk_max"] > 0.0
    level = last["risk_level"]
    assert level == int(level) and 0 <= level <= 24, f"risk_level {level} is not a level's index"
    assert last["L5_S1.compression"] > 0.0
