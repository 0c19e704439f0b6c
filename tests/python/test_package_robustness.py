"""The Python package `spine_ejection` under hostile or careless use: sample counts beyond the
memory, values JSON cannot carry, Ctrl-C during long work, the ramp's jump, and a build that
leaves the tracked files alone."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import spine_ejection

REPO = Path(__file__).resolve().parents[2]


def run_python(code: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=timeout)


# --- sample counts beyond what fits ----------------------------------------------------------

def test_too_many_samples_raise_and_the_interpreter_survives():
    """Under a 3 GB address-space limit, 4·10⁶ samples (about 3.6 GB of results) raise
    MemoryError, and 3·10⁷ (beyond the cap of 4 GB of outputs) ValueError; both used to abort
    the interpreter."""
    result = run_python("""
        import resource, numpy as np, spine_ejection as se
        def vm_bytes():
            for line in open('/proc/self/status'):
                if line.startswith('VmSize:'):
                    return int(line.split()[1]) * 1024
        limit = vm_bytes() + 3 * 2**30
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        n = 4 * 10**6
        t = np.arange(n) * 1e-5
        try:
            se.simulate(t, np.zeros(n))
            print("no error for 4e6")
        except MemoryError as e:
            print('MemoryError:', e)
        del t
        n = 3 * 10**7
        try:
            se.simulate(np.arange(n) * 1e-5, np.zeros(n))
            print('no error for 3e7')
        except ValueError as e:
            print('ValueError:', e)
        r = se.simulate([0.0, 1e-3, 2e-3], [0.0, 10.0, 0.0])
        print('afterwards', r['DRI_max'].shape)
    """)
    assert result.returncode == 0, (result.returncode, result.stderr[-2000:])
    lines = result.stdout.splitlines()
    assert lines[0].startswith("MemoryError: simulate: not enough memory"), lines
    assert "4000000 samples" in lines[0], lines
    assert lines[1].startswith("ValueError: `times`: 30000000 samples"), lines
    assert lines[2] == "afterwards (3,)", lines


# --- values JSON cannot carry, and the other refusals ------------------------------------------

@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, np.float64("nan")])
def test_non_finite_parameter_is_named_with_its_value(value):
    with pytest.raises(ValueError) as e:
        spine_ejection.simulate([0.0, 1e-3], [0.0, 1.0], alpha=value)
    message = str(e.value)
    assert message.startswith(f"`alpha`: {float(value)!r}"), message
    assert "finite" in message and "line 1 column" not in message, message


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_sweep_factor_is_named_with_its_value(value):
    cases = [
        ({"runs": "grid", "factors": {"alpha": [value]}}, "`alpha`", "[0]"),
        ({"runs": "grid", "factors": {"L5_S1.k": [1e6, value]}}, "`L5_S1.k`", "[1]"),
        ({"runs": "monte-carlo", "samples": 4,
          "factors": {"beta": {"uniform": [0.0, value]}}}, "`beta`", "uniform[1]"),
        ({"runs": "grid", "stop_time": value, "factors": {"alpha": [1.0]}}, "`stop_time`", ""),
    ]
    for spec, key, where in cases:
        with pytest.raises(ValueError) as e:
            spine_ejection.sweep(spec)
        message = str(e.value)
        assert message.startswith(f"{key}: {value!r}"), message
        assert where in message and "line 1 column" not in message, message


def test_integer_beyond_64_bits_is_named():
    with pytest.raises(ValueError, match=r"^`seed`: 1180591620717411303424 does not fit"):
        spine_ejection.sweep({"runs": "monte-carlo", "samples": 2, "seed": 2**70,
                              "factors": {"alpha": {"uniform": [1.0, 2.0]}}})


@pytest.mark.parametrize("parameters, key, value", [
    ({"alpha": -1.0}, "`alpha`", "-1"),
    ({"L5_S1.k": -5.0}, "`L5_S1.k`", "-5"),
    ({"alpha": "fast"}, "`alpha`", "fast"),
    ({"solver": "rk4"}, "`solver`", "rk4"),
    ({"cushion": 3}, "`cushion`", "3"),
])
def test_other_refusals_name_key_and_value(parameters, key, value):
    with pytest.raises(ValueError) as e:
        spine_ejection.simulate([0.0, 1e-3], [0.0, 1.0], **parameters)
    assert key in str(e.value) and value in str(e.value), str(e.value)


# --- which settings turn the cushion on --------------------------------------------------------

@pytest.mark.parametrize("parameters, setting, switch", [
    ({"cushion": False, "cushion.bottoming": True}, "`cushion.bottoming`", "`cushion = false`"),
    ({"cushion": False, "cushion.separation": True}, "`cushion.separation`", "`cushion = false`"),
    ({"cushion": False, "cushion.k": 2e5}, "`cushion.k`", "`cushion = false`"),
    ({"cushion.bottoming": False, "cushion.k_bottom": 1e8}, "`cushion.k_bottom`",
     "`cushion.bottoming = false`"),
])
def test_a_cushion_setting_with_its_switch_off_is_refused_naming_both(parameters, setting, switch):
    with pytest.raises(ValueError) as e:
        spine_ejection.simulate([0.0, 1e-3], [0.0, 1.0], **parameters)
    assert setting in str(e.value) and switch in str(e.value), str(e.value)


def test_a_bottoming_setting_alone_implies_the_bottoming_and_the_cushion():
    t = np.arange(0, 0.3, 1e-4)
    a = np.where(t < 0.25, 6 * 2.0 / 0.25**3 * t, 0.0)
    soft = spine_ejection.simulate(t, a, **{"cushion.k_bottom": 1e6})
    stiff = spine_ejection.simulate(t, a, **{"cushion.k_bottom": 1e8})
    explicit = spine_ejection.simulate(t, a, cushion=True, **{"cushion.bottoming": True,
                                                               "cushion.k_bottom": 1e8})
    assert "cushion.compression" in stiff
    assert np.array_equal(stiff["cushion.compression"], explicit["cushion.compression"])
    assert soft["cushion.compression"].max() > stiff["cushion.compression"].max()


# --- Ctrl-C ----------------------------------------------------------------------------------

LONG_SWEEP = """
    import sys, time, spine_ejection as se
    long = {"runs": "monte-carlo", "samples": 10**6, "seed": 1, "stop_time": 0.5,
            "factors": {"alpha": {"uniform": [1.0, 2.0]}, "L5_S1.k": {"uniform": [1e6, 2e6]}}}
    short = {"runs": "grid", "stop_time": 0.1, "factors": {"alpha": [1.0, 2.0]}}
    print("started", flush=True)
    try:
        WORK
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic(), flush=True)
    print("afterwards", len(se.sweep(short)), flush=True)
