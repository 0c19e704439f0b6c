//! The contact cushion (separation, landing, bottoming) against references of this file's own:
//! each regime by nalgebra's dense matrix exponential of the physical state space with
//! bisection on the switching functions, and a fixed-step RK4 on the full law with its switches
//! located the same way. Neither shares code with `spine_ejection::contact`: they take the
//! model's M, K and C and the law's formula, nothing else.

use std::time::Instant;

use nalgebra::{DMatrix, DVector};
use spine_ejection::contact::{
    Bottoming, ContactIntegrator, ContactLaw, MAX_SCREENED_PIECES, MAX_SWITCHES, Regime,
};
use spine_ejection::{Cushion, ModelOptions, Simulation, Solver, SpineModel, Subject};

const G: f64 = 9.81;
/// Placeholders for the bottoming parameters (the defaults come from published data later).
const PLACEHOLDER_BOTTOM_OUT: f64 = 0.03;
const PLACEHOLDER_K_BOTTOM: f64 = 1e6;

fn model(cushion: Cushion) -> SpineModel {
    SpineModel::new(
        Subject::paper(),
        ModelOptions {
            cushion: Some(cushion),
            gravity: G,
            ..Default::default()
        },
    )
    .unwrap()
}

/// Piecewise-linear seat acceleration through (t, g) points, m/s².
fn pulse(points: &[(f64, f64)]) -> impl Fn(f64) -> f64 + '_ {
    move |t| {
        let g0 = 9.80665;
        if t <= points[0].0 {
            return points[0].1 * g0;
        }
        for w in points.windows(2) {
            let ((t0, a0), (t1, a1)) = (w[0], w[1]);
            if t <= t1 {
                return g0 * (a0 + (a1 - a0) * (t - t0) / (t1 - t0));
            }
        }
        points[points.len() - 1].1 * g0
    }
}

/// Catapult then deceleration: 12 g, then −3 g (the occupant leaves the seat), then 0 (lands).
const CATAPULT: [(f64, f64); 6] = [
    (0.0, 0.0),
    (0.02, 12.0),
    (0.1, 12.0),
    (0.11, -3.0),
    (0.16, -3.0),
    (0.17, 0.0),
];

// ---------------------------------------------------------------- the law, independently

#[derive(Clone, Copy)]
struct Law {
    k: f64,
    c: f64,
    separation: bool,
    bottoming: Option<(f64, f64)>,
}

impl Law {
    fn of(cushion: Cushion, law: ContactLaw) -> Self {
        Self {
            k: cushion.stiffness,
            c: cushion.damping,
            separation: law.separation,
            bottoming: law.bottoming.map(|b| (b.bottom_out, b.stiffness)),
        }
    }

    /// 0 airborne, 1 contact, 2 bottomed, from δ and δ̇.
    fn regime(&self, d: f64, r: f64) -> usize {
        let mut f = self.k * d + self.c * r;
        if let Some((b, kb)) = self.bottoming
            && d > b
        {
            f += kb * (d - b);
        }
        if self.separation && !(d > 0.0 && f > 0.0) {
            0
        } else if self.bottoming.is_some_and(|(b, _)| d > b) {
            2
        } else {
            1
        }
    }
}

/// The physical system of each regime: M ẍ + C_r ẋ + K_r x = −M 1 u + f_r e_pelvis. Airborne,
/// nothing ties the occupant to the seat: the Rayleigh αM term damps the velocities relative to
/// the centre of mass, C_0 = α(M − m mᵀ/Σm) + βK_0.
struct Physical {
    n: usize,
    m: Vec<f64>,
    k: [DMatrix<f64>; 3],
    c: [DMatrix<f64>; 3],
    f: [f64; 3],
    law: Law,
}

impl Physical {
    fn new(model: &SpineModel, law: Law) -> Self {
        let n = model.dof();
        let (k1, c1) = (model.stiffness_matrix(), model.damping_matrix());
        let (mut k0, mut c0) = (k1.clone(), c1.clone());
        k0[(n - 1, n - 1)] -= law.k;
        c0[(n - 1, n - 1)] -= law.c;
        if law.separation {
            let (alpha, m) = (model.subject().alpha, model.masses());
            let total: f64 = m.iter().sum();
            for i in 0..n {
                for j in 0..n {
                    c0[(i, j)] -= alpha * m[i] * m[j] / total;
                }
            }
        }
        let mut k2 = k1.clone();
        let (b, kb) = law.bottoming.unwrap_or((0.0, 0.0));
        k2[(n - 1, n - 1)] += kb;
        Self {
            n,
            m: model.masses().to_vec(),
            k: [k0, k1.clone(), k2],
            c: [c0, c1.clone(), c1],
            f: [0.0, 0.0, -kb * b],
            law,
        }
    }

