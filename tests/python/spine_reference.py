"""An independent Python implementation of the spine model (docs/MODEL.md), for checking the FMU.

Nothing here is shared with the Rust core: the paper's tables are typed in again, M, K and C are
assembled densely, the response is the matrix exponential of the augmented state-space system
(exact for an input that is linear over each step), and the outputs follow MODEL.md's formulas,
the seat force by momentum balance rather than along its load path.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq

BODIES = ["Head"] + [f"C{i}" for i in range(1, 8)] + [f"T{i}" for i in range(1, 13)] \
    + [f"L{i}" for i in range(1, 6)] + ["Pelvis"]
DISCS = [f"{BODIES[j]}_{BODIES[j + 1]}" for j in range(24)] + ["L5_S1"]

# Paper Table I, translational masses (kg), Head .. Pelvis.
MASSES = [4.5, 0.815, 0.815, 0.815, 0.815, 0.815, 0.9, 1.2, 2.114, 1.829, 1.915, 1.819, 1.93,
          1.948, 1.308, 1.326, 1.417, 1.352, 0.3184, 0.3329, 0.2842, 0.3420, 0.4325, 0.5621,
          0.4659, 16.877]
# Paper Table II, axial stiffness k_x (1e6 N/m), Head_C1 .. L5_S1.
STIFFNESSES = [k * 1e6 for k in [0.55, 0.33, 0.7, 0.76, 0.794, 0.967, 1.014, 1.334, 0.7, 1.2, 1.5,
                                 2.1, 1.9, 1.8, 1.5, 1.5, 1.5, 1.5, 1.5, 1.8, 2.13, 2.0, 2.0, 1.87,
                                 1.47]]
ALPHA = 19.475
BETA = 2.65e-3
G = 9.80665
DRI_OMEGA = 52.9
DRI_ZETA = 0.224

OUTPUTS = [f"{d}.compression" for d in DISCS] + [f"{d}.force" for d in DISCS] \
    + [f"{b}.force" for b in BODIES] + ["seat_force", "head_acceleration", "DRI", "DRI_max"]
FEEDTHROUGH = {"Pelvis.force", "seat_force"}


def paper_ramp(height: float = 2.0, critical_time: float = 0.25) -> tuple[float, float]:
    """The paper's pulse a(t) = k0 t for t <= t_c, k0 = 6H/t_c^3: returns (k0, t_c)."""
    return 6.0 * height / critical_time ** 3, critical_time


@dataclass
class Subject:
    masses: list = field(default_factory=lambda: list(MASSES))
    stiffnesses: list = field(default_factory=lambda: list(STIFFNESSES))
    alpha: float = ALPHA
    beta: float = BETA
    gravity: float = 0.0
    cushion: tuple | None = None  # (k N/m, c N s/m)


