"""The contact cushion (separation and bottoming) through FMPy, Co-Simulation and Model Exchange
(CVode, with its root finding on the FMU's event indicators), each against the independent
reference of spine_reference.ContactSpine (each regime by scipy's matrix exponential, the
switches located by bisection on the exact solution) computed for the input that run sees, on a
catapult-then-deceleration pulse under gravity during which the cushion bottoms out, the pelvis
leaves it and lands again.

The two runs do not see the same input. Model Exchange sees FMPy's linear interpolation of the
signal (applied in CVode's right-hand side by the `cvode_applies_inputs` fixture): the pulse
itself. Co-Simulation with `set_input_derivatives=True` gets, at each communication point, the
interpolated value and a derivative from `Input.interpolate`, which at a time on a corner of the
signal interpolates in the segment that ends there: the derivative of the segment before the
corner, which the FMU then follows over the whole step after it (FMPy 0.3.32). At t = 0.02 s, the
end of the 16 g ramp, the step to 0.021 s so climbs on to 16.8 g before the next point brings it
back. That, not the contact events, is the difference of a few 1e-3 of the peaks between the two
runs: it equals the difference between the reference's runs for their two inputs.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu

import spine_reference as ref

G = 9.80665

# CVode (BDF), relative tolerance 1e-8 (absolute 1e-8 * nominal, FMPy's choice).
RTOL_SOLVER = 1e-8
# Model Exchange against the reference for its input, relative to each output's peak: 100 times
# CVode's relative tolerance. Measured 1.8e-7 (head_acceleration) at rtol 1e-8, and 5.4e-9 at
# rtol 1e-10: the difference is the solver's error.
ME_AGREEMENT = 100 * RTOL_SOLVER
# Co-Simulation (the exact solver, switches inside the step) against the reference for its
# input: measured 2.0e-10 (cushion.force), the rounding of the two matrix-exponential solutions
# over 800 steps (the reference walks each step in 64 products) and of their switch instants.
# It was 1.1e-11 (L5_S1.force) while the αM term tied the airborne occupant to the seat; free
# of it, the occupant lands harder, where the force is most sensitive to the landing instant.
CS_AGREEMENT = 1e-9

STOP = 0.8
INTERVAL = 1e-3
BOTTOM_OUT = 0.03
SETTINGS = {
    "cushion": True,
    "cushion.separation": True,
    "cushion.bottoming": True,
    "cushion.bottom_out": BOTTOM_OUT,
    "gravity": 9.81,
}
# The FMU's defaults for the rest: Van Toen et al.'s mean cushion, k_bottom 1e6 N/m.
CUSHION = (180.5e3, 3.13e3)
K_BOTTOM = 1.0e6

OUTPUTS = ["cushion.compression", "cushion.force", "L5_S1.force", "T12_L1.force",
           "head_acceleration", "seat_force", "DRI"]

UP, DOWN = 16.0 * G, -3.0 * G


def pulse():
    """16 g catapult (20 ms ramps) to 0.12 s, then a 3 g deceleration (10 ms ramps) to 0.2 s:
    piecewise linear, corners on the 1 ms grid. The first row gives FMPy's interpolation the
    slope at t = 0."""
    rows = [(-1.0, -UP / 0.02), (0.0, 0.0), (0.02, UP), (0.10, UP), (0.12, 0.0),
            (0.13, DOWN), (0.19, DOWN), (0.20, 0.0), (STOP, 0.0)]
    return np.array(rows, dtype=[("time", np.float64), ("seat_acceleration", np.float64)])


def run(unzipdir, fmi_type, **kwargs):
    return simulate_fmu(unzipdir, fmi_type=fmi_type, start_time=0.0, stop_time=STOP,
                        output_interval=INTERVAL, input=pulse(), start_values=SETTINGS,
                        output=OUTPUTS + ["seat_acceleration"], **kwargs)


def reference(steps):
    subject = ref.Subject(gravity=SETTINGS["gravity"], cushion=CUSHION)
    model = ref.ContactSpine(subject, separation=True, bottoming=(BOTTOM_OUT, K_BOTTOM))
    return model.simulate(steps)


@pytest.fixture(scope="module")
def runs(unzipdir):
    """Both FMPy runs and the reference for the input each saw."""
    from fmpy.sundials import CVodeSolver
    cs = run(unzipdir, "CoSimulation", set_input_derivatives=True)
    # The `cvode_applies_inputs` fixture, for this module's runs.
    original = CVodeSolver.f

    def f(self, t, y, ydot, user_data):
        self.input.apply(t)
        return original(self, t, y, ydot, user_data)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(CVodeSolver, "f", f)
        me = run(unzipdir, "ModelExchange", solver="CVode", relative_tolerance=RTOL_SOLVER,
                 record_events=False)
    t = cs["time"]
    np.testing.assert_allclose(me["time"], t, atol=1e-9)
    signal = pulse()
    exact = np.interp(t, signal["time"], signal["seat_acceleration"])
    # Model Exchange: the pulse, linear between the points. Co-Simulation: each step starts at
    # the pulse's value and ends where FMPy's derivative takes it, which the FMU reports as
    # seat_acceleration after the step.
    me_steps = [(t[k + 1] - t[k], exact[k], exact[k + 1]) for k in range(len(t) - 1)]
    cs_steps = [(t[k + 1] - t[k], exact[k], cs["seat_acceleration"][k + 1])
                for k in range(len(t) - 1)]
    _, ref_me, switches = reference(me_steps)
    _, ref_cs, _ = reference(cs_steps)
    return {"cs": cs, "me": me, "ref_cs": ref_cs, "ref_me": ref_me, "switches": switches,
            "exact": exact}


def worst(got, expected, label):
    """The worst |got - expected| over the run, relative to the output's peak, per output."""
    errors = {}
    for name in OUTPUTS:
        scale = np.abs(expected[name]).max()
        errors[name] = np.abs(got[name] - expected[name]).max() / scale
        print(f"{label} {name}: worst |FMU - reference| / peak = {errors[name]:.2e}")
    return errors