    fn regime(&self, s: &DVector<f64>) -> usize {
        let n = self.n;
        self.law.regime(-s[n - 1], -s[2 * n - 1])
    }

    /// Generator of (x, v, u, u̇, 1) in regime r.
    fn generator(&self, r: usize) -> DMatrix<f64> {
        let n = self.n;
        let mut g = DMatrix::zeros(2 * n + 3, 2 * n + 3);
        for i in 0..n {
            g[(i, n + i)] = 1.0;
            for j in 0..n {
                g[(n + i, j)] = -self.k[r][(i, j)] / self.m[i];
                g[(n + i, n + j)] = -self.c[r][(i, j)] / self.m[i];
            }
            g[(n + i, 2 * n)] = -1.0;
        }
        g[(2 * n - 1, 2 * n + 2)] = self.f[r] / self.m[n - 1];
        g[(2 * n, 2 * n + 1)] = 1.0;
        g
    }

    /// ẍ in regime r.
    fn acceleration(&self, r: usize, s: &DVector<f64>, u: f64) -> DVector<f64> {
        let n = self.n;
        let x = s.rows(0, n);
        let v = s.rows(n, n);
        let mut a = -(&self.k[r] * x + &self.c[r] * v);
        a[n - 1] += self.f[r];
        DVector::from_fn(n, |i, _| a[i] / self.m[i] - u)
    }
}

/// The reference by `DMatrix::exp`: steps of `h` (switches found by the end-of-step signs, then
/// bisection with the exponential of each trial length to 10⁻¹⁵ of the step).
struct ExpReference {
    p: Physical,
    generators: [DMatrix<f64>; 3],
    full: [Option<DMatrix<f64>>; 3],
    switches: Vec<f64>,
}

impl ExpReference {
    fn new(model: &SpineModel, law: Law) -> Self {
        let p = Physical::new(model, law);
        let generators = [p.generator(0), p.generator(1), p.generator(2)];
        Self {
            p,
            generators,
            full: [None, None, None],
            switches: vec![],
        }
    }

    fn propagate(&self, r: usize, s: &DVector<f64>, tau: f64, u: f64, slope: f64) -> DVector<f64> {
        let e = (&self.generators[r] * tau).exp();
        self.apply(&e, s, u, slope)
    }

    fn apply(&self, e: &DMatrix<f64>, s: &DVector<f64>, u: f64, slope: f64) -> DVector<f64> {
        let n = self.p.n;
        let mut aug = DVector::zeros(2 * n + 3);
        aug.rows_mut(0, 2 * n).copy_from(s);
        aug[2 * n] = u;
        aug[2 * n + 1] = slope;
        aug[2 * n + 2] = 1.0;
        (e * aug).rows(0, 2 * n).into_owned()
    }

