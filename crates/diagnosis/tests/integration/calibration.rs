//! Calibration data model: thresholds by the documented rule, depth
//! inversion with its interval, monotonicity and gearbox checks, JSON round
//! trip, and shard split and merge.

use crate::common;

use epicyclic_diagnosis::calibration::{
    Calibration, CalibrationCase, CalibrationPart, CalibrationPlan, CaseIndices, CaseResult,
    GearboxFingerprint, IndexCurve, MergedRuns, SensorDescription, Shard, Trend, merge_parts,
};
use epicyclic_diagnosis::{Condition, DetectionSettings, DiagnosisError};
use epicyclic_gear::TrainTeeth;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

const MM: f64 = 1e-3;

fn fingerprint(ring_teeth: u32) -> GearboxFingerprint {
    GearboxFingerprint {
        train: TrainTeeth::new(28, 36, ring_teeth, 4).unwrap(),
        module_m: 4.5e-3,
        sensor: SensorDescription {
            quantity: "ring tooth-root strain".to_string(),
            location: "root of ring tooth 1".to_string(),
            sampling_rate_hz: common::FS,
        },
    }
}

/// Indices of a case from a model with known trends: sun-fault SNR
/// 2 + 6·d dB, LZ 0.30 + 0.04·d for the sun crack; RMS 1 − 0.08·d for the
/// ring crack (d in mm), with seeded scatter.
fn model_indices(case: &CalibrationCase) -> CaseIndices {
    let mut rng = ChaCha8Rng::seed_from_u64(
        case.seed * 7919 + (case.depth_m * 1e6) as u64 + case.class as u64,
    );
    let unit = Normal::new(0.0, 1.0).unwrap();
    let mut noise = || unit.sample(&mut rng);
    let d = case.depth_m / MM;
    let (sun, ring) = match case.class {
        Condition::Healthy => (0.0, 0.0),
        Condition::SunCrack => (d, 0.0),
        Condition::RingCrack => (0.0, d),
    };
    CaseIndices {
        sun_line_snr_db: 2.0 + 6.0 * sun + 1.0 * noise(),
        lempel_ziv: 0.30 + 0.04 * sun + 0.004 * noise(),
        rms: (1.0 - 0.08 * ring) * (1.0 + 0.005 * noise()),
        mean: 0.5 * (1.0 - 0.08 * ring),
        peak_to_peak: 2.0 * (1.0 - 0.08 * ring) * (1.0 + 0.01 * noise()),
    }
}

fn plan() -> CalibrationPlan {
    let seeds: Vec<u64> = (1..=10).collect();
    CalibrationPlan::grid(
        &[0.0, 0.5 * MM, 1.0 * MM, 2.0 * MM, 3.0 * MM],
        &[300.0, 900.0],
        &seeds,
    )
    .unwrap()
}

fn runs_with(indices: impl Fn(&CalibrationCase) -> CaseIndices) -> MergedRuns {
    let plan = plan();
    let results = plan
        .cases
        .iter()
        .enumerate()
        .map(|(case_id, case)| CaseResult {
            case_id,
            case: *case,
            indices: indices(case),
        })
        .collect();
    MergedRuns {
        fingerprint: fingerprint(100),
        settings: DetectionSettings::default(),
        plan,
        results,
    }
}

/// Hyndman–Fan definition 7, written out for this test.
fn hf7(values: &[f64], p: f64) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * p / 100.0;
    let i = h as usize;
    let j = (i + 1).min(v.len() - 1);
    v[i] + (h - i as f64) * (v[j] - v[i])
}

