"""Bad input through FMPy fails cleanly: FMPy raises FMICallException (fmi2Error), the FMU
logs a reason naming what was wrong, and the same process simulates cleanly afterwards."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error

import spine_reference as ref
from conftest import ramp_signal


def simulate(unzipdir, start_values=None, signal=None):
    # No logger= here: the session's logger (conftest, fmpy_compat) receives the messages.
    return simulate_fmu(unzipdir, fmi_type="CoSimulation", stop_time=0.5, output_interval=1e-3,
                        input=ramp_signal() if signal is None else signal,
                        set_input_derivatives=True, start_values=start_values or {})


BAD_PARAMETERS = [
    ({"Head.m": -1.0}, "Head.m"),
    ({"T1.m": 0.0}, "T1.m"),
    ({"L5_S1.k": 0.0}, "L5_S1.k"),
    ({"C1_C2.k": math.nan}, "C1_C2.k"),
    ({"solver": 2, "newmark.step": 0.0}, "newmark.step"),
    ({"solver": 2, "newmark.step": -1e-3}, "newmark.step"),
]


@pytest.mark.parametrize("start_values, name", BAD_PARAMETERS,
                         ids=[n + "=" + str(list(s.values())[-1]) for s, n in BAD_PARAMETERS])
def test_invalid_parameter_is_refused_at_initialization(unzipdir, fmu_log, start_values, name):
    log = fmu_log
    with pytest.raises(FMICallException) as raised:
        simulate(unzipdir, start_values)
    assert raised.value.status == fmi2Error
    assert raised.value.function == "fmi2ExitInitializationMode"
    assert name in log.text(), f"no logged message names {name}: {log.messages}"


def test_non_finite_input_fails_the_step(unzipdir, fmu_log):
    k0, tc = ref.paper_ramp()
    signal = ramp_signal()
    signal = np.sort(np.concatenate([signal, np.array([(0.1, math.nan), (0.1, math.nan)],
                                                      dtype=signal.dtype)]), order="time",
                     kind="stable")
    log = fmu_log
    with pytest.raises(FMICallException) as raised:
        simulate(unzipdir, signal=signal)
    assert raised.value.status == fmi2Error
    # The FMU may refuse the value where it is set or where it is used; both are clean.
    assert raised.value.function in {"fmi2DoStep", "fmi2SetReal", "fmi2SetRealInputDerivatives"}
    assert log.messages, "the failure was not logged"


def test_unknown_variable_is_refused_by_fmpy(unzipdir):
    with pytest.raises(Exception, match="no_such_variable"):
        simulate(unzipdir, {"no_such_variable": 1.0})


def test_the_process_still_simulates_cleanly_afterwards(unzipdir, fmu_log):
    # Run after the failures above (pytest keeps file order): same library, fresh instance.
    for start_values, _ in BAD_PARAMETERS[:2]:
        with pytest.raises(FMICallException):
            simulate(unzipdir, start_values)
    log = fmu_log
    log.clear()
    result = simulate(unzipdir)
    steps, seen = ref.ramp_steps(1e-3)
    _, expected = ref.simulate_steps(ref.SpineModel(), steps, seen)
    np.testing.assert_allclose(result["L5_S1.compression"], expected["L5_S1.compression"],
                               rtol=1e-8, atol=1e-12)
    assert not [m for m in log.messages if m[0] >= fmi2Error], log.messages
