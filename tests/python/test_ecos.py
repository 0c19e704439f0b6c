"""Ecos (the `ecospy` co-simulation engine) runs the packaged FMU on the paper's ramp at 1 ms and
gives FMPy's result to 1e-12.

FMPy's run (simulate_fmu, held input) fixes the input of every step; Ecos is given exactly those
values, so any difference comes from how the two importers drive the FMU, which must not
matter. One such difference: FMPy passes communicationStepSize = t(k+1) - t(k) with t(k) = k*h,
which differs from h by an ulp or so on some steps, while Ecos passes h itself; step sizes equal
to within rounding must share one discretisation. Ecos loads the FMU in-process; its
bundled helper executables (proxyfmu, ecos) are not used, so their exec bits do not matter here.
"""

from __future__ import annotations

import numpy as np
from fmpy import simulate_fmu

from conftest import ramp_signal

H = 1e-3
STOP = 0.5


def test_ecos_runs_the_paper_ramp_as_fmpy_does(fmu, unzipdir, model_description):
    from ecospy import EcosSimulation, EcosSimulationStructure

    # Ecos reads each output as a real property; every output is a Real, risk_level too.
    outputs = [v.name for v in model_description.modelVariables if v.causality == "output"]
    reference = simulate_fmu(unzipdir, fmi_type="CoSimulation", start_time=0.0, stop_time=STOP,
                             output_interval=H, input=ramp_signal(),
                             set_input_derivatives=False, output=outputs + ["seat_acceleration"])
    steps = len(reference) - 1
    assert steps == round(STOP / H)
    # Row k + 1 holds the input the FMU held during step k.
    applied = reference["seat_acceleration"][1:]
    assert applied.max() > 190.0, "the ramp reaches 192 m/s2"

    structure = EcosSimulationStructure()
    structure.add_model("spine", str(fmu))
    rows = []
    times = []
    with EcosSimulation(structure=structure, step_size=H) as sim:
        sim.init()
        for k in range(steps):
            sim.set_real("spine::seat_acceleration", float(applied[k]))
            times.append(sim.step())
            rows.append([sim.get_real(f"spine::{name}") for name in outputs])
        sim.terminate()
    ecos = np.array(rows)

    np.testing.assert_allclose(times, reference["time"][1:], rtol=1e-12, atol=0.0)
    assert reference["DRI_max"][-1] > 5.0, "the run is not trivial"
    for j, name in enumerate(outputs):
        expected = reference[name][1:]
        scale = max(np.abs(expected).max(), 1e-300)
        worst = np.abs(ecos[:, j] - expected).max() / scale
        assert worst <= 1e-12, f"{name}: Ecos differs from FMPy by {worst:.3e} of its peak"
