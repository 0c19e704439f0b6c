"""The independent Python model checked on its own (physics limits) and against the core's CSV.

If the Python model and the Rust core agree, the FMU tests can use either as the reference."""

import numpy as np
import pytest

import spine_reference as ref
from conftest import assert_outputs_close


def test_quasi_static_limit_each_disc_carries_the_mass_above():
    # A slow ramp (0.2 s rise, well above the first natural period of ~0.06 s): after the
    # start-up transient decays each disc force approaches (mass above) x a.
    model = ref.SpineModel()
    rate = 50.0  # m/s3
    steps = [(1e-3, rate * k * 1e-3, rate * (k + 1) * 1e-3) for k in range(600)]
    t, out = ref.simulate_steps(model, steps)
    a = rate * t[-1]
    mass_above = np.cumsum(ref.MASSES)
    for j, disc in enumerate(ref.DISCS):
        expected = mass_above[j] * a
        assert out[f"{disc}.force"][-1] == pytest.approx(expected, rel=0.02), disc
        # compression = force / k in that limit
        assert out[f"{disc}.compression"][-1] == pytest.approx(
            expected / ref.STIFFNESSES[j], rel=0.02), disc


def test_seat_force_by_momentum_equals_the_load_path():
    # Momentum balance (how the reference computes it) against the load path: lowest disc
    # force, minus the mass-proportional dampers' reactions on the seat, plus the pelvis inertia.
    model = ref.SpineModel()
    steps, seen = ref.ramp_steps(5e-3)
    z = model.static_state()
    for h, a0, a1 in steps[:80]:
        z = model.step(z, h, a0, a1)
        out = model.outputs(z, a1, np.zeros(2), 0.0)
        v = z[25:]
        load_path = out["L5_S1.force"] - ref.ALPHA * np.dot(ref.MASSES[:25], v) \
            + ref.MASSES[25] * a1
        assert out["seat_force"] == pytest.approx(load_path, rel=1e-9, abs=1e-9)


def test_gravity_preload_is_the_static_solution():
    model = ref.SpineModel(ref.Subject(gravity=ref.G))
    out = model.outputs(model.static_state(), 0.0, np.zeros(2), 0.0)
    mass_above = np.cumsum(ref.MASSES)
    for j, disc in enumerate(ref.DISCS):
        assert out[f"{disc}.force"] == pytest.approx(mass_above[j] * ref.G, rel=1e-12)
    assert out["seat_force"] == pytest.approx(sum(ref.MASSES) * ref.G, rel=1e-12)
    for body in ref.BODIES:
        assert out[f"{body}.force"] == pytest.approx(0.0, abs=1e-9)


def test_exact_step_does_not_depend_on_the_step_size():
    model = ref.SpineModel()
    coarse_t, coarse = ref.simulate_steps(model, ref.ramp_steps(1e-2)[0])
    fine_t, fine = ref.simulate_steps(model, ref.ramp_steps(1e-3)[0])
    sub = {name: values[::10] for name, values in fine.items()}
    np.testing.assert_allclose(coarse_t, fine_t[::10], atol=1e-12)
    # DRI_max is the continuous-time maximum, so it does not depend on the step either.
    assert_outputs_close(coarse, sub, ref.OUTPUTS, rtol=1e-9)


def test_python_model_reproduces_the_core_csv(core_csv):
    """The Rust core (through its CLI) and this independent implementation agree."""
    t = core_csv["time"]
    step = t[1] - t[0]
    steps, seen = ref.ramp_steps(step, stop=t[-1])
    ref_t, expected = ref.simulate_steps(ref.SpineModel(), steps, seen)
    np.testing.assert_allclose(t, ref_t, atol=1e-9)
    np.testing.assert_allclose(core_csv["seat_acceleration"], seen, rtol=1e-12, atol=1e-9)
    missing = [name for name in ref.OUTPUTS if name not in core_csv]
    assert not missing, f"the core CSV lacks {missing}"
    assert_outputs_close(core_csv, expected, ref.OUTPUTS, rtol=1e-8, label="core CSV vs Python: ")
