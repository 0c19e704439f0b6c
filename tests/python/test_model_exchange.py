"""Model Exchange of the packaged FMU through FMPy: validation, FMPy's CVode run against the
co-simulation result (the core's exact solution), and fmi2GetDirectionalDerivative against
finite differences of the FMU's own derivatives and outputs."""

import ctypes

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu
from fmpy.fmi2 import FMU2Model

import spine_reference as ref
from conftest import assert_outputs_close, ramp_signal

# CVode (BDF) with relative tolerance 1e-9 and absolute tolerance 1e-9 * nominal (FMPy's
# choice). The global error of an adaptive solver is a small multiple of its local tolerance;
# 1e-6 of each output's peak leaves room for that and is far below any physical difference.
RTOL_SOLVER = 1e-9
AGREEMENT = 1e-6
# DRI_max: the FMU folds the cubic Hermite peak of every accepted step (here every 1 ms output
# point, FMPy calling fmi2CompletedIntegratorStep once per point) into it: fourth order in the
# step, about 1e-7 of the peak at 1 ms.
DRI_MAX_AGREEMENT = 1e-6


@pytest.fixture(autouse=True)
def cvode_applies_inputs(monkeypatch):
    """FMPy 0.3.32's CVodeSolver.f (the right-hand side) sets the time and the states but not the
    inputs, which FMPy applies only at output points and events: a continuous input is then held
    over every output interval in Model Exchange (0.3 % off on the ramp at 1 ms). Applying the
    input in the right-hand side, as the root function already does, makes CVode integrate the
    ramp itself."""
    from fmpy.sundials import CVodeSolver
    original = CVodeSolver.f

    def f(self, t, y, ydot, user_data):
        self.input.apply(t)
        return original(self, t, y, ydot, user_data)

    monkeypatch.setattr(CVodeSolver, "f", f)


def run(unzipdir, fmi_type, start_values=None, **kwargs):
    return simulate_fmu(unzipdir, fmi_type=fmi_type, start_time=0.0, stop_time=0.5,
                        output_interval=1e-3, input=ramp_signal(), output=ref.OUTPUTS,
                        start_values=start_values or {}, **kwargs)


def test_validate_fmu_is_clean(fmu):
    assert validate_fmu(str(fmu)) == []


def test_model_description_declares_model_exchange(model_description):
    me = model_description.modelExchange
    assert me is not None and me.modelIdentifier == "SpineEjection"
    assert me.providesDirectionalDerivative
    assert model_description.coSimulation.providesDirectionalDerivative
    assert model_description.coSimulation.maxOutputDerivativeOrder == 1
    assert model_description.numberOfContinuousStates == 54
    assert model_description.numberOfEventIndicators == 0
    states = [d.variable.derivative.name for d in model_description.derivatives]
    assert states[:2] == ["Head.x", "C1.x"] and states[26] == "Head.v"
    assert states[-2:] == ["DRI.x", "DRI.v"]


@pytest.mark.parametrize("options", [{}, {"cushion": True, "gravity": 9.80665}],
                         ids=["paper", "cushion-gravity"])
def test_cvode_model_exchange_agrees_with_co_simulation(unzipdir, options):
    cs = run(unzipdir, "CoSimulation", options, set_input_derivatives=True)
    # record_events=False: one row per output point, as in co-simulation.
    me = run(unzipdir, "ModelExchange", options, solver="CVode",
             relative_tolerance=RTOL_SOLVER, record_events=False)
    np.testing.assert_allclose(me["time"], cs["time"], atol=1e-9)
    others = [n for n in ref.OUTPUTS if n != "DRI_max"]
    # At t_c the input jumps: co-simulation reports the outputs at the end of the step (the
    # ramp's last value), Model Exchange after the event (0). Only the direct feedthrough
    # (Pelvis.force, seat_force with the rigid seat) sees it; compare it there separately.
    at_tc = np.isclose(cs["time"], 0.25)
    k0, tc = ref.paper_ramp(2.0, 0.25)
    jump = me["seat_force"][at_tc] - cs["seat_force"][at_tc]
    pelvis = 0.0 if options.get("cushion") else ref.MASSES[-1]
    np.testing.assert_allclose(jump, -pelvis * k0 * tc, rtol=1e-6, atol=1e-2)
    keep = ~at_tc
    worst = assert_outputs_close({n: me[n][keep] for n in others},
                                 {n: cs[n][keep] for n in others}, others, rtol=AGREEMENT,
                                 label=f"{options}: ")
    print(f"ME (CVode, rtol {RTOL_SOLVER}) vs CS, {options}: worst {worst[0]:.2e} "
          f"({worst[1]})")
    assert_outputs_close(me, cs, ["DRI_max"], rtol=DRI_MAX_AGREEMENT)
    # Not trivially equal: the solver's error is there, only small.
    assert worst[0] > 0


def test_directional_derivatives_agree_with_finite_differences(unzipdir, model_description):
    md = model_description
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="dd")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.newDiscreteStates()
        fmu.enterContinuousTimeMode()
        nx = md.numberOfContinuousStates
        states = [vr[d.variable.derivative.name] for d in md.derivatives]
        derivatives = [vr[d.variable.name] for d in md.derivatives]
        outputs = [vr[n] for n in ref.OUTPUTS]
        knowns = states + [vr["seat_acceleration"]]
        unknowns = derivatives + outputs
        rng = np.random.default_rng(4)
        buffer = (ctypes.c_double * nx)()
        fmu.getNominalsOfContinuousStates(buffer, nx)
        nominals = np.array(buffer)
        x0 = 0.3 * nominals * rng.standard_normal(nx)
        x0[25] = x0[51] = 0.0  # the Pelvis states are 0 with the rigid seat
        a0 = 150.0

        def evaluate(x, a):
            fmu.setContinuousStates((ctypes.c_double * nx)(*x), nx)
            fmu.setReal([vr["seat_acceleration"]], [a])
            dx = (ctypes.c_double * nx)()
            fmu.getDerivatives(dx, nx)
            return np.concatenate([np.array(dx), np.array(fmu.getReal(outputs))])

        for _ in range(3):
            seed = np.concatenate([nominals * rng.standard_normal(nx), [100.0]])
            evaluate(x0, a0)
            exact = np.array(fmu.getDirectionalDerivative(unknowns, knowns, list(seed)))
            eps = 1e-4
            fd = (evaluate(x0 + eps * seed[:nx], a0 + eps * seed[nx])
                  - evaluate(x0 - eps * seed[:nx], a0 - eps * seed[nx])) / (2 * eps)
            scale = np.max(np.abs(exact))
            np.testing.assert_allclose(fd, exact, rtol=1e-6, atol=1e-10 * scale)
        fmu.terminate()
    finally:
        fmu.freeInstance()
