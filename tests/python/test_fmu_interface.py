"""fmpy.validate_fmu, the archive's layout, and the feedthrough the ModelStructure declares
against what the FMU does."""

import zipfile

import numpy as np
import pytest
from fmpy.validation import validate_fmu
from fmpy.fmi2 import FMU2Slave

import spine_reference as ref


def test_validate_fmu_reports_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


def test_archive_layout(fmu):
    with zipfile.ZipFile(fmu) as archive:
        names = set(archive.namelist())
        assert {"modelDescription.xml", "binaries/linux64/SpineEjection.so",
                "documentation/index.html"} <= names
        html = archive.read("documentation/index.html").decode()
        assert "<!-- fmu:" not in html
        for name in ref.OUTPUTS + ["seat_acceleration", "Head.m", "L5_S1.k", "gravity"]:
            assert f"<code>{name}</code>" in html, name


def test_outputs_are_named_like_the_core(model_description):
    outputs = [v.name for v in model_description.modelVariables if v.causality == "output"]
    assert set(ref.OUTPUTS) <= set(outputs)
    inputs = [v.name for v in model_description.modelVariables if v.causality == "input"]
    assert inputs == ["seat_acceleration"]


def test_direct_feedthrough_is_exactly_what_the_model_structure_declares(unzipdir,
                                                                          model_description):
    """Change the input without stepping: only Pelvis.force and seat_force may change, and
    those are the outputs the ModelStructure lists as depending on the input."""
    variables = {v.name: v for v in model_description.modelVariables}
    u = variables["seat_acceleration"]
    declared = {unknown.variable.name for unknown in model_description.outputs
                if unknown.dependencies and u in unknown.dependencies}
    assert declared == ref.FEEDTHROUGH

    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier=model_description.coSimulation.modelIdentifier)
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        # Move the spine off rest first, so state-dependent outputs are non-zero.
        for k in range(20):
            fmu.setReal([u.valueReference], [100.0])
            fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        vrs = [variables[n].valueReference for n in ref.OUTPUTS]
        fmu.setReal([u.valueReference], [100.0])
        before = np.array(fmu.getReal(vrs))
        fmu.setReal([u.valueReference], [300.0])
        after = np.array(fmu.getReal(vrs))
        # (m (x'' + a) is computed as m ((r - a) + a) for the other bodies: rounding only.)
        changed = {n for n, b, a in zip(ref.OUTPUTS, before, after)
                   if abs(a - b) > 1e-9 * max(abs(b), 1.0)}
        assert changed == ref.FEEDTHROUGH
        pelvis = ref.OUTPUTS.index("Pelvis.force")
        assert after[pelvis] - before[pelvis] == pytest.approx(ref.MASSES[25] * 200.0, rel=1e-12)
    finally:
        fmu.terminate()
        fmu.freeInstance()
