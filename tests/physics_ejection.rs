//! Safe ejection parameters: the critical-time equation and the ramp pulse.

use spine_ejection::ejection::{Ejection, ramp_rate, solve_z, z_minus_log1p};
use spine_ejection::pulse::{AccelerationUnit, Pulse};

#[test]
fn critical_time_solves_its_equation_over_a_grid() {
    for &tail_distance in &[0.01, 1.0, 5.0, 10.0, 15.0, 30.0, 1e3] {
        for &speed in &[1.0, 50.0, 150.0, 300.0, 600.0] {
            for &mass in &[0.5, 80.0, 100.0, 250.0, 1e4] {
                let ejection = Ejection {
                    mass,
                    ..Ejection::new(tail_distance, speed)
                };
                let b = ejection.drag_constant().unwrap();
                let t_c = ejection.critical_time().unwrap();
                let z = b * speed * t_c;
                let c = b * tail_distance;
                let residual = (z_minus_log1p(z) - c).abs() / c;
                assert!(
                    residual < 1e-13,
                    "L={tail_distance} V={speed} m={mass}: {residual:e}"
                );
                // Distance fallen back by t_c, from the velocity law v = V/(1 + bVt).
                let fallen = speed * t_c - (b * speed * t_c).ln_1p() / b;
                assert!((fallen - tail_distance).abs() / tail_distance < 1e-9);
            }
        }
    }
}

#[test]
fn small_z_follows_constant_deceleration() {
    // bL → 0: Z ≈ √(2bL)(1 + √(2bL)/3), t_c → √(2L/b)/V (the drag barely changes V).
    for c in [1e-16, 1e-12, 1e-8, 1e-5] {
        let z = solve_z(c).unwrap();
        let leading = (2.0 * c).sqrt();
        let expected = leading * (1.0 + leading / 3.0);
        assert!(
            (z - expected).abs() / z < 1e-4 * leading.max(1e-12).sqrt() + 1e-12,
            "c={c}: {z}"
        );
    }
    let ejection = Ejection::new(1e-6, 200.0);
    let b = ejection.drag_constant().unwrap();
    let t_c = ejection.critical_time().unwrap();
    let constant_deceleration = (2.0 * 1e-6 / b).sqrt() / 200.0;
    assert!((t_c - constant_deceleration).abs() / t_c < 1e-3);
}

#[test]
fn large_z_grows_like_bl() {
    for c in [1e2, 1e6, 1e12] {
        let z = solve_z(c).unwrap();
        assert!((z - c - (1.0 + z).ln()).abs() / z < 1e-14, "c={c}: {z}");
    }
}

#[test]
fn papers_choice_of_a_quarter_second() {
    // With the default ejected mass, 10–15 m at 300 m/s spans the paper's t_c = 0.25 s.
    let short = Ejection::new(10.0, 300.0).critical_time().unwrap();
    let long = Ejection::new(15.0, 300.0).critical_time().unwrap();
    assert!(short < 0.25 && 0.25 < long && long < 0.3, "{short} {long}");
    // The default scenario's ramp: 19.6 g peak, 78 g/s onset.
    let k0 = ramp_rate(2.0, 0.25).unwrap();
    assert_eq!(k0, 768.0);
    let pulse = Pulse::ramp(2.0, 0.25).unwrap();
    assert!((pulse.left_value(0.25) / 9.80665 - 19.58).abs() < 0.01);
    assert_eq!(pulse.right_value(0.25), 0.0);
    // The ramp really lifts the seat by H at t_c: ∫∫ k0 t = k0 t³/6.
    assert!((k0 * 0.25f64.powi(3) / 6.0 - 2.0).abs() < 1e-12);
}

#[test]
fn invalid_ejection_inputs_are_errors_not_nan() {
    let bad = [
        Ejection::new(0.0, 300.0),
        Ejection::new(-5.0, 300.0),
        Ejection::new(10.0, 0.0),
        Ejection::new(f64::NAN, 300.0),
        Ejection::new(10.0, f64::INFINITY),
        Ejection {
            mass: 0.0,
            ..Ejection::new(10.0, 300.0)
        },
        Ejection {
            air_density: -1.0,
            ..Ejection::new(10.0, 300.0)
        },
    ];
    for ejection in bad {
        assert!(ejection.critical_time().is_err(), "{ejection:?}");
    }
    assert!(solve_z(0.0).is_err() && solve_z(f64::NAN).is_err());
    assert!(ramp_rate(0.0, 0.25).is_err() && ramp_rate(2.0, 0.0).is_err());
}

#[test]
fn pulse_csv_is_read_and_interpolated() {
    let dir = std::env::temp_dir().join(format!("spine-pulse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("pulse.csv");
    std::fs::write(
        &path,
        "time,acceleration\n# a triangle\n0.0,0\n0.1,10\n0.2,0\n",
    )
    .unwrap();
    let pulse = Pulse::from_csv(&path, AccelerationUnit::StandardGravity).unwrap();
    assert!((pulse.left_value(0.05) - 5.0 * 9.80665).abs() < 1e-12);
    assert!((pulse.right_value(0.15) - 5.0 * 9.80665).abs() < 1e-12);
    assert_eq!(pulse.left_value(0.3), 0.0);
    assert_eq!(pulse.breakpoints(), vec![0.0, 0.1, 0.2]);
    let in_si = Pulse::from_csv(&path, AccelerationUnit::MetresPerSecondSquared).unwrap();
    assert!((in_si.left_value(0.1) - 10.0).abs() < 1e-12);

    std::fs::write(&path, "time,acceleration\n0.0,0\n0.1,ten\n").unwrap();
    let e = Pulse::from_csv(&path, AccelerationUnit::StandardGravity)
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 3") && e.contains("`ten`"), "{e}");
    std::fs::write(&path, "time,acceleration\n0.0,0\n0.1\n").unwrap();
    assert!(Pulse::from_csv(&path, AccelerationUnit::StandardGravity).is_err());
    let e =
        Pulse::from_csv(&dir.join("missing.csv"), AccelerationUnit::StandardGravity).unwrap_err();
    assert!(e.to_string().contains("cannot read pulse file"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