class SpineModel:
    """M x'' + C x' + K x = -M 1 (a + g), x relative to the seat."""

    def __init__(self, subject: Subject | None = None):
        s = subject or Subject()
        self.s = s
        n = 26 if s.cushion else 25
        self.n = n
        m = np.array(s.masses[:n], dtype=float)
        k_spine = np.zeros((n, n))
        for j, k in enumerate(s.stiffnesses):
            # disc j joins body j (above) and body j+1 (below); body 25 (pelvis) is the seat
            # itself unless it rides on a cushion.
            k_spine[j, j] += k
            if j + 1 < n:
                k_spine[j + 1, j + 1] += k
                k_spine[j, j + 1] -= k
                k_spine[j + 1, j] -= k
        self.M = np.diag(m)
        self.K = k_spine.copy()
        self.C = s.alpha * self.M + s.beta * k_spine
        if s.cushion:
            kc, cc = s.cushion
            self.K[n - 1, n - 1] += kc
            self.C[n - 1, n - 1] += cc
        minv = np.diag(1.0 / m)
        self.A = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ self.K, -minv @ self.C]])
        self.B = np.concatenate([np.zeros(n), -np.ones(n)])
        self._cache: dict[float, np.ndarray] = {}

    def static_state(self) -> np.ndarray:
        """Equilibrium under gravity: K x = -M 1 g."""
        x = np.linalg.solve(self.K, -self.M @ np.ones(self.n) * self.s.gravity)
        return np.concatenate([x, np.zeros(self.n)])

    def transition(self, h: float) -> np.ndarray:
        """exp(h [[A, B, 0], [0, 0, 1], [0, 0, 0]]): the exact step for a linear input."""
        if h not in self._cache:
            size = 2 * self.n
            aug = np.zeros((size + 2, size + 2))
            aug[:size, :size] = self.A
            aug[:size, size] = self.B
            aug[size, size + 1] = 1.0
            self._cache[h] = expm(h * aug)
        return self._cache[h]

    def step(self, z: np.ndarray, h: float, a0: float, a1: float) -> np.ndarray:
        g = self.s.gravity
        phi = self.transition(h)
        size = 2 * self.n
        augmented = np.concatenate([z, [a0 + g, (a1 - a0) / h]])
        return (phi @ augmented)[:size]

    def outputs(self, z: np.ndarray, a: float, dri: np.ndarray, dri_max: float) -> dict:
        n, s, g = self.n, self.s, self.s.gravity
        x, v = z[:n], z[n:]
        xdd = np.linalg.solve(self.M, -self.K @ x - self.C @ v) - (a + g)
        pos = np.concatenate([x, np.zeros(26 - n)])
        vel = np.concatenate([v, np.zeros(26 - n)])
        acc = np.concatenate([xdd, np.zeros(26 - n)])
        out = {}
        for j, d in enumerate(DISCS):
            delta = pos[j + 1] - pos[j]
            rate = vel[j + 1] - vel[j]
            out[f"{d}.compression"] = delta
            out[f"{d}.force"] = s.stiffnesses[j] * (delta + s.beta * rate)
        for i, b in enumerate(BODIES):
            out[f"{b}.force"] = s.masses[i] * (acc[i] + a)
        # Momentum balance: all of the occupant's momentum change (and weight) passes the seat.
        out["seat_force"] = float(sum(s.masses[i] * (acc[i] + a + g) for i in range(26)))
        out["head_acceleration"] = acc[0] + a
        out["DRI"] = DRI_OMEGA ** 2 * dri[0] / G
        out["DRI_max"] = dri_max
        if s.cushion:
            out["cushion.compression"] = -x[n - 1]
        return out


def _dri_transition(h: float, cache: dict = {}) -> np.ndarray:  # noqa: B006 (a memo)
    if h not in cache:
        w, z = DRI_OMEGA, DRI_ZETA
        aug = np.array([[0.0, 1.0, 0.0, 0.0],
                        [-w * w, -2 * z * w, 1.0, 0.0],
                        [0.0, 0.0, 0.0, 1.0],
                        [0.0, 0.0, 0.0, 0.0]])
        cache[h] = expm(h * aug)
    return cache[h]


def dri_step(dri: np.ndarray, h: float, a0: float, a1: float) -> tuple[np.ndarray, float]:
    """Advances the DRI oscillator over a step with a linear input; returns the new (delta,
    delta') and the largest DRI reached within the step, ends included (the continuous-time
    maximum, found where delta' crosses zero downwards, by Brent's method)."""
    def at(tau):
        return (_dri_transition(tau) @ np.array([dri[0], dri[1], a0, (a1 - a0) / h]))[:2] \
            if tau > 0 else np.array(dri, dtype=float)

    end = at(h)
    peak = max(dri[0], end[0])
    # Sub-intervals far shorter than the damped half period hold at most one turning point.
    taus = np.linspace(0.0, h, max(2, int(np.ceil(h / 2e-3)) + 1))
    rates = [at(t)[1] for t in taus]
    for (t0, r0), (t1, r1) in zip(zip(taus, rates), zip(taus[1:], rates[1:])):
        if r0 > 0 > r1:
            tau = brentq(lambda t: at(t)[1], t0, t1, xtol=1e-15, rtol=1e-15)
            peak = max(peak, at(tau)[0])
    return end, DRI_OMEGA ** 2 * peak / G


