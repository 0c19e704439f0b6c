"""Type hints of the Rust extension (python/src/lib.rs)."""

import numpy as np
import numpy.typing as npt

def simulate(
    times: npt.NDArray[np.float64],
    seat_acceleration: npt.NDArray[np.float64],
    parameters_json: str,
    base: str,
) -> dict[str, npt.NDArray[np.float64]]: ...

def frequency_response(
    frequencies: npt.NDArray[np.float64] | None,
    start: float,
    stop: float,
    step: float,
    points: int | None,
    parameters_json: str,
    base: str,
) -> dict[str, npt.NDArray[np.float64]]: ...

def parameters() -> list[tuple[str, str, str, float, float | None, float | None, str]]: ...

class NativeStudy:
    def __init__(self, text: str, is_toml: bool, base: str) -> None: ...
    @property
    def run_count(self) -> int: ...
    @property
    def columns(self) -> list[tuple[str, str]]: ...
    def run_range(self, start: int, stop: int) -> dict[str, np.ndarray]: ...
