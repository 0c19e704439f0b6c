#!/usr/bin/env python3
"""Times a 10,000-run design study with the CLI against the same runs with scipy.signal.lsim and
with a plain numpy Newmark loop, all measured in this one invocation, and prints the ratios.

    cargo build --release && python3 benches/sweep.py [--runs-baseline 20]

Times are CPU times, so that other jobs on a shared machine disturb them little; every figure is
the best of three timings, the baselines' as the CLI's.

Two studies of 10,000 runs, 0.5 s at 1 ms each (the paper's ramp pulse):
- pulse-only: a grid of 100 critical times x 100 tail heights, the paper's subject;
- subject-changing: 1,000 occupant masses x 10 tail heights, so the model changes every 10 runs
  (a Monte Carlo study over occupants changes it every run: reported as well).
The CLI runs on all cores and is timed in CPU seconds (per-core figure) and wall-clock seconds.
The Python baselines simulate
the same model (tests/python/spine_reference.py assembles it independently), run on one core
(BLAS limited to one thread), keep the same peaks (disc compressions and forces), and are timed
on a subset of the runs, whose rate is extrapolated to 10,000.
"""

from __future__ import annotations

import argparse
import os
import resource

# One BLAS thread: the baselines are per-core figures, like the CLI's --threads 1.
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy import signal  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "python"))
import spine_reference as ref  # noqa: E402

STOP, STEP = 0.5, 1e-3
CRITICAL_TIMES = np.round(np.linspace(0.15, 0.35, 100), 4)
TAIL_HEIGHTS = np.round(np.linspace(1.5, 2.5, 100), 4)
OCCUPANT_MASSES = np.round(np.linspace(45.0, 120.0, 1000), 3)
PAPER_BODY_MASS = 77.7


def toml_list(values) -> str:
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def cli_rates(spec_text: str, workdir: Path) -> tuple[float, float]:
    """Runs per second of `spine-ejection sweep` on all cores, process start and CSV writing
    included: per wall-clock second, and per CPU second (the per-core figure, which a machine
    shared with other jobs disturbs far less than the wall clock)."""
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    binary = target / "release" / "spine-ejection"
    spec = workdir / "spec.toml"
    spec.write_text(spec_text)
    args = [binary, "sweep", spec, "--out", workdir / "results.csv"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True)
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    runs = sum(1 for _ in open(workdir / "results.csv")) - 1
    return runs / elapsed, runs / cpu


def scaled_subject(body_mass: float) -> ref.Subject:
    """The occupant scaling of src/study/occupant.rs: m ~ l^3, k ~ l, alpha ~ 1/l, beta ~ l."""
    lam = (body_mass / PAPER_BODY_MASS) ** (1 / 3)
    return ref.Subject(masses=[m * lam ** 3 for m in ref.MASSES],
                       stiffnesses=[k * lam for k in ref.STIFFNESSES],
                       alpha=ref.ALPHA / lam, beta=ref.BETA * lam)


def ramp(t: np.ndarray, height: float, critical_time: float) -> np.ndarray:
    k0, tc = ref.paper_ramp(height, critical_time)
    return np.where(t <= tc, k0 * t, 0.0)


def peaks(model: ref.SpineModel, x: np.ndarray, v: np.ndarray) -> tuple[float, float]:
    """Largest L5-S1 compression and force of a trajectory (rows: samples)."""
    n = model.n
    pos = np.concatenate([x, np.zeros((x.shape[0], 26 - n))], axis=1)
    vel = np.concatenate([v, np.zeros((v.shape[0], 26 - n))], axis=1)
    compression = pos[:, 1:] - pos[:, :-1]
    force = np.asarray(model.s.stiffnesses) * (compression + model.s.beta * (vel[:, 1:] - vel[:, :-1]))
    return float(compression.max()), float(force.max())


def lsim_run(subject: ref.Subject, height: float, critical_time: float):
    model = ref.SpineModel(subject)
    t = np.arange(round(STOP / STEP) + 1) * STEP
    system = signal.StateSpace(model.A, model.B[:, None], np.eye(2 * model.n),
                               np.zeros((2 * model.n, 1)))
    _, _, states = signal.lsim(system, ramp(t, height, critical_time), t)
    return peaks(model, states[:, :model.n], states[:, model.n:])