def simulate_steps(model: SpineModel, steps, output_input=None) -> tuple[np.ndarray, dict]:
    """Runs `steps`, a list of (h, a_start, a_end), from rest (static equilibrium).

    Returns the times and, for each output, its value after each step (and at t = 0). The value
    of the input used for the feedthrough outputs at each sample is `output_input[k]` when
    given, else the end value of the step.
    """
    z = model.static_state()
    dri = np.zeros(2)
    dri_max = 0.0
    t = 0.0
    times = [0.0]
    first_a = steps[0][1] if steps else 0.0
    a0_out = output_input[0] if output_input is not None else first_a
    rows = [model.outputs(z, a0_out, dri, dri_max)]
    for k, (h, a0, a1) in enumerate(steps):
        z = model.step(z, h, a0, a1)
        dri, peak = dri_step(dri, h, a0, a1)
        dri_max = max(dri_max, peak)
        t += h
        times.append(t)
        a_out = output_input[k + 1] if output_input is not None else a1
        rows.append(model.outputs(z, a_out, dri, dri_max))
    names = rows[0].keys()
    return np.array(times), {name: np.array([r[name] for r in rows]) for name in names}


def ramp_steps(interval: float, stop: float = 0.5, height: float = 2.0,
               critical_time: float = 0.25, hold: bool = False):
    """Steps of `interval` over the paper's ramp, split at t_c, exactly linear (FOH) or held at
    the value at the start of each step (ZOH, FMPy without input derivatives). Returns (steps,
    input values at each sample as the FMU sees them after the step)."""
    k0, tc = paper_ramp(height, critical_time)
    n = round(stop / interval)
    grid = sorted(set([i * interval for i in range(n + 1)] + [tc]),)
    # Merge points that coincide to rounding (tc on the grid).
    merged = [grid[0]]
    for t in grid[1:]:
        if not math.isclose(t, merged[-1], rel_tol=0, abs_tol=1e-12):
            merged.append(t)
    steps = []
    seen = [0.0]
    for t0, t1 in zip(merged, merged[1:]):
        right = k0 * t0 if t0 < tc - 1e-12 else 0.0  # a(t0+)
        left = k0 * t1 if t1 <= tc + 1e-12 else 0.0  # a(t1-)
        if hold:
            steps.append((t1 - t0, right, right))
            seen.append(right)
        else:
            steps.append((t1 - t0, right, left))
            seen.append(left)
    return steps, seen


# --- The spine on a seat of finite mass: the coupled seat/occupant system, solved as one. ---

@dataclass
class Catapult:
    """A catapult force on the seat, F(t) in N, linear between the knots (t, F) and constant
    (the last knot's value) after them."""
    knots: list

    def force(self, t):
        times, values = zip(*self.knots)
        return np.interp(t, times, values)

    def impulse(self, t: float) -> float:
        """The integral of F from 0 to t (exact: F is piecewise linear)."""
        times = [k[0] for k in self.knots if k[0] < t] + [t]
        values = [self.force(s) for s in times]
        return float(np.trapezoid(values, times)) if hasattr(np, "trapezoid") \
            else float(np.trapz(values, times))


