//! Runs `count` repetitions of one operation, for instruction counting under callgrind
//! (`benches/instructions.sh`): `step_cost gemv|exact|newmark COUNT`.

#[path = "../benches/support/step_operations.rs"]
mod step_operations;

use step_operations::StepOperations;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (Some(operation), Some(count)) = (args.get(1), args.get(2).and_then(|c| c.parse().ok()))
    else {
        eprintln!("usage: step_cost gemv|exact|newmark COUNT");
        std::process::exit(2);
    };
    let count: usize = count;
    let mut operations = StepOperations::new();
    let step: fn(&mut StepOperations) = match operation.as_str() {
        "gemv" => StepOperations::dense_product,
        "exact" => StepOperations::exact_step,
        "newmark" => StepOperations::newmark_step,
        other => {
            eprintln!("unknown operation {other}");
            std::process::exit(2);
        }
    };
    for _ in 0..count {
        step(&mut operations);
    }
}
