"""Prints the time (ns) of one step of a plain numpy Newmark loop (average acceleration, dense
matrices) of the spine model, the best of 60 repetitions of 500 steps (many short ones, as the
FMU's are timed, so that both have the same chances of the machine's fast spells): the yardstick
of benches/fmu_harness.sh."""

import sys
import timeit
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "python"))
from spine_reference import SpineModel  # noqa: E402

model = SpineModel()
M, c, k = model.M, model.C, model.K
m = np.diag(M)
n, h = len(m), 1e-3
effective = np.linalg.inv(k + 2 / h * c + 4 / h**2 * M)
x, v, a = np.zeros(n), np.zeros(n), np.zeros(n)


def step(u=9.81):
    global x, v, a
    f = -m * u + M @ (4 / h**2 * x + 4 / h * v + a) + c @ (2 / h * x + v)
    x1 = effective @ f
    v1 = 2 / h * (x1 - x) - v
    a = 4 / h**2 * (x1 - x) - 4 / h * v - a
    x, v = x1, v1


print(min(timeit.repeat(step, number=500, repeat=60)) / 500 * 1e9)