#[test]
fn thresholds_follow_the_documented_rule() {
    let runs = runs_with(model_indices);
    let cal = Calibration::from_runs(&runs).unwrap();
    let of = |class: Condition, depth: f64| -> Vec<&CaseIndices> {
        runs.results
            .iter()
            .filter(|r| r.case.class == class && r.case.depth_m == depth)
            .map(|r| &r.indices)
            .collect()
    };
    let no_sun: Vec<f64> = runs
        .results
        .iter()
        .filter(|r| r.case.class != Condition::SunCrack)
        .map(|r| r.indices.sun_line_snr_db)
        .collect();
    let tail = hf7(&no_sun, 99.0);
    // The shallowest depth whose 1st percentile clears the no-sun 99th.
    let mut expected = None;
    for depth in [0.5 * MM, 1.0 * MM, 2.0 * MM, 3.0 * MM] {
        let p1 = hf7(
            &of(Condition::SunCrack, depth)
                .iter()
                .map(|i| i.sun_line_snr_db)
                .collect::<Vec<_>>(),
            1.0,
        );
        if p1 > tail {
            expected = Some((0.5 * (p1 + tail), depth));
            break;
        }
    }
    let (threshold, depth) = expected.unwrap();
    assert!((cal.thresholds.sun_line_snr_db - threshold).abs() < 1e-12);
    assert_eq!(cal.sun_detectable_depth_m, Some(depth));
    let healthy = of(Condition::Healthy, 0.0);
    let baseline_rms = healthy.iter().map(|i| i.rms).sum::<f64>() / healthy.len() as f64;
    assert!((cal.baseline.rms - baseline_rms).abs() < 1e-15);
    let healthy_p1 = hf7(
        &healthy
            .iter()
            .map(|i| i.rms / baseline_rms)
            .collect::<Vec<_>>(),
        1.0,
    );
    let mut expected = None;
    for depth in [0.5 * MM, 1.0 * MM, 2.0 * MM, 3.0 * MM] {
        let p99 = hf7(
            &of(Condition::RingCrack, depth)
                .iter()
                .map(|i| i.rms / baseline_rms)
                .collect::<Vec<_>>(),
            99.0,
        );
        if p99 < healthy_p1 {
            expected = Some((0.5 * (p99 + healthy_p1), depth));
            break;
        }
    }
    let (threshold, depth) = expected.unwrap();
    assert!((cal.thresholds.ring_ratio - threshold).abs() < 1e-12);
    assert_eq!(cal.ring_detectable_depth_m, depth);
    assert_eq!(cal.speed_range_rpm, [300.0, 900.0]);
    assert_eq!(cal.runs, runs.results.len());
    // 20 healthy runs (2 speeds × 10 seeds), 4 depths × 2 classes × 20.
    assert_eq!(cal.runs, 20 + 4 * 2 * 20);
}

#[test]
fn depth_inversion_recovers_a_known_depth_inside_its_interval() {
    let cal = Calibration::from_runs(&runs_with(model_indices)).unwrap();
    for depth_mm in [0.7, 1.5, 2.5] {
        let lz = 0.30 + 0.04 * depth_mm;
        let e = cal
            .sun_lempel_ziv
            .as_ref()
            .unwrap()
            .estimate_depth(lz)
            .unwrap();
        assert!((e.depth_m / MM - depth_mm).abs() < 0.1, "{depth_mm}: {e:?}");
        assert!(
            e.interval_m[0] <= depth_mm * MM && depth_mm * MM <= e.interval_m[1],
            "{e:?}"
        );
        assert!(e.within_calibrated_range);
        let ratio = 1.0 - 0.08 * depth_mm;
        let e = cal.ring_curve.estimate_depth(ratio).unwrap();
        assert!((e.depth_m / MM - depth_mm).abs() < 0.1, "{depth_mm}: {e:?}");
        assert!(
            e.interval_m[0] <= depth_mm * MM && depth_mm * MM <= e.interval_m[1],
            "{e:?}"
        );
    }
    let beyond = cal
        .sun_lempel_ziv
        .as_ref()
        .unwrap()
        .estimate_depth(0.9)
        .unwrap();
    assert!(!beyond.within_calibrated_range);
    assert_eq!(beyond.depth_m, 3.0 * MM);
}

#[test]
fn exact_curve_inverts_exactly() {
    // Index = 1 + d² (m → mm), one run per depth: linear interpolation
    // between the points (1 mm, 2) and (2 mm, 5) gives d = 1 + (3.5−2)/3.
    let groups = vec![
        (0.0, vec![1.0]),
        (1.0 * MM, vec![2.0]),
        (2.0 * MM, vec![5.0]),
    ];
    let curve = IndexCurve::from_groups("test", Trend::Increasing, groups).unwrap();
    let e = curve.estimate_depth(3.5).unwrap();
    assert!((e.depth_m - 1.5 * MM).abs() < 1e-15);
    assert_eq!(e.interval_m, [e.depth_m, e.depth_m]);
}