"""

LONG_WORK = {
    "sweep": "se.sweep(long)",
    # 2·10⁶ samples: about 4 s of work on the 2-core machine, the run and its columns.
    "simulate": "import numpy as np; n = 2 * 10**6; se.simulate(np.arange(n) * 1e-4, "
                "np.full(n, 50.0))",
}


@pytest.mark.parametrize("work", sorted(LONG_WORK))
@pytest.mark.parametrize("delay", [1.0, 2.5])
def test_ctrl_c_interrupts_and_leaves_the_package_working(work, delay):
    code = textwrap.dedent(LONG_SWEEP).replace("WORK", LONG_WORK[work])
    process = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    try:
        assert process.stdout.readline().strip() == "started"
        time.sleep(delay)
        sent = time.monotonic()
        process.send_signal(signal.SIGINT)
        stdout, stderr = process.communicate(timeout=30)
    finally:
        process.kill()
    lines = stdout.splitlines()
    assert lines and lines[0].startswith("interrupted"), (stdout, stderr[-2000:])
    assert float(lines[0].split()[1]) - sent < 2.0, "KeyboardInterrupt took over 2 s"
    assert lines[1] == "afterwards 2", (stdout, stderr[-2000:])
    assert process.returncode == 0


# --- the paper's ramp, from the CLI and from Python -----------------------------------------

def test_the_ramp_with_its_jump_equals_the_cli_run(tmp_path):
    """The paper's ramp (2 m in 0.25 s) through `eject` and through `simulate` with two samples
    at the end of the ramp (its jump to 0): the same input, so the same outputs to rounding."""
    from test_study import cli
    csv = tmp_path / "run.csv"
    subprocess.run([cli(), "eject", "--tail-height", "2", "--critical-time", "0.25",
                    "--gravity", "0", "--stop-time", "0.5", "--step", "1e-3", "--csv", csv],
                   check=True, capture_output=True)
    expected = pd.read_csv(csv)
    k0, tc = 6 * 2.0 / 0.25**3, 0.25
    times = np.arange(501) * 1e-3
    jump = int(np.flatnonzero(times == tc)[0])
    t = np.insert(times, jump + 1, tc)
    a = np.where(t <= tc, k0 * t, 0.0)
    a[jump + 1] = 0.0
    result = spine_ejection.simulate(t, a, gravity=0.0)
    assert result["time"][jump] == result["time"][jump + 1] == tc
    for name in result:
        got = np.delete(result[name], jump + 1)
        want = expected[name].to_numpy()
        scale = np.abs(want).max() or 1.0
        assert np.abs(got - want).max() <= 1e-9 * scale, name
    assert abs(result["DRI_max"][-1] - expected["DRI_max"].iloc[-1]) < 1e-9
    # Without the jump's second sample the ramp's end is spread over 1 ms: a different input.
    spread = spine_ejection.simulate(times, np.where(times <= tc, k0 * times, 0.0), gravity=0.0)
    assert abs(spread["DRI_max"][-1] - expected["DRI_max"].iloc[-1]) > 1e-3


def test_decreasing_times_are_refused():
    with pytest.raises(ValueError, match=r"`times`: must not decrease, sample 2 is 0\.0 after"):
        spine_ejection.simulate([0.0, 1e-3, 0.0], [0.0, 1.0, 0.0])


# --- the build leaves the tracked files alone ------------------------------------------------

def test_python_cargo_lock_is_current():
    """`pip install .` builds python/Cargo.toml; with a stale lock cargo rewrites the tracked
    python/Cargo.lock. `--locked` refuses instead of rewriting."""
    result = subprocess.run(["cargo", "metadata", "--locked", "--offline", "--format-version",
                             "1", "--manifest-path", str(REPO / "python" / "Cargo.toml")],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
