//! SAE J211 CFC filters measured against the standard's frequency-response corridor.

use spine_ejection::Pulse;
use spine_ejection::filter::{ChannelFrequencyClass, cfc_filter};

/// Gain (dB) of the filter for a sine of `frequency`, measured on the filtered signal away from
/// its ends.
fn measured_gain_db(cfc: ChannelFrequencyClass, frequency: f64, sampling: f64) -> f64 {
    let step = 1.0 / sampling;
    let periods = 40.0_f64.max(frequency * 0.2);
    let n = (periods / frequency * sampling).round() as usize;
    let signal: Vec<f64> = (0..n)
        .map(|k| (std::f64::consts::TAU * frequency * k as f64 * step).sin())
        .collect();
    let filtered = cfc_filter(&signal, step, cfc).unwrap();
    let middle = &filtered[n / 4..3 * n / 4];
    let amplitude = middle.iter().map(|v| v.abs()).fold(0.0, f64::max);
    20.0 * amplitude.log10()
}

#[test]
fn every_class_stays_inside_the_j211_corridor() {
    for cfc in ChannelFrequencyClass::ALL {
        let f_h = cfc.number() as f64;
        let f_n = cfc.corner_frequency();
        let sampling = 20.0 * f_n;
        // Pass band, 0.1 Hz-scaled up to F_H: +0.5 / −1 dB.
        for fraction in [0.01, 0.1, 0.3, 0.6, 1.0] {
            let gain = measured_gain_db(cfc, fraction * f_h, sampling);
            assert!(
                (-1.0..=0.5).contains(&gain),
                "CFC {}: {gain} dB at {} Hz",
                cfc.number(),
                fraction * f_h
            );
        }
        // At F_N the nominal −3 dB, within +0.5 / −4 dB.
        let at_corner = measured_gain_db(cfc, f_n, sampling);
        assert!(
            (-4.0..=0.5).contains(&at_corner),
            "CFC {}: {at_corner} dB at F_N",
            cfc.number()
        );
        assert!(
            (at_corner + 3.0).abs() < 0.6,
            "CFC {}: {at_corner} dB at F_N",
            cfc.number()
        );
        // Beyond F_N the four poles roll off at least 9 dB per octave, down to the stop band.
        let octave_up = measured_gain_db(cfc, 2.0 * f_n, sampling);
        assert!(
            octave_up < at_corner - 9.0,
            "CFC {}: {octave_up} dB at 2 F_N",
            cfc.number()
        );
        let stop = measured_gain_db(cfc, 4.0 * f_n, sampling);
        assert!(
            stop < cfc.stop_band_attenuation_db(),
            "CFC {}: {stop} dB at 4 F_N",
            cfc.number()
        );
    }
}

#[test]
fn the_filter_has_no_phase_lag() {
    // A smooth pulse keeps its peak time through the forward-backward filter.
    let step = 1e-4;
    let times: Vec<f64> = (0..4000).map(|k| k as f64 * step).collect();
    let pulse: Vec<f64> = times
        .iter()
        .map(|t| (-((t - 0.2) / 0.03).powi(2)).exp())
        .collect();
    let filtered = cfc_filter(&pulse, step, ChannelFrequencyClass::Cfc60).unwrap();
    let argmax = |v: &[f64]| (0..v.len()).max_by(|&i, &j| v[i].total_cmp(&v[j])).unwrap();
    assert_eq!(argmax(&filtered), argmax(&pulse));
    assert!((filtered[argmax(&filtered)] - 1.0).abs() < 1e-2);
}

#[test]
fn filtering_removes_noise_from_a_measured_pulse() {
    // The paper's ramp sampled at 10 kHz with 500 Hz vibration superposed.
    let step = 1e-4;
    let time: Vec<f64> = (0..=3000).map(|k| k as f64 * step).collect();
    let clean: Vec<f64> = time
        .iter()
        .map(|&t| if t <= 0.25 { 768.0 * t } else { 0.0 })
        .collect();
    let noisy: Vec<f64> = time
        .iter()
        .zip(&clean)
        .map(|(t, c)| c + 20.0 * (std::f64::consts::TAU * 500.0 * t).sin())
        .collect();
    let filtered = Pulse::table(time.clone(), noisy)
        .unwrap()
        .filtered(ChannelFrequencyClass::Cfc60)
        .unwrap();
    let Pulse::Table { acceleration, .. } = filtered else {
        unreachable!()
    };
    // Away from the drop at t_c, the filtered pulse is the clean ramp within a small fraction.
    for k in (200..2300).step_by(50) {
        assert!(
            (acceleration[k] - clean[k]).abs() < 1.0,
            "t = {}: {} vs {}",
            time[k],
            acceleration[k],
            clean[k]
        );
    }
}

#[test]
fn invalid_filter_requests_are_refused() {
    assert!(ChannelFrequencyClass::from_number(100).is_err());
    assert_eq!(
        ChannelFrequencyClass::from_number(180).unwrap(),
        ChannelFrequencyClass::Cfc180
    );
    let e = cfc_filter(&[0.0; 100], 1e-3, ChannelFrequencyClass::Cfc1000).unwrap_err();
    assert!(e.to_string().contains("sampling frequency"), "{e}");
    assert!(cfc_filter(&[0.0, f64::NAN], 1e-5, ChannelFrequencyClass::Cfc60).is_err());
    let uneven = Pulse::table(vec![0.0, 1e-4, 3e-4], vec![0.0; 3]).unwrap();
    let e = uneven.filtered(ChannelFrequencyClass::Cfc60).unwrap_err();
    assert!(e.to_string().contains("uniform"), "{e}");
    assert!(
        Pulse::ramp(2.0, 0.25)
            .unwrap()
            .filtered(ChannelFrequencyClass::Cfc60)
            .is_err()
    );
}