    /// One step of h from time t with the input linear from u0 to u1.
    fn step(&mut self, s: &mut DVector<f64>, t: f64, h: f64, u0: f64, u1: f64) {
        let slope = (u1 - u0) / h;
        let mut r = self.p.regime(s);
        let mut done = 0.0;
        let mut guard = 0;
        loop {
            guard += 1;
            assert!(guard < 50, "reference chatters");
            let left = h - done;
            let u = u0 + slope * done;
            let end = if done == 0.0 {
                let e = self.full[r].get_or_insert_with(|| (&self.generators[r] * h).exp());
                let e = e.clone();
                self.apply(&e, s, u, slope)
            } else {
                self.propagate(r, s, left, u, slope)
            };
            if self.p.regime(&end) == r {
                *s = end;
                return;
            }
            let (mut lo, mut hi) = (0.0, left);
            while hi - lo > 1e-15 * h {
                let mid = 0.5 * (lo + hi);
                if self.p.regime(&self.propagate(r, s, mid, u, slope)) == r {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            *s = self.propagate(r, s, hi, u, slope);
            r = self.p.regime(s);
            done += hi;
            self.switches.push(t + done);
        }
    }
}

/// RK4 with fixed steps on the full law, each switch located by bisection on the length of the
/// RK4 step from the step's start (the RK4 solution is a polynomial in it).
struct Rk4 {
    p: Physical,
}

impl Rk4 {
    fn deriv(&self, r: usize, s: &DVector<f64>, u: f64) -> DVector<f64> {
        let n = self.p.n;
        let a = self.p.acceleration(r, s, u);
        let mut d = DVector::zeros(2 * n);
        d.rows_mut(0, n).copy_from(&s.rows(n, n));
        d.rows_mut(n, n).copy_from(&a);
        d
    }

    fn rk4(&self, r: usize, s: &DVector<f64>, h: f64, u0: f64, slope: f64) -> DVector<f64> {
        let k1 = self.deriv(r, s, u0);
        let k2 = self.deriv(r, &(s + &k1 * (h / 2.0)), u0 + slope * h / 2.0);
        let k3 = self.deriv(r, &(s + &k2 * (h / 2.0)), u0 + slope * h / 2.0);
        let k4 = self.deriv(r, &(s + &k3 * h), u0 + slope * h);
        s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
    }

    fn step(&self, s: &mut DVector<f64>, h: f64, u0: f64, u1: f64) {
        let slope = (u1 - u0) / h;
        let mut r = self.p.regime(s);
        let mut done = 0.0;
        for _ in 0..50 {
            let left = h - done;
            let u = u0 + slope * done;
            let end = self.rk4(r, s, left, u, slope);
            if self.p.regime(&end) == r {
                *s = end;
                return;
            }
            let (mut lo, mut hi) = (0.0, left);
            while hi - lo > 1e-15 * h {
                let mid = 0.5 * (lo + hi);
                if self.p.regime(&self.rk4(r, s, mid, u, slope)) == r {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            *s = self.rk4(r, s, hi, u, slope);
            r = self.p.regime(s);
            done += hi;
        }
        panic!("RK4 reference chatters");
    }
}

// ---------------------------------------------------------------- runs

struct Run {
    /// (x, v) at every `sample` seconds.
    samples: Vec<DVector<f64>>,
    switches: Vec<f64>,
    forces: Vec<f64>,
    max_compression: f64,
}

fn state_of(x: &[f64], v: &[f64]) -> DVector<f64> {
    DVector::from_iterator(x.len() * 2, x.iter().chain(v).copied())
}

/// The module's run at step h, sampled every `sample` (a multiple of h) to `stop`.
fn module_run(
    model: &SpineModel,
    law: ContactLaw,
    a: &dyn Fn(f64) -> f64,
    h: f64,
    sample: f64,
    stop: f64,
) -> Run {
    let mut integrator = ContactIntegrator::new(model, law).unwrap();
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    let steps = (stop / h).round() as usize;
    let every = (sample / h).round() as usize;
    let mut run = Run {
        samples: vec![state_of(&x, &v)],
        switches: vec![],
        forces: vec![],
        max_compression: 0.0,
    };
    for k in 0..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let report = integrator
            .advance(&mut x, &mut v, &mut regime, h, a(t0) + G, a(t1) + G)
            .unwrap();
        for s in &report.switch_times[..report.switches] {
            run.switches.push(t0 + s);
        }
        run.forces.push(report.cushion_force);
        run.max_compression = run.max_compression.max(-x[x.len() - 1]);
        if (k + 1) % every == 0 {
            run.samples.push(state_of(&x, &v));
        }
    }
    run
}

fn exp_reference_run(
    model: &SpineModel,
    law: ContactLaw,
    a: &dyn Fn(f64) -> f64,
    h: f64,
    sample: f64,
    stop: f64,
) -> Run {
    let cushion = model.options().cushion.unwrap();
    let mut reference = ExpReference::new(model, Law::of(cushion, law));
    let (x, v, _) = ContactIntegrator::new(model, law)
        .unwrap()
        .initial_state()
        .unwrap();
    let mut s = state_of(&x, &v);
    let steps = (stop / h).round() as usize;
    let every = (sample / h).round() as usize;
    let mut samples = vec![s.clone()];
    for k in 0..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        reference.step(&mut s, t0, h, a(t0) + G, a(t1) + G);
        if (k + 1) % every == 0 {
            samples.push(s.clone());
        }
    }
    Run {
        samples,
        switches: reference.switches,
        forces: vec![],
        max_compression: 0.0,
    }
}

fn rk4_run(
    model: &SpineModel,
    law: ContactLaw,
    a: &dyn Fn(f64) -> f64,
    h: f64,
    stop: f64,
) -> DVector<f64> {
    let cushion = model.options().cushion.unwrap();
    let rk = Rk4 {
        p: Physical::new(model, Law::of(cushion, law)),
    };
    let (x, v, _) = ContactIntegrator::new(model, law)
        .unwrap()
        .initial_state()
        .unwrap();
    let mut s = state_of(&x, &v);
    let steps = (stop / h).round() as usize;
    for k in 0..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        rk.step(&mut s, h, a(t0) + G, a(t1) + G);
    }
    s
}

/// Largest difference of displacements relative to the largest displacement, and of
/// velocities relative to the largest velocity, over the samples.
fn relative_difference(a: &Run, b: &Run) -> f64 {
    let n = a.samples[0].len() / 2;
    let (mut xs, mut vs, mut dx, mut dv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (p, q) in a.samples.iter().zip(&b.samples) {
        for i in 0..n {
            xs = xs.max(q[i].abs());
            vs = vs.max(q[n + i].abs());
            dx = dx.max((p[i] - q[i]).abs());
            dv = dv.max((p[n + i] - q[n + i]).abs());
        }
    }
    assert_eq!(a.samples.len(), b.samples.len());
    (dx / xs).max(dv / vs)
}

fn separation() -> ContactLaw {
    ContactLaw {
        separation: true,
        bottoming: None,
    }
}

fn soft() -> Cushion {
    Cushion {
        stiffness: 20e3,
        damping: 1.5e3,
    }
}

fn full_law() -> ContactLaw {
    ContactLaw {
        separation: true,
        bottoming: Some(Bottoming {
            bottom_out: PLACEHOLDER_BOTTOM_OUT,
            stiffness: PLACEHOLDER_K_BOTTOM,
        }),
    }
}

// ---------------------------------------------------------------- tests

#[test]
fn separation_and_landing_match_the_exponential_reference() {
    let model = model(Cushion::VAN_TOEN_MEAN);
    let a = pulse(&CATAPULT);
    let ours = module_run(&model, separation(), &a, 1e-3, 0.01, 1.0);
    let reference = exp_reference_run(&model, separation(), &a, 2.5e-4, 0.01, 1.0);
    // It leaves the seat during the deceleration and, free of the seat, lands again half a
    // second later.
    assert!(reference.switches.len() >= 2, "{:?}", reference.switches);
    assert!(
        reference.switches[0] > 0.1 && reference.switches[0] < 0.17,
        "{:?}",
        reference.switches
    );
    assert_eq!(ours.switches.len(), reference.switches.len());
    for (s, r) in ours.switches.iter().zip(&reference.switches) {
        assert!((s - r).abs() < 1e-9, "switch at {s} vs {r}");
    }
    let difference = relative_difference(&ours, &reference);
    assert!(difference < 1e-9, "{difference:e}");
    // Airborne means no force, and the force never pulls.
    assert!(ours.forces.iter().all(|&f| f >= 0.0));
    assert!(ours.forces.contains(&0.0));
}

#[test]
fn a_soft_cushion_bottoms_out_at_16_g_as_the_reference() {
    let model = model(soft());
    let points = [(0.0, 0.0), (0.02, 16.0), (0.12, 16.0), (0.14, 0.0)];
    let a = pulse(&points);
    let ours = module_run(&model, full_law(), &a, 1e-3, 0.01, 0.25);
    let reference = exp_reference_run(&model, full_law(), &a, 2.5e-4, 0.01, 0.25);
    assert!(
        ours.max_compression > PLACEHOLDER_BOTTOM_OUT,
        "{}",
        ours.max_compression
    );
    // Bounded by the bottoming stiffness: under 16 g the linear cushion alone would go far past.
    assert!(ours.max_compression < 0.05, "{}", ours.max_compression);
    assert_eq!(ours.switches.len(), reference.switches.len());
    for (s, r) in ours.switches.iter().zip(&reference.switches) {
        assert!((s - r).abs() < 1e-9, "switch at {s} vs {r}");
    }
    let difference = relative_difference(&ours, &reference);
    assert!(difference < 1e-9, "{difference:e}");
    // The load spikes: the peak cushion force is above the linear spring's at bottom_out.
    let peak = ours.forces.iter().cloned().fold(0.0, f64::max);
    assert!(
        peak > soft().stiffness * PLACEHOLDER_BOTTOM_OUT * 2.0,
        "{peak}"
    );
}

#[test]
fn the_exact_contact_step_does_not_depend_on_the_step_size() {
    let model = model(Cushion::VAN_TOEN_MEAN);
    let a = pulse(&CATAPULT);
    let reference = exp_reference_run(&model, full_law(), &a, 2.5e-4, 0.01, 0.5);
    assert!(reference.switches.len() >= 2);
    for h in [5e-3, 2e-3, 1e-3, 1e-4] {
        let ours = module_run(&model, full_law(), &a, h, 0.01, 0.5);
        let difference = relative_difference(&ours, &reference);
        assert!(difference < 1e-9, "h = {h}: {difference:e}");
        assert_eq!(ours.switches.len(), reference.switches.len(), "h = {h}");
    }
}

#[test]
fn rk4_converges_at_fourth_order_toward_the_exact_contact_step() {
    // A tenth of the paper's β: the paper's subject is stiff enough (overdamped modes near
    // 10⁵ s⁻¹) that RK4 is only stable where its error is already at the rounding floor.
    let subject = Subject {
        beta: 2.65e-4,
        ..Subject::paper()
    };
    let options = ModelOptions {
        cushion: Some(Cushion::VAN_TOEN_MEAN),
        gravity: G,
        ..Default::default()
    };
    let model = SpineModel::new(subject, options).unwrap();
    let a = pulse(&CATAPULT);
    // Past the landing (about 0.65 s in), before the bounce that follows it.
    let stop = 0.66;
    let exact = module_run(&model, separation(), &a, 1e-3, stop, stop);
    assert!(exact.switches.len() >= 2, "{:?}", exact.switches);
    let exact = exact.samples.last().unwrap().clone();
    let errors: Vec<f64> = [8e-5, 4e-5, 2e-5]
        .iter()
        .map(|&h| {
            let s = rk4_run(&model, separation(), &a, h, stop);
            (s - &exact).amax() / exact.amax()
        })
        .collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (3.6..4.4).contains(&order),
            "errors {errors:?}, order {order}"
        );
    }
}

