"""FMU state through FMPy's FMU2Slave: get/set, serialise/deserialise; a rollback gives the
same outputs bit for bit, and foreign bytes are refused."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

import spine_reference as ref

H = 1e-3


def instantiate(unzipdir, model_description, name="spine"):
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier=model_description.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


@pytest.fixture
def refs(model_description):
    vrs = {v.name: v.valueReference for v in model_description.modelVariables}
    return vrs["seat_acceleration"], [vrs[n] for n in ref.OUTPUTS]


def run(fmu, refs, k_start, k_stop):
    """Steps k_start..k_stop-1 of the paper's ramp with first-order hold; outputs per step."""
    u, outputs = refs
    k0, tc = ref.paper_ramp()
    rows = []
    for k in range(k_start, k_stop):
        t = k * H
        fmu.setReal([u], [k0 * t if t < tc else 0.0])
        fmu.setRealInputDerivatives([u], [1], [k0 if t < tc else 0.0])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        rows.append(fmu.getReal(outputs))
    return np.array(rows)


def release(fmu):
    try:
        fmu.terminate()
    finally:
        fmu.freeInstance()


def test_rollback_gives_identical_outputs(unzipdir, model_description, refs):
    fmu = instantiate(unzipdir, model_description)
    try:
        run(fmu, refs, 0, 100)
        state = fmu.getFMUstate()
        first = run(fmu, refs, 100, 300)
        fmu.setFMUstate(state)
        again = run(fmu, refs, 100, 300)
        assert np.array_equal(first, again)  # bit for bit
        fmu.freeFMUstate(state)
    finally:
        release(fmu)


def test_serialised_state_restores_in_this_and_another_instance(unzipdir, model_description,
                                                                 refs):
    a = instantiate(unzipdir, model_description, "a")
    b = instantiate(unzipdir, model_description, "b")
    try:
        run(a, refs, 0, 150)
        state = a.getFMUstate()
        data = a.serializeFMUstate(state)
        assert isinstance(data, bytes) and len(data) > 0
        a.freeFMUstate(state)
        first = run(a, refs, 150, 300)

        restored = a.deSerializeFMUstate(data)
        a.setFMUstate(restored)
        assert np.array_equal(run(a, refs, 150, 300), first)
        a.freeFMUstate(restored)

        other = b.deSerializeFMUstate(data)
        b.setFMUstate(other)
        assert np.array_equal(run(b, refs, 150, 300), first)
        b.freeFMUstate(other)
    finally:
        release(a)
        release(b)


def test_corrupted_or_truncated_bytes_are_refused(unzipdir, model_description, refs):
    """Refused with fmi2Error; as FMI 2.0 allows after an error, the simulation then goes on
    from a state stored before it (fmi2SetFMUstate), and gives what an undisturbed run gives."""
    fmu = instantiate(unzipdir, model_description)
    try:
        run(fmu, refs, 0, 10)
        state = fmu.getFMUstate()
        data = fmu.serializeFMUstate(state)
        undisturbed = run(fmu, refs, 10, 20)
        corrupted = bytearray(data)
        corrupted[len(corrupted) // 2] ^= 0xFF
        for bad in (bytes(corrupted), data[: len(data) // 2], b"", b"not a state" * 10):
            with pytest.raises(FMICallException):
                fmu.deSerializeFMUstate(bad)
        fmu.setFMUstate(state)
        assert np.array_equal(run(fmu, refs, 10, 20), undisturbed)
        fmu.freeFMUstate(state)
    finally:
        release(fmu)
