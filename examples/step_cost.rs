//! Runs `count` repetitions of one operation, for instruction counting under callgrind
//! (`benches/instructions.sh`): `step_cost gemv|exact|newmark COUNT`.

use std::hint::black_box;

use nalgebra::{DMatrix, DVector};
use spine_ejection::SpineModel;
use spine_ejection::lti::ExactIntegrator;
use spine_ejection::newmark::{NewmarkIntegrator, NewmarkParameters};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (Some(operation), Some(count)) = (args.get(1), args.get(2).and_then(|c| c.parse().ok()))
    else {
        eprintln!("usage: step_cost gemv|exact|newmark COUNT");
        std::process::exit(2);
    };
    let count: usize = count;
    let model = SpineModel::paper();
    let n = model.dof();
    match operation.as_str() {
        "gemv" => {
            let matrix = DMatrix::from_fn(2 * n, 2 * n, |i, j| ((i * 7 + j * 3) % 11) as f64 * 0.1);
            let vector = DVector::from_element(2 * n, 0.5);
            let mut product = DVector::zeros(2 * n);
            for _ in 0..count {
                product.gemv(1.0, black_box(&matrix), black_box(&vector), 0.0);
            }
            black_box(product);
        }
        "exact" => {
            let (a, b) = model.state_space();
            let mut integrator = ExactIntegrator::new(a, b);
            let mut state = DVector::zeros(2 * n);
            for _ in 0..count {
                integrator.advance(black_box(&mut state), 1e-3, 100.0, 100.8);
            }
            black_box(state);
        }
        "newmark" => {
            let mut integrator = NewmarkIntegrator::new(NewmarkParameters::default(), n).unwrap();
            let (mut x, mut v) = (vec![0.0; n], vec![0.0; n]);
            for _ in 0..count {
                integrator.advance(
                    &model,
                    black_box(&mut x),
                    black_box(&mut v),
                    1e-3,
                    100.0,
                    100.8,
                );
            }
            black_box((x, v));
        }
        other => {
            eprintln!("unknown operation {other}");
            std::process::exit(2);
        }
    }
}