#[test]
fn the_cushion_impulse_equals_the_change_of_the_occupants_momentum() {
    // Σ m ẍ = F − α Σ m ẋ − M u on the cushion (relative coordinates; discs are internal, αM
    // ties the bodies to the seat frame), Σ m ẍ = −M u airborne (αM acts within the occupant,
    // against its centre of mass): over a window holding the landing, ∫F = Δp + α∫p (over
    // the time on the cushion) + M∫u.
    let model = model(Cushion::VAN_TOEN_MEAN);
    let alpha = model.subject().alpha;
    let masses = model.masses().to_vec();
    let total: f64 = masses.iter().sum();
    let a = pulse(&CATAPULT);
    let mut integrator = ContactIntegrator::new(&model, separation()).unwrap();
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    let momentum = |v: &[f64]| masses.iter().zip(v).map(|(m, v)| m * v).sum::<f64>();
    // The landing comes about 0.65 s in: to the window's start in steps of 0.1 ms, through
    // the window in steps of 1 µs.
    let (start, stop, coarse, h): (f64, f64, f64, f64) = (0.6, 0.7, 1e-4, 1e-6);
    for k in 0..(start / coarse).round() as usize {
        let (t0, t1) = (k as f64 * coarse, (k + 1) as f64 * coarse);
        integrator
            .advance(&mut x, &mut v, &mut regime, coarse, a(t0) + G, a(t1) + G)
            .unwrap();
    }
    let (mut impulse, mut damping, mut input) = (0.0, 0.0, 0.0);
    let p0 = momentum(&v);
    let (mut f_prev, mut p_prev) = (integrator.cushion_force(&x, &v, regime), p0);
    let mut landings = 0;
    for k in (start / h).round() as usize..(stop / h).round() as usize {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let before = regime;
        let report = integrator
            .advance(&mut x, &mut v, &mut regime, h, a(t0) + G, a(t1) + G)
            .unwrap();
        let p = momentum(&v);
        if before == Regime::Airborne && report.switches > 0 {
            // The landing: the force jumps at the switch; 0 before it, and after it within a
            // microsecond of its end value; the αM term acts from the switch on.
            let s = report.switch_times[0];
            impulse += report.cushion_force * (h - s);
            damping += p * (h - s);
            landings += 1;
        } else {
            impulse += 0.5 * (f_prev + report.cushion_force) * h;
            if before != Regime::Airborne {
                damping += 0.5 * (p_prev + p) * h;
            }
        }
        input += 0.5 * (a(t0) + a(t1) + 2.0 * G) * h;
        f_prev = report.cushion_force;
        p_prev = p;
    }
    assert!(landings >= 1);
    let change = momentum(&v) - p0;
    let balance = change + alpha * damping + total * input;
    let miss = (impulse - balance).abs() / impulse.abs();
    assert!(
        miss < 1e-6,
        "impulse {impulse}, balance {balance}: {miss:e}"
    );
}

