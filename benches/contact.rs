//! The contact cushion against today's linear cushion, side by side: one exact step, and whole
//! 0.5 s runs at 1 ms with and without switches.

// criterion_group! defines a `pub fn benches` that cannot carry a doc comment.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use spine_ejection::contact::{Bottoming, ContactIntegrator, ContactLaw};
use spine_ejection::{Cushion, ModelOptions, Simulation, Solver, SpineModel, Subject};

const G: f64 = 9.81;
const H: f64 = 1e-3;

fn model() -> SpineModel {
    let options = ModelOptions {
        cushion: Some(Cushion::VAN_TOEN_MEAN),
        gravity: G,
        ..Default::default()
    };
    SpineModel::new(Subject::paper(), options).unwrap()
}

/// The cushion's published defaults (bottoming out at 30 mm, 1 MN/m beyond).
fn law() -> ContactLaw {
    ContactLaw {
        separation: true,
        bottoming: Some(Bottoming {
            bottom_out: 0.03,
            stiffness: 1e6,
        }),
    }
}

/// Catapult then deceleration (the occupant leaves the seat at 0.135 s and lands at 0.41 s),
/// or a ramp to 4 g held (no switch: neither separation nor bottoming), in m/s².
fn seat(t: f64, decelerate: bool) -> f64 {
    let g0 = 9.80665;
    let low = -3.0;
    if !decelerate {
        return 4.0 * g0 * (t / 0.02).min(1.0);
    }
    g0 * if t < 0.02 {
        12.0 * t / 0.02
    } else if t < 0.1 {
        12.0
    } else if t < 0.11 {
        12.0 + (low - 12.0) * (t - 0.1) / 0.01
    } else if t < 0.16 {
        low
    } else if t < 0.17 {
        low * (1.0 - (t - 0.16) / 0.01)
    } else {
        0.0
    }
}

fn contact_run(integrator: &mut ContactIntegrator, decelerate: bool) -> usize {
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    let mut switches = 0;
    for k in 0..500 {
        let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
        let report = integrator
            .advance(
                &mut x,
                &mut v,
                &mut regime,
                H,
                seat(t0, decelerate) + G,
                seat(t1, decelerate) + G,
            )
            .unwrap();
        switches += report.switches;
    }
    switches
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("cushion, one 1 ms step");
    let mut sim = Simulation::new(model(), Solver::Exact).unwrap();
    sim.advance(H, 0.0, 0.0).unwrap();
    group.bench_function("linear cushion, today's exact step", |b| {
        b.iter(|| sim.advance(H, black_box(0.0), 0.0).unwrap())
    });
    let mut integrator = ContactIntegrator::new(&model(), law()).unwrap();
    let (mut x, mut v, mut regime) = integrator.initial_state().unwrap();
    integrator
        .advance(&mut x, &mut v, &mut regime, H, G, G)
        .unwrap();
    group.bench_function("contact cushion, no switch", |b| {
        b.iter(|| {
            integrator
                .advance(&mut x, &mut v, &mut regime, H, black_box(G), G)
                .unwrap()
        })
    });
    // As the FMU steps: the DRI, the risks' peak and the cushion force with the state.
    let mut contact = Simulation::new(contact_model(), Solver::Exact).unwrap();
    contact.advance(H, 0.0, 0.0).unwrap();
    group.bench_function(
        "contact cushion, no switch, the whole simulation step",
        |b| b.iter(|| contact.advance(H, black_box(0.0), 0.0).unwrap()),
    );
    group.finish();
}

/// [`model`] with the contact law.
fn contact_model() -> SpineModel {
    let options = ModelOptions {
        contact: law(),
        ..*model().options()
    };
    SpineModel::new(Subject::paper(), options).unwrap()
}

fn runs(c: &mut Criterion) {
    let mut group = c.benchmark_group("cushion, 0.5 s at 1 ms, discretisations cached");
    let mut sim = Simulation::new(model(), Solver::Exact).unwrap();
    group.bench_function("linear cushion, today's exact path", |b| {
        b.iter(|| {
            sim.reset();
            for k in 0..500 {
                let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
                sim.advance_continuing(H, seat(t0, true), seat(t1, true))
                    .unwrap();
            }
        })
    });
    let mut integrator = ContactIntegrator::new(&model(), law()).unwrap();
    assert_eq!(contact_run(&mut integrator, false), 0);
    assert!(contact_run(&mut integrator, true) >= 2);
    group.bench_function("contact cushion, no switch", |b| {
        b.iter(|| contact_run(&mut integrator, false))
    });
    group.bench_function("contact cushion, separation and landing", |b| {
        b.iter(|| contact_run(&mut integrator, true))
    });
    group.finish();
    let mut group = c.benchmark_group("cushion, 0.5 s at 1 ms, a new model per run");
    group.sample_size(20);
    group.bench_function("contact cushion, set-up and a run with switches", |b| {
        b.iter(|| {
            let mut integrator = ContactIntegrator::new(&model(), law()).unwrap();
            contact_run(&mut integrator, true)
        })
    });
    group.bench_function("linear cushion, set-up and a run", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(model(), Solver::Exact).unwrap();
            for k in 0..500 {
                let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
                sim.advance_continuing(H, seat(t0, true), seat(t1, true))
                    .unwrap();
            }
        })
    });
    group.finish();
}

criterion_group!(benches, steps, runs);
criterion_main!(benches);
