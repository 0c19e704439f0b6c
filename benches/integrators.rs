//! Speed of the two integrators on the paper's scenario, against a dense 50×50 matrix–vector
//! product measured in the same run (the yardstick for one exact step).

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{DMatrix, DVector};
use spine_ejection::lti::ExactIntegrator;
use spine_ejection::newmark::{NewmarkIntegrator, NewmarkParameters};
use spine_ejection::{Pulse, Solver, SpineModel, simulate};
use std::hint::black_box;

fn single_steps(c: &mut Criterion) {
    let model = SpineModel::paper();
    let n = model.dof();
    let mut group = c.benchmark_group("one step");

    let matrix = DMatrix::from_fn(2 * n, 2 * n, |i, j| ((i * 7 + j * 3) % 11) as f64 * 0.1);
    let vector = DVector::from_element(2 * n, 0.5);
    let mut product = DVector::zeros(2 * n);
    group.bench_function("dense 50x50 matrix-vector product (baseline)", |b| {
        b.iter(|| product.gemv(1.0, black_box(&matrix), black_box(&vector), 0.0))
    });

    let (a, bvec) = model.state_space();
    let mut exact = ExactIntegrator::new(a, bvec);
    let mut state = DVector::zeros(2 * n);
    group.bench_function("exact", |b| {
        b.iter(|| exact.advance(black_box(&mut state), 1e-3, 100.0, 100.8))
    });

    let mut newmark = NewmarkIntegrator::new(NewmarkParameters::default(), n).unwrap();
    let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
    group.bench_function("newmark", |b| {
        b.iter(|| {
            newmark.advance(
                &model,
                black_box(&mut x),
                black_box(&mut v),
                1e-3,
                100.0,
                100.8,
            )
        })
    });
    group.finish();
}

fn whole_runs(c: &mut Criterion) {
    let pulse = Pulse::ramp(2.0, 0.25).unwrap();
    let mut group = c.benchmark_group("paper scenario to 0.5 s");
    group.sample_size(10);
    for step in [1e-3, 1e-5] {
        for (name, solver) in [("exact", Solver::Exact), ("newmark", Solver::newmark(step))] {
            group.bench_with_input(BenchmarkId::new(name, step), &step, |b, &step| {
                b.iter(|| simulate(SpineModel::paper(), solver, &pulse, 0.5, step).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, single_steps, whole_runs);
criterion_main!(benches);