#[test]
fn the_contact_integrator_refuses_the_rigid_seat_and_the_linear_cushion() {
    // The contact law needs a cushion to act on; the linear cushion (both options off) is the
    // model's own exact path (`Simulation`), whose outputs `physics_pilot` pins bit for bit.
    let rigid = ContactIntegrator::new(&SpineModel::paper(), separation()).unwrap_err();
    assert!(
        rigid.to_string().contains("needs a model with a cushion"),
        "{rigid}"
    );
    let linear =
        ContactIntegrator::new(&model(Cushion::VAN_TOEN_MEAN), ContactLaw::default()).unwrap_err();
    assert!(linear.to_string().contains("linear cushion"), "{linear}");
}

#[test]
fn separation_that_never_happens_follows_the_linear_cushion() {
    // A pulse that only pushes: the contact path agrees with the linear cushion's to rounding.
    // The integrator's inputs are seat acceleration plus gravity, the simulation's the seat's.
    let model = model(Cushion::VAN_TOEN_MEAN);
    let a = pulse(&[(0.0, 0.0), (0.05, 10.0), (0.2, 10.0)]);
    let mut integrator = ContactIntegrator::new(&model, separation()).unwrap();
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    let mut sim = Simulation::new(model, Solver::Exact).unwrap();
    assert_eq!(regime, Regime::Contact);
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let report = integrator
            .advance(&mut x, &mut v, &mut regime, h, a(t0) + G, a(t1) + G)
            .unwrap();
        assert_eq!(report.switches, 0);
        assert_eq!(regime, Regime::Contact);
        sim.advance(h, a(t0), a(t1)).unwrap();
        let scale = sim.state().x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (p, q) in x.iter().zip(&sim.state().x) {
            worst = worst.max((p - q).abs() / scale);
        }
    }
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn chattering_contact_is_refused_in_bounded_time_with_the_state_unchanged() {
    // Dropped from 5 cm onto a stiff, nearly undamped cushion, a subject without the αM
    // damping to the seat frame: it bounces dozens of times in one second; one step of a second
    // holds more than MAX_SWITCHES switches.
    let cushion = Cushion {
        stiffness: 1e6,
        damping: 20.0,
    };
    let subject = Subject {
        alpha: 0.0,
        beta: 1e-5,
        ..Subject::paper()
    };
    let options = ModelOptions {
        cushion: Some(cushion),
        gravity: G,
        ..Default::default()
    };
    let model = SpineModel::new(subject, options).unwrap();
    let mut integrator = ContactIntegrator::new(&model, separation()).unwrap();
    let (mut x, mut v, _) = integrator.initial_state().unwrap();
    for xi in x.iter_mut() {
        *xi += 0.05;
    }
    let mut regime = integrator.regime_at(&x, &v);
    assert_eq!(regime, Regime::Airborne);
    let (x0, v0) = (x.clone(), v.clone());
    let started = Instant::now();
    let error = integrator
        .advance(&mut x, &mut v, &mut regime, 1.0, G, G)
        .unwrap_err();
    assert!(started.elapsed().as_secs_f64() < 5.0);
    assert!(
        error.to_string().contains(&MAX_SWITCHES.to_string()),
        "{error}"
    );
    assert_eq!((x.as_slice(), v.as_slice()), (x0.as_slice(), v0.as_slice()));
    assert_eq!(regime, Regime::Airborne);
    // In short steps the same drop runs, bouncing.
    let mut bounces = 0;
    for _ in 0..1000 {
        let report = integrator
            .advance(&mut x, &mut v, &mut regime, 1e-3, G, G)
            .unwrap();
        bounces += report.switches;
    }
    assert!(bounces > MAX_SWITCHES, "{bounces}");
}