class CoupledSeat:
    """A rigid seat of mass m_s on rails, pushed by F(t), with the occupant strapped to it.

    The seat's acceleration a is no longer prescribed: m_s a = F - F_seat, F_seat being the
    force of the seat on the occupant. Along the load path (MODEL.md; the FMU's definition),
    with the rigid seat,

        F_seat = F_25 - alpha sum_i m_i v_i + m_26 a = c.z + m_26 a,
        F_25 = k_25 (delta_25 + beta delta_25'),  delta_25 = -x_25,

    so c.z = -k_25 (x_25 + beta v_25) - alpha sum m_i v_i, and eliminating a,

        a = (F - c.z) / (m_s + m_26),
        z' = A z + B a = (A - B c^T / (m_s + m_26)) z + B F / (m_s + m_26).

    The state w = (x_1..25, v_1..25, delta, delta', s, v_s) (spine relative to the seat, the DRI
    oscillator driven by a, the seat's position and velocity) obeys w' = A_w w + B_w F, linear
    and time-invariant; with F linear over a step the step is exact through the matrix
    exponential of the system augmented with (F, F'). Gravity off, rigid seat (as in the paper).
    """

    def __init__(self, seat_mass: float, subject: Subject | None = None):
        s = subject or Subject()
        if s.cushion or s.gravity:
            raise ValueError("the coupled reference is for the rigid seat without gravity")
        self.spine = SpineModel(s)
        self.seat_mass = seat_mass
        n = self.n = 25
        masses = np.array(s.masses[:n])
        self.masses = masses
        self.pelvis_mass = s.masses[25]
        k25 = s.stiffnesses[24]
        c = np.zeros(2 * n)
        c[n - 1] = -k25
        c[2 * n - 1] = -s.beta * k25
        c[n:] -= s.alpha * masses
        self.c = c
        self.inertia = seat_mass + self.pelvis_mass  # what a sees through the loop
        size = self.size = 2 * n + 4
        a_row = np.zeros(size)  # a = a_row . w + F / inertia
        a_row[:2 * n] = -c / self.inertia
        self.a_row = a_row
        A = np.zeros((size, size))
        B = np.zeros(size)
        A[:2 * n, :] = np.outer(self.spine.B, a_row)
        A[:2 * n, :2 * n] += self.spine.A
        B[:2 * n] = self.spine.B / self.inertia
        d = 2 * n  # DRI: delta'' = -w^2 delta - 2 zeta w delta' + a
        A[d, d + 1] = 1.0
        A[d + 1, d] = -DRI_OMEGA ** 2
        A[d + 1, d + 1] = -2 * DRI_ZETA * DRI_OMEGA
        A[d + 1, :] += a_row
        B[d + 1] = 1.0 / self.inertia
        A[d + 2, d + 3] = 1.0  # s' = v_s, v_s' = a
        A[d + 3, :] += a_row
        B[d + 3] = 1.0 / self.inertia
        self.A, self.B = A, B
        self._cache: dict[float, np.ndarray] = {}

    def transition(self, h: float) -> np.ndarray:
        if h not in self._cache:
            aug = np.zeros((self.size + 2, self.size + 2))
            aug[:self.size, :self.size] = self.A
            aug[:self.size, self.size] = self.B
            aug[self.size, self.size + 1] = 1.0
            self._cache[h] = expm(h * aug)
        return self._cache[h]

    def step(self, w, h: float, f0: float, f1: float) -> np.ndarray:
        return (self.transition(h) @ np.concatenate([w, [f0, (f1 - f0) / h]]))[:self.size]

    def acceleration(self, w, force: float) -> float:
        return float(self.a_row @ w + force / self.inertia)

    def sample(self, w, force: float) -> dict:
        n = self.n
        a = self.acceleration(w, force)
        x, v = w[:n], w[n:2 * n]
        return {
            "seat_acceleration": a,
            "seat_force": float(self.c @ w[:2 * n] + self.pelvis_mass * a),
            "L5_S1.compression": -x[n - 1],
            "DRI": DRI_OMEGA ** 2 * w[2 * n] / G,
            "seat_position": w[2 * n + 2],
            "seat_velocity": w[2 * n + 3],
            # Of the seat and the occupant, absolute: m_s v_s + sum m_i (v_i + v_s) + m_26 v_s.
            "momentum": float(self.seat_mass * w[2 * n + 3] + self.masses @ (v + w[2 * n + 3])
                              + self.pelvis_mass * w[2 * n + 3]),
        }

    def simulate(self, catapult: Catapult, h: float, stop: float) -> dict:
        """From rest, in steps of h (the catapult's knots must lie on the grid): every sample's
        quantities, plus DRI_max, the continuous-time maximum of DRI (refined inside each step
        where delta' turns negative, by Brent's method on the exact solution)."""
        steps = round(stop / h)
        for t_knot, _ in catapult.knots:
            if abs(t_knot / h - round(t_knot / h)) > 1e-9:
                raise ValueError(f"knot {t_knot} is not on the grid of {h}")
        times = np.arange(steps + 1) * h
        forces = catapult.force(times)
        w = np.zeros(self.size)
        states = [w]
        for k in range(steps):
            w = self.step(w, h, forces[k], forces[k + 1])
            states.append(w)
        rows = [self.sample(w, f) for w, f in zip(states, forces)]
        out = {name: np.array([r[name] for r in rows]) for name in rows[0]}
        out["time"] = times
        out["force"] = forces
        out["impulse"] = np.array([catapult.impulse(t) for t in times])
        d = 2 * self.n
        peak = max(0.0, float(np.max(out["DRI"])))
        for k in range(steps):
            if states[k][d + 1] > 0.0 >= states[k + 1][d + 1]:
                def rate(tau, k=k):
                    if tau <= 0.0:
                        return states[k][d + 1]
                    return self.step(states[k], tau, forces[k],
                                     forces[k] + (forces[k + 1] - forces[k]) * tau / h)[d + 1]
                tau = brentq(rate, 0.0, h, xtol=1e-15, rtol=1e-15)
                at = self.step(states[k], tau, forces[k],
                               forces[k] + (forces[k + 1] - forces[k]) * tau / h)
                peak = max(peak, DRI_OMEGA ** 2 * at[d] / G)
        out["DRI_max"] = peak
        out["states"] = np.array(states)
        return out


