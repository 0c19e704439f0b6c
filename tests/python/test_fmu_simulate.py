"""fmpy.simulate_fmu on the packaged FMU reproduces the core's result (its CLI CSV) and the
independent Python model, at several output intervals, with and without input derivatives."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import spine_reference as ref
from conftest import assert_outputs_close, ramp_signal

INTERVALS = [1e-3, 5e-3, 1e-2]


def simulate(unzipdir, interval, derivatives, **kwargs):
    return simulate_fmu(unzipdir, fmi_type="CoSimulation", start_time=0.0, stop_time=0.5,
                        output_interval=interval, input=ramp_signal(),
                        set_input_derivatives=derivatives, **kwargs)


@pytest.fixture(scope="module")
def results(unzipdir):
    """Every (interval, derivatives) run once for the module."""
    return {(h, d): simulate(unzipdir, h, d) for h in INTERVALS for d in (True, False)}


def test_every_output_is_recorded(results):
    result = results[(1e-3, True)]
    missing = [name for name in ref.OUTPUTS if name not in result.dtype.names]
    assert not missing
    assert len(result) == 501
    assert result["time"][-1] == pytest.approx(0.5)


@pytest.mark.parametrize("interval", INTERVALS)
@pytest.mark.parametrize("derivatives", [True, False], ids=["first-order-hold", "held-input"])
def test_matches_the_python_model(results, interval, derivatives):
    """Exact to rounding: with derivatives the FMU follows the ramp exactly (first-order hold),
    without them it holds the input at the value set at the start of each step."""
    result = results[(interval, derivatives)]
    steps, seen = ref.ramp_steps(interval, hold=not derivatives)
    t, expected = ref.simulate_steps(ref.SpineModel(), steps, seen)
    np.testing.assert_allclose(result["time"], t, atol=1e-12)
    assert_outputs_close(result, expected, ref.OUTPUTS, rtol=1e-8,
                         label=f"h={interval}, derivatives={derivatives}: ")


@pytest.mark.parametrize("interval", INTERVALS)
def test_with_input_derivatives_matches_the_core_csv(results, core_csv, interval):
    result = results[(interval, True)]
    stride = round(interval / (core_csv["time"][1] - core_csv["time"][0]))
    core = {name: values[::stride] for name, values in core_csv.items()}
    np.testing.assert_allclose(result["time"], core["time"], atol=1e-9)
    # DRI_max included: it is the continuous-time maximum, whatever the step.
    assert_outputs_close(result, core, ref.OUTPUTS, rtol=1e-8, label=f"h={interval}: ")


def test_held_input_converges_to_the_core_csv_at_first_order(results, core_csv):
    """Without derivatives the input is a staircase; its error against the exact ramp shrinks
    in proportion to the step."""
    errors = []
    for interval in INTERVALS:
        result = results[(interval, False)]
        stride = round(interval / (core_csv["time"][1] - core_csv["time"][0]))
        want = core_csv["L5_S1.compression"][::stride]
        errors.append(np.max(np.abs(result["L5_S1.compression"] - want)) / np.max(np.abs(want)))
    assert errors[0] < 0.02, errors
    ratio_5 = errors[1] / errors[0]
    ratio_10 = errors[2] / errors[0]
    assert 3.5 < ratio_5 < 6.5, errors
    assert 7 < ratio_10 < 13, errors


def test_paper_scenario_figures(results):
    """The figures the documentation quotes: DRI about 19, L5-S1 the most compressed disc."""
    result = results[(1e-3, True)]
    assert 18.5 < result["DRI_max"][-1] < 19.5
    peaks = {d: np.max(result[f"{d}.compression"]) for d in ref.DISCS}
    assert max(peaks, key=peaks.get) == "L5_S1"
    assert min(peaks, key=peaks.get) == "C7_T1"
    vertebrae = {b: np.max(result[f"{b}.force"]) for b in ref.BODIES[1:-1]}
    assert max(vertebrae, key=vertebrae.get) == "T1"