#[test]
fn model_exchange_indicators_derivatives_and_event_update() {
    let model = model(Cushion::VAN_TOEN_MEAN);
    let law = full_law();
    let integrator = ContactIntegrator::new(&model, law).unwrap();
    let physical = Physical::new(&model, Law::of(Cushion::VAN_TOEN_MEAN, law));
    assert_eq!(integrator.event_indicator_count(), 3);
    let (x, mut v, regime) = integrator.initial_state().unwrap();
    assert_eq!(regime, Regime::Contact);
    let n = x.len();
    // The derivatives of each regime against the reference's physical system.
    v[n - 1] = -0.3;
    v[3] = 0.2;
    let s = state_of(&x, &v);
    for (r, regime) in [Regime::Airborne, Regime::Contact, Regime::Bottomed]
        .into_iter()
        .enumerate()
    {
        let mut out = vec![0.0; n];
        integrator
            .derivatives(&x, &v, regime, 3.0, &mut out)
            .unwrap();
        let expected = physical.acceleration(r, &s, 3.0);
        let scale = expected.amax();
        for i in 0..n {
            assert!(
                (out[i] - expected[i]).abs() <= 1e-12 * scale,
                "{regime:?} {i}"
            );
        }
    }
    // Indicators: δ, the force, δ − bottom_out.
    let mut z = [0.0; 3];
    integrator.event_indicators(&x, &v, &mut z);
    let d = -x[n - 1];
    assert_eq!(z[0], d);
    assert!((z[1] - (180.5e3 * d + 3.13e3 * 0.3)).abs() < 1e-9);
    assert_eq!(z[2], d - PLACEHOLDER_BOTTOM_OUT);
    // Landing: on the boundary δ = 0 moving down into the cushion, the event goes to contact.
    let mut xl = x.clone();
    let mut vl = vec![0.0; n];
    xl[n - 1] = 0.0;
    vl[n - 1] = -1.0;
    assert_eq!(integrator.regime_at(&xl, &vl), Regime::Airborne);
    assert_eq!(
        integrator
            .event_update(&xl, &vl, Regime::Airborne, G)
            .unwrap(),
        Regime::Contact
    );
    // Lifting off through δ = 0 stays airborne.
    vl[n - 1] = 1.0;
    assert_eq!(
        integrator
            .event_update(&xl, &vl, Regime::Contact, G)
            .unwrap(),
        Regime::Airborne
    );
    // Past bottom_out, pressing in: bottomed.
    xl[n - 1] = -0.04;
    vl[n - 1] = -0.5;
    assert_eq!(
        integrator
            .event_update(&xl, &vl, Regime::Contact, G)
            .unwrap(),
        Regime::Bottomed
    );
    assert_eq!(
        integrator.cushion_force(&xl, &vl, Regime::Bottomed),
        180.5e3 * 0.04 + 3.13e3 * 0.5 + 1e6 * (0.04 - PLACEHOLDER_BOTTOM_OUT)
    );
}

