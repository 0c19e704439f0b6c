"""`spine_ejection.frequency_response` against the CLI's `frequency-response --csv`: the same
columns and the same numbers, bit for bit, for the rigid seat and for a scaled occupant on the
cushion; and the static limit, the occupant's modelled mass."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

try:
    import spine_ejection
except ImportError:  # pragma: no cover - a setup error, reported as a failure
    pytest.fail("the package spine_ejection is not installed: run `pip install .` first",
                pytrace=False)

REPO = Path(__file__).resolve().parents[2]

COLUMNS = ["frequency_hz", "apparent_mass_kg", "apparent_mass_phase_deg",
           "normalised_apparent_mass", "transmissibility", "transmissibility_phase_deg"]


def cli() -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", "target"))
    if not target.is_absolute():
        target = REPO / target
    path = target / "release" / "spine-ejection"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo build --release` first", pytrace=False)
    return path


def cli_table(tmp_path: Path, *args: str) -> pd.DataFrame:
    csv = tmp_path / "frequency.csv"
    subprocess.run([cli(), "frequency-response", *args, "--csv", csv], check=True,
                   capture_output=True)
    return pd.read_csv(csv, float_precision="round_trip")


def test_default_grid_equals_the_cli(tmp_path):
    result = spine_ejection.frequency_response()
    assert list(result.columns) == COLUMNS
    assert len(result) == 60
    expected = cli_table(tmp_path)
    pd.testing.assert_frame_equal(result, expected, check_exact=True)


def test_scaled_occupant_on_the_cushion_equals_the_cli(tmp_path):
    result = spine_ejection.frequency_response(points=40, start=1.0, stop=25.0, cushion=True,
                                               **{"occupant.mass": 90.0})
    expected = cli_table(tmp_path, "--points", "40", "--from", "1", "--to", "25", "--cushion",
                         "--occupant-mass", "90")
    pd.testing.assert_frame_equal(result, expected, check_exact=True)


def test_static_limit_is_the_paper_subjects_mass():
    # The paper's Table I masses sum to 47.248 kg.
    # At 1 mHz the dynamics move them by about (1 mHz / 9 Hz)^2, 1e-8.
    result = spine_ejection.frequency_response([0.0, 1e-3])
    assert np.allclose(result["apparent_mass_kg"], 47.248, rtol=1e-6, atol=0)
    assert np.allclose(result["transmissibility"], 1.0, rtol=1e-6, atol=0)
    assert result["apparent_mass_kg"][0] == pytest.approx(47.248, rel=1e-12)
    assert np.abs(result["apparent_mass_phase_deg"]).max() < 1e-3


def test_non_linear_cushion_and_bad_grids_are_refused():
    with pytest.raises(ValueError, match="linear"):
        spine_ejection.frequency_response(**{"cushion": True, "cushion.separation": True})
    with pytest.raises(ValueError):
        spine_ejection.frequency_response(start=5.0, stop=1.0)
    with pytest.raises(ValueError):
        spine_ejection.frequency_response([-1.0])
