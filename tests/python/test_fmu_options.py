"""The options beyond the paper (gravity, cushion, Newmark) through FMPy, against the Python
model."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import spine_reference as ref
from conftest import assert_outputs_close, ramp_signal


def simulate(unzipdir, start_values, interval=2e-3, signal=None):
    return simulate_fmu(unzipdir, fmi_type="CoSimulation", start_time=0.0, stop_time=0.5,
                        output_interval=interval,
                        input=ramp_signal() if signal is None else signal,
                        set_input_derivatives=True, start_values=start_values)


def test_gravity_starts_from_the_seated_static_state(unzipdir):
    quiet = np.array([(0.0, 0.0), (0.5, 0.0)],
                     dtype=[("time", np.float64), ("seat_acceleration", np.float64)])
    result = simulate(unzipdir, {"gravity": ref.G}, signal=quiet)
    mass_above = np.cumsum(ref.MASSES)
    for j, disc in enumerate(ref.DISCS):
        np.testing.assert_allclose(result[f"{disc}.force"], mass_above[j] * ref.G, rtol=1e-9)
    np.testing.assert_allclose(result["seat_force"], sum(ref.MASSES) * ref.G, rtol=1e-9)
    np.testing.assert_allclose(result["head_acceleration"], 0.0, atol=1e-9)
    np.testing.assert_allclose(result["DRI"], 0.0, atol=1e-12)


def test_gravity_with_the_ramp_matches_the_python_model(unzipdir):
    result = simulate(unzipdir, {"gravity": ref.G})
    steps, seen = ref.ramp_steps(2e-3)
    _, expected = ref.simulate_steps(ref.SpineModel(ref.Subject(gravity=ref.G)), steps, seen)
    assert_outputs_close(result, expected, ref.OUTPUTS, rtol=1e-8)


@pytest.mark.parametrize("k, c", [(180.5e3, 3.13e3), (85e3, 1e3)])
def test_cushion_matches_the_python_model(unzipdir, k, c):
    result = simulate(unzipdir, {"cushion": True, "cushion.k": k, "cushion.c": c})
    steps, seen = ref.ramp_steps(2e-3)
    _, expected = ref.simulate_steps(ref.SpineModel(ref.Subject(cushion=(k, c))), steps, seen)
    assert_outputs_close(result, expected, ref.OUTPUTS + ["cushion.compression"], rtol=1e-8)


def test_newmark_is_close_to_the_exact_solution(unzipdir):
    exact = simulate(unzipdir, {})
    newmark = simulate(unzipdir, {"solver": 2, "newmark.step": 1e-4})
    scale = np.max(np.abs(exact["L5_S1.compression"]))
    error = np.max(np.abs(newmark["L5_S1.compression"] - exact["L5_S1.compression"])) / scale
    assert 0 < error < 1e-3