/// The seat acceleration (m/s²) of issue 22's reproducer: ±`g_amplitude` g in square halves of
/// `half` s, held over each step, as a Co-Simulation master holds it.
fn square_wave(t: f64, half: f64, g_amplitude: f64) -> f64 {
    // The small offset keeps a step's start on its own half despite rounding of k·h.
    let phase = ((t + 1e-9 * half) / half).floor() as i64;
    let sign = if phase % 2 == 0 { 1.0 } else { -1.0 };
    sign * g_amplitude * 9.80665
}

/// The pelvis displacements and `risk_max` of a run of the core simulation (what both FMUs'
/// Co-Simulation steps call) at steps of `h`, sampled every `sample`.
fn held_input_run(
    law: ContactLaw,
    h: f64,
    half: f64,
    g_amplitude: f64,
    stop: f64,
    sample: f64,
) -> (Vec<Vec<f64>>, f64) {
    let model = SpineModel::new(
        Subject::paper(),
        ModelOptions {
            cushion: Some(Cushion::VAN_TOEN_MEAN),
            contact: law,
            gravity: 9.80665,
            ..Default::default()
        },
    )
    .unwrap();
    let mut sim = Simulation::new(model, Solver::Exact).unwrap();
    let (steps, every) = ((stop / h).round() as usize, (sample / h).round() as usize);
    let mut samples = Vec::new();
    for k in 0..steps {
        let a = square_wave(k as f64 * h, half, g_amplitude);
        sim.advance_continuing_unbounded(h, a, a).unwrap();
        if (k + 1) % every == 0 {
            samples.push(sim.state().x.clone());
        }
    }
    (samples, sim.state().risk_max)
}