def newmark_run(subject: ref.Subject, height: float, critical_time: float):
    """Average-acceleration Newmark on the dense matrices, one factorisation per run."""
    model = ref.SpineModel(subject)
    m, c, k = model.M, model.C, model.K
    h = STEP
    steps = round(STOP / STEP)
    t = np.arange(steps + 1) * h
    u = ramp(t, height, critical_time)
    ones = np.ones(model.n)
    k_eff_inv = np.linalg.inv(k + 2.0 / h * c + 4.0 / h ** 2 * m)
    x = np.zeros((steps + 1, model.n))
    v = np.zeros((steps + 1, model.n))
    a = np.zeros(model.n)
    for i in range(steps):
        rhs = -m @ ones * u[i + 1] + m @ (4.0 / h ** 2 * x[i] + 4.0 / h * v[i] + a) \
            + c @ (2.0 / h * x[i] + v[i])
        x[i + 1] = k_eff_inv @ rhs
        v[i + 1] = 2.0 / h * (x[i + 1] - x[i]) - v[i]
        a = 4.0 / h ** 2 * (x[i + 1] - x[i]) - 4.0 / h * v[i] - a
    return peaks(model, x, v)


REPEATS = 3


def python_rate(run, cases) -> float:
    """Runs per CPU second of a single-threaded Python loop: the best of `REPEATS` timings, so
    that the baselines are taken at their fastest."""
    best = 0.0
    for _ in range(REPEATS):
        start = time.process_time()
        for case in cases:
            run(*case)
        best = max(best, len(cases) / (time.process_time() - start))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs-baseline", type=int, default=20,
                        help="runs of each Python baseline timed (default 20)")
    args = parser.parse_args()
    cores = os.cpu_count() or 1
    pulse_spec = (f'runs = "grid"\nstop_time = {STOP}\nstep = {STEP}\n[factors]\n'
                  f"critical_time = {toml_list(CRITICAL_TIMES)}\n"
                  f"tail_height = {toml_list(TAIL_HEIGHTS)}\n")
    subject_spec = (f'runs = "grid"\nstop_time = {STOP}\nstep = {STEP}\n[factors]\n'
                    f'"occupant.mass" = {toml_list(OCCUPANT_MASSES)}\n'
                    f"tail_height = {toml_list(TAIL_HEIGHTS[::10])}\n")
    every_run_spec = (f'runs = "monte-carlo"\nsamples = 10000\nseed = 1\nstop_time = {STOP}\n'
                      f'step = {STEP}\n[factors]\n"occupant.mass" = {{ uniform = [45.0, 120.0] }}\n'
                      f"critical_time = {{ uniform = [0.15, 0.35] }}\n")
    paper = ref.Subject()
    n = args.runs_baseline
    pulse_cases = [(paper, h, tc) for tc in CRITICAL_TIMES[:n] for h in TAIL_HEIGHTS[:1]]
    subject_cases = [(scaled_subject(mass), 2.0, 0.25) for mass in OCCUPANT_MASSES[:n]]

    with tempfile.TemporaryDirectory() as tmp:
        workdir = Path(tmp)
        rows = []
        for name, spec, cases in [("pulse-only grid", pulse_spec, pulse_cases),
                                  ("occupant grid (model changes every 10 runs)", subject_spec,
                                   subject_cases),
                                  ("occupant Monte Carlo (model changes every run)",
                                   every_run_spec, subject_cases)]:
            timings = [cli_rates(spec, workdir) for _ in range(REPEATS)]
            wall, per_core = max(t[0] for t in timings), max(t[1] for t in timings)
            lsim = python_rate(lsim_run, cases)
            newmark = python_rate(newmark_run, cases)
            rows.append((name, per_core, wall, lsim, newmark))

    print(f"10,000 runs of 0.5 s at 1 ms each ({cores} cores); runs per CPU second (per core), "
          "and the CLI's runs per wall-clock second on all cores")
    print(f"{'study':48} {'CLI/core':>9} {'CLI wall':>9} {'lsim':>7} {'numpy NM':>9}"
          f" {'x lsim':>7} {'x numpy':>8}")
    for name, per_core, wall, lsim, newmark in rows:
        print(f"{name:48} {per_core:9.0f} {wall:9.0f} {lsim:7.1f} {newmark:9.1f}"
              f" {per_core / lsim:7.1f} {per_core / newmark:8.1f}")
    print("x lsim, x numpy: per-core ratios (the CLI per CPU second over the Python loop per CPU "
          "second); on all cores the CLI gains the core count again")


if __name__ == "__main__":
    main()