#[test]
fn non_monotone_curve_is_refused() {
    let runs = runs_with(|case| {
        let mut i = model_indices(case);
        if case.class == Condition::SunCrack && case.depth_m == 2.0 * MM {
            i.lempel_ziv = 0.25;
        }
        i
    });
    let err = Calibration::from_runs(&runs).unwrap_err();
    assert!(
        matches!(err, DiagnosisError::NonMonotoneCurve { ref curve, .. } if curve == "lempel_ziv"),
        "{err}"
    );
    assert!(err.to_string().contains("strictly increasing"), "{err}");
    let groups = vec![
        (0.0, vec![1.0]),
        (1.0 * MM, vec![0.9]),
        (2.0 * MM, vec![0.95]),
    ];
    assert!(IndexCurve::from_groups("rms_ratio", Trend::Decreasing, groups).is_err());
}

#[test]
fn inseparable_runs_are_refused() {
    let runs = runs_with(|case| CaseIndices {
        sun_line_snr_db: 2.0,
        ..model_indices(case)
    });
    let err = Calibration::from_runs(&runs).unwrap_err();
    assert!(matches!(err, DiagnosisError::NotSeparable { .. }), "{err}");
    assert!(err.to_string().contains("sun_crack"), "{err}");
}

#[test]
fn calibration_for_another_gearbox_is_rejected() {
    let mut runs = runs_with(model_indices);
    runs.fingerprint = fingerprint(99);
    let cal = Calibration::from_runs(&runs).unwrap();
    let err = cal.check_applicable(&fingerprint(100), 600.0).unwrap_err();
    assert_eq!(
        err,
        DiagnosisError::GearboxMismatch {
            field: "ring_teeth".to_string(),
            calibration: "99".to_string(),
            actual: "100".to_string()
        }
    );
    assert!(err.to_string().contains("another gearbox"), "{err}");
    let signal = common::noisy(common::HEALTHY, 2.0, common::noise_std_20db(), 1);
    assert!(matches!(
        cal.diagnose(&signal, &fingerprint(100), 600.0),
        Err(DiagnosisError::GearboxMismatch { .. })
    ));
    let own = fingerprint(99);
    assert!(cal.check_applicable(&own, 600.0).is_ok());
    // another gauge and another rate on the same gearbox are told apart from
    // another gearbox (they used to read "another gearbox" too)
    let mut other_gauge = fingerprint(99);
    other_gauge.sensor.location = "root of ring tooth 5".to_string();
    let err = cal.check_applicable(&other_gauge, 600.0).unwrap_err();
    assert!(
        matches!(err, DiagnosisError::SensorMismatch { .. })
            && err.to_string().contains("another sensor")
            && err.to_string().contains("ring tooth 5")
            && !err.to_string().contains("another gearbox"),
        "{err}"
    );
    let mut other_rate = fingerprint(99);
    other_rate.sensor.sampling_rate_hz = 8750.0;
    let err = cal.check_applicable(&other_rate, 600.0).unwrap_err();
    assert_eq!(
        err,
        DiagnosisError::SamplingRateMismatch {
            calibration_hz: common::FS,
            actual_hz: 8750.0
        }
    );
    assert!(err.to_string().contains("resample"), "{err}");
    let err = cal.check_applicable(&own, 1200.0).unwrap_err();
    assert!(
        matches!(err, DiagnosisError::SpeedOutsideCalibration { .. }),
        "{err}"
    );
}

#[test]
fn json_round_trip_and_validation_on_load() {
    let cal = Calibration::from_runs(&runs_with(model_indices)).unwrap();
    let text = cal.to_json().unwrap();
    assert_eq!(Calibration::from_json(&text).unwrap(), cal);
    let mut tampered = cal.clone();
    tampered.ring_curve.points[2].mean = 2.0;
    let err = Calibration::from_json(&tampered.to_json().unwrap()).unwrap_err();
    assert!(
        matches!(err, DiagnosisError::NonMonotoneCurve { .. }),
        "{err}"
    );
    let mut old = cal.clone();
    old.format_version = 0;
    let err = Calibration::from_json(&old.to_json().unwrap()).unwrap_err();
    assert!(err.to_string().contains("format_version"), "{err}");
    let err = Calibration::from_json("{ not json").unwrap_err();
    assert!(matches!(err, DiagnosisError::Json { .. }), "{err}");
    // a healthy mean of 0 (or a subnormal one) made every mean ratio NaN
    // or infinite at diagnosis time, with an error that did not name it
    for mean in [0.0, 5e-324, f64::NAN] {
        let mut zero_mean = cal.clone();
        zero_mean.baseline.mean = mean;
        let err = zero_mean.validate().unwrap_err();
        assert!(err.to_string().contains("baseline.mean"), "{mean}: {err}");
    }
}