# --- The cushion that only pushes and bottoms out: three linear regimes, switches located. ---

AIRBORNE, CONTACT, BOTTOMED = 0, 1, 2


class ContactSpine:
    """The spine on a cushion with separation and bottoming (MODEL.md's contact law).

    With delta = -x_pelvis the cushion compression, the cushion pushes the pelvis up with
    F = k delta + c delta' [+ k_b (delta - b) once delta > b] while delta > 0 and that is > 0,
    else (separation) 0. Each regime (airborne, contact, bottomed) is linear and time-invariant:
    its generator on w = (x, v, u, u', 1), u = a + g the input, is exponentiated by scipy's expm.
    A step is walked in `substeps` equal pieces (the pieces' propagators cached per regime); the
    first piece whose end lies in another regime is bisected on the exact solution
    (expm of the piece's fraction) down to `resolution` s, and the walk goes on from the first
    point past the switch, in the regime that point lies in. Nothing is shared with the core.
    """

    def __init__(self, subject: Subject, separation: bool = True,
                 bottoming: tuple | None = None, substeps: int = 64,
                 resolution: float = 1e-15):
        if not subject.cushion:
            raise ValueError("the contact reference needs a cushion (k, c)")
        self.spine = SpineModel(subject)
        self.s = subject
        self.separation = separation
        self.bottoming = bottoming  # (bottom_out m, k_bottom N/m) or None
        self.substeps = substeps
        self.resolution = resolution
        n = self.n = 26
        kc, cc = subject.cushion
        m = subject.masses[n - 1]
        size = self.size = 2 * n + 3
        self.generators = []
        for regime in (AIRBORNE, CONTACT, BOTTOMED):
            gen = np.zeros((size, size))
            gen[:2 * n, :2 * n] = self.spine.A
            gen[:2 * n, 2 * n] = self.spine.B
            gen[2 * n, 2 * n + 1] = 1.0
            if regime == AIRBORNE:
                gen[2 * n - 1, n - 1] += kc / m
                gen[2 * n - 1, 2 * n - 1] += cc / m
                # Nothing ties the airborne occupant to the seat: alpha*M damps the velocities
                # relative to its centre of mass, C = alpha*(M - m m^T / sum m) + beta*K, so
                # every body's acceleration gains alpha * (m^T v) / sum m.
                masses = np.asarray(subject.masses, dtype=float)
                gen[n:2 * n, n:2 * n] += subject.alpha * masses[None, :] / masses.sum()
            elif regime == BOTTOMED and bottoming:
                b, kb = bottoming
                gen[2 * n - 1, n - 1] -= kb / m
                gen[2 * n - 1, 2 * n + 2] = -kb * b / m
            self.generators.append(gen)
        self._cache: dict = {}

    def force(self, x, v) -> float:
        """The law's force before the clamp: k delta + c delta' [+ k_b (delta - b)]."""
        kc, cc = self.s.cushion
        delta, rate = -x[self.n - 1], -v[self.n - 1]
        f = kc * delta + cc * rate
        if self.bottoming and delta > self.bottoming[0]:
            f += self.bottoming[1] * (delta - self.bottoming[0])
        return f

    def regime(self, w) -> int:
        n = self.n
        x, v = w[:n], w[n:2 * n]
        delta = -x[n - 1]
        if self.separation and not (delta > 0.0 and self.force(x, v) > 0.0):
            return AIRBORNE
        if self.bottoming and delta > self.bottoming[0]:
            return BOTTOMED
        return CONTACT

    def propagator(self, regime: int, tau: float) -> np.ndarray:
        key = (regime, tau)
        if key not in self._cache:
            self._cache[key] = expm(tau * self.generators[regime])
        return self._cache[key]

    def step(self, z, regime: int, h: float, a0: float, a1: float):
        """Advances (x, v) over a step of h with the input linear from a0 to a1; returns the
        state, its regime and the switching instants (s into the step)."""
        n, g = self.n, self.s.gravity
        w = np.concatenate([z, [a0 + g, (a1 - a0) / h, 1.0]])
        piece = h / self.substeps
        t, switches = 0.0, []
        for k in range(self.substeps):
            end = (k + 1) * h / self.substeps
            tau = end - t
            nxt = (self.propagator(regime, piece) if math.isclose(tau, piece, rel_tol=1e-12)
                   else expm(tau * self.generators[regime])) @ w
            while self.regime(nxt) != regime:
                lo, hi = 0.0, tau
                while hi - lo > self.resolution:
                    mid = 0.5 * (lo + hi)
                    if mid <= lo or mid >= hi:
                        break
                    if self.regime(expm(mid * self.generators[regime]) @ w) == regime:
                        lo = mid
                    else:
                        hi = mid
                w = expm(hi * self.generators[regime]) @ w
                regime = self.regime(w)
                t += hi
                switches.append(t)
                if len(switches) > 1000:
                    raise RuntimeError("the contact chatters")
                tau = end - t
                nxt = expm(tau * self.generators[regime]) @ w if tau > 0 else w
            w, t = nxt, end
        return w[:2 * n], regime, switches

    def outputs(self, z, regime: int, a: float, dri) -> dict:
        n, s, g = self.n, self.s, self.s.gravity
        x, v = z[:n], z[n:]
        gen = self.generators[regime]
        acc = gen[n:2 * n, :2 * n] @ z + gen[n:2 * n, 2 * n] * (a + g) + gen[n:2 * n, 2 * n + 2]
        out = {}
        for j, d in enumerate(DISCS):
            delta = x[j + 1] - x[j]
            out[f"{d}.compression"] = delta
            out[f"{d}.force"] = s.stiffnesses[j] * (delta + s.beta * (v[j + 1] - v[j]))
        out["seat_force"] = float(sum(s.masses[i] * (acc[i] + a + g) for i in range(n)))
        out["head_acceleration"] = acc[0] + a
        out["cushion.compression"] = -x[n - 1]
        out["cushion.force"] = 0.0 if regime == AIRBORNE else self.force(x, v)
        out["DRI"] = DRI_OMEGA ** 2 * dri[0] / G
        return out

    def simulate(self, steps) -> tuple[np.ndarray, dict, list]:
        """Runs `steps`, a list of (h, a_start, a_end), from the static equilibrium under
        gravity on the cushion; the outputs after each step (and at t = 0, with the first
        step's a_start) use a_end, as the FMU's do, and the switching instants."""
        z = self.spine.static_state()
        regime = self.regime(np.concatenate([z, [0.0, 0.0, 1.0]]))
        dri = np.zeros(2)
        rows = [self.outputs(z, regime, steps[0][1], dri)]
        t, times, switches = 0.0, [0.0], []
        for h, a0, a1 in steps:
            z, regime, found = self.step(z, regime, h, a0, a1)
            switches.extend(t + s for s in found)
            dri, _ = dri_step(dri, h, a0, a1)
            t += h
            times.append(t)
            rows.append(self.outputs(z, regime, a1, dri))
        return np.array(times), {k: np.array([r[k] for r in rows]) for k in rows[0]}, switches