def test_the_run_bottoms_out_leaves_the_cushion_and_lands(runs):
    cs, switches = runs["cs"], runs["switches"]
    compression = cs["cushion.compression"]
    assert compression.max() > BOTTOM_OUT
    airborne = np.flatnonzero(cs["cushion.force"] == 0.0)
    assert airborne.size and compression[airborne].min() < 0.0
    assert np.any(cs["cushion.force"][airborne[-1] + 1:] > 0.0), "the pelvis never lands"
    # Bottoming out, back, lift-off and landing, in the reference's own switch times.
    assert len(switches) >= 4, switches


def test_co_simulation_equals_the_reference_for_its_input(runs):
    errors = worst(runs["cs"], runs["ref_cs"], "CS")
    for name, error in errors.items():
        assert error <= CS_AGREEMENT, f"{name}: {error:.2e}"


def test_model_exchange_equals_the_reference_to_the_solver_tolerance(runs):
    errors = worst(runs["me"], runs["ref_me"], "ME")
    for name, error in errors.items():
        assert error <= ME_AGREEMENT, f"{name}: {error:.2e}"


def test_the_co_simulation_input_follows_the_slope_before_each_corner(runs):
    """What the Co-Simulation run is fed: at 0.021 s, after the corner at 0.02 s, the 16 g
    ramp's slope carried on over one step; the ME - CS difference is what that input makes of
    the reference, to the ME tolerance."""
    cs, exact = runs["cs"], runs["exact"]
    k = int(round(0.021 / INTERVAL))
    assert cs["seat_acceleration"][k] == pytest.approx(UP * (1 + INTERVAL / 0.02), rel=1e-12)
    assert exact[k] == pytest.approx(UP, rel=1e-12)
    for name in OUTPUTS:
        scale = np.abs(runs["ref_me"][name]).max()
        fmus = runs["me"][name] - cs[name]
        references = runs["ref_me"][name] - runs["ref_cs"][name]
        print(f"{name}: ME - CS {np.abs(fmus).max() / scale:.2e} of the peak, explained to "
              f"{np.abs(fmus - references).max() / scale:.2e}")
        assert np.abs(fmus - references).max() <= ME_AGREEMENT * scale, name