fn parts(count: usize, runs: &MergedRuns) -> Vec<CalibrationPart> {
    (1..=count)
        .map(|k| {
            let shard = Shard::new(k, count).unwrap();
            let results = runs
                .plan
                .shard_cases(shard)
                .into_iter()
                .map(|(id, _)| runs.results[id])
                .collect();
            CalibrationPart {
                fingerprint: runs.fingerprint.clone(),
                settings: runs.settings,
                plan: runs.plan.clone(),
                shard,
                results,
            }
        })
        .collect()
}

#[test]
fn merge_of_all_parts_gives_the_unsharded_runs() {
    let runs = runs_with(model_indices);
    let mut all = parts(7, &runs);
    all.reverse();
    let through_json: Vec<CalibrationPart> = all
        .iter()
        .map(|p| CalibrationPart::from_json(&p.to_json().unwrap()).unwrap())
        .collect();
    let merged = merge_parts(&through_json).unwrap();
    assert_eq!(merged, runs);
    assert_eq!(
        Calibration::from_runs(&merged).unwrap(),
        Calibration::from_runs(&runs).unwrap()
    );
}

#[test]
fn merge_refuses_overlap_missing_and_foreign_parts() {
    let runs = runs_with(model_indices);
    let all = parts(4, &runs);
    let err = merge_parts(&all[..3]).unwrap_err();
    assert!(
        err.to_string().contains("missing case(s) 3, 7, 11"),
        "{err}"
    );
    let mut doubled = all.clone();
    doubled.push(all[1].clone());
    let err = merge_parts(&doubled).unwrap_err();
    assert!(err.to_string().contains("overlapping"), "{err}");
    let mut foreign = all.clone();
    foreign[2].fingerprint = fingerprint(99);
    let err = merge_parts(&foreign).unwrap_err();
    assert!(
        matches!(err, DiagnosisError::GearboxMismatch { .. }),
        "{err}"
    );
    let mut other_plan = all.clone();
    other_plan[3].plan.cases.pop();
    let err = merge_parts(&other_plan).unwrap_err();
    assert!(err.to_string().contains("another sweep"), "{err}");
    let mut forged = all.clone();
    forged[0].results[0].case.seed = 999;
    let err = merge_parts(&forged).unwrap_err();
    assert!(err.to_string().contains("not the plan's case"), "{err}");
    assert!(merge_parts(&[]).is_err());
}

#[test]
fn shard_text_and_grid_inputs_are_checked() {
    assert_eq!(Shard::parse("3/8").unwrap(), Shard::new(3, 8).unwrap());
    assert_eq!(Shard::parse(" 2 / 2 ").unwrap().to_string(), "2/2");
    for bad in ["0/4", "5/4", "1/0", "a/b", "3", "-1/4"] {
        let err = Shard::parse(bad).unwrap_err();
        assert!(err.to_string().contains("shard"), "{bad}: {err}");
    }
    assert!(CalibrationPlan::grid(&[0.0], &[600.0], &[1]).is_err());
    assert!(CalibrationPlan::grid(&[-1.0], &[600.0], &[1]).is_err());
    assert!(CalibrationPlan::grid(&[1e-3], &[0.0], &[1]).is_err());
    assert!(CalibrationPlan::grid(&[1e-3], &[600.0], &[1, 1]).is_err());
    let plan = CalibrationPlan::grid(&[0.0, 1e-3, 2e-3], &[600.0], &[1, 2]).unwrap();
    assert_eq!(plan.cases.len(), 2 * (1 + 2 * 2));
}

proptest! {
    #[test]
    fn shards_partition_the_plan(cases in 1usize..200, count in 1usize..20) {
        let plan = CalibrationPlan {
            cases: (0..cases)
                .map(|i| CalibrationCase {
                    class: Condition::Healthy,
                    depth_m: 0.0,
                    speed_rpm: 600.0,
                    seed: i as u64,
                })
                .collect(),
        };
        let mut seen = vec![0usize; cases];
        let mut sizes = Vec::new();
        for k in 1..=count {
            let part = plan.shard_cases(Shard::new(k, count).unwrap());
            sizes.push(part.len());
            for (id, case) in part {
                prop_assert_eq!(case, plan.cases[id]);
                seen[id] += 1;
            }
            // Deterministic: the same shard twice is the same list.
            prop_assert_eq!(plan.shard_cases(Shard::new(k, count).unwrap()).len(), *sizes.last().unwrap());
        }
        prop_assert!(seen.iter().all(|&s| s == 1));
        // Balanced: shard sizes differ by at most one.
        prop_assert!(sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1);
    }
}