/// Issue 22: with a rigid bottoming pan (k_bottom up to 10⁹ N/m, the pelvis then oscillates at
/// 7.7·10³ rad/s, more than a cycle per millisecond) steps of 1 ms with the input held missed
/// the excursions in and out of the bottomed regime between the steps' ends and returned an
/// order-one wrong state under OK. Over the declared range of k_bottom, with bottoming out
/// early and late, two amplitudes and separation on and off, steps of 1 ms and 10 ms give the
/// trajectory of steps of 10 µs to 1e-6 of its peak, and the same risk_max.
#[test]
fn held_input_steps_of_every_length_agree_over_the_whole_bottoming_range() {
    const STOP: f64 = 0.06;
    let mut worst: (f64, String) = (0.0, String::new());
    for separation in [true, false] {
        for k_bottom in [1e6, 1e8, 1e9] {
            for bottom_out in [1e-3, 0.01] {
                for g_amplitude in [10.0, 20.0] {
                    // The square's halves are whole multiples of each step.
                    for (h, half) in [(1e-3, 5e-3), (1e-2, 1e-2)] {
                        let law = ContactLaw {
                            separation,
                            bottoming: Some(Bottoming {
                                bottom_out,
                                stiffness: k_bottom,
                            }),
                        };
                        let (coarse, coarse_risk) =
                            held_input_run(law, h, half, g_amplitude, STOP, 1e-2);
                        let (fine, fine_risk) =
                            held_input_run(law, 1e-5, half, g_amplitude, STOP, 1e-2);
                        let peak = fine.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                        let miss = coarse
                            .iter()
                            .flatten()
                            .zip(fine.iter().flatten())
                            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
                            / peak;
                        let risk_miss = (coarse_risk - fine_risk).abs() / fine_risk;
                        let case = format!(
                            "separation {separation}, k_bottom {k_bottom:e}, bottom_out \
                             {bottom_out}, {g_amplitude} g, h {h}: displacements off by \
                             {miss:.2e} of the peak, risk_max by {risk_miss:.2e}"
                        );
                        if miss.max(risk_miss) > worst.0 {
                            worst = (miss.max(risk_miss), case);
                        }
                    }
                }
            }
        }
    }
    assert!(worst.0 < 1e-6, "{}", worst.1);
}

/// Issue 22 (found by the message tests): a step of 10⁶ s from a state resting bottomed out
/// ran without end, screening some 10⁹ pieces of at most 1 ms. Every step length is refused
/// that needs more than `MAX_SCREENED_PIECES` of them, at once, naming the longest step that
/// is taken, with the state and regime unchanged; and that step itself is taken.
#[test]
fn a_step_too_long_to_screen_is_refused_at_once() {
    let model = model(Cushion::VAN_TOEN_MEAN);
    let law = ContactLaw {
        separation: true,
        bottoming: Some(Bottoming {
            bottom_out: 1e-3,
            stiffness: PLACEHOLDER_K_BOTTOM,
        }),
    };
    let mut integrator = ContactIntegrator::new(&model, law).unwrap();
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    assert_eq!(regime, Regime::Bottomed);
    let (x0, v0) = (x.clone(), v.clone());
    let longest = integrator.longest_step();
    for h in [1e6, 1e3, 2.0 * longest] {
        let error = integrator
            .advance(&mut x, &mut v, &mut regime, h, G, G)
            .unwrap_err();
        let message = error.to_string();
        assert!(
            message.contains("too long for the contact cushion")
                && message.contains(&format!("{longest:?} s")),
            "{message}"
        );
        assert_eq!((&x, &v, regime), (&x0, &v0, Regime::Bottomed));
    }
    integrator
        .advance(&mut x, &mut v, &mut regime, longest, G, G)
        .unwrap();
    assert!(MAX_SCREENED_PIECES as f64 * integrator.fastest_span().min(1e-3) >= longest);
}
