//! The non-finite policy: a NaN or ±∞ term is never silently dropped. By default it makes the
//! estimate untrustworthy and stops adaptive runs with a typed error; counting it as zero or
//! skipping it is the caller's explicit choice, and the count is always reported.

use mc_estimate::*;
use mc_rng::Pcg32;

/// x on [0, 1), NaN on [0.9, 1): the integral of the finite part is 0.405, of x 0.5.
fn nan_on_a_tenth(x: f64) -> f64 {
    if x >= 0.9 { f64::NAN } else { x }
}

#[test]
fn by_default_a_non_finite_term_makes_the_estimate_untrustworthy() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, nan_on_a_tenth).unwrap();
    let estimate = estimator.estimate(&mut Pcg32::new(7, 1), 10_000);
    assert!(estimate.non_finite > 500, "{estimate:?}");
    assert_eq!(estimate.non_finite_policy, NonFinitePolicy::Reject);
    assert!(!estimate.is_trustworthy());
    assert!(
        estimate.to_string().contains("not trustworthy"),
        "{estimate}"
    );
    // A clean run is trustworthy.
    let mut clean = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
    assert!(clean.estimate(&mut Pcg32::new(7, 1), 100).is_trustworthy());
}

#[test]
fn adaptive_runs_never_converge_on_non_finite_terms() {
    // Today's code reported convergence on the mean of the finite 90%.
    let mut estimator = UniformInterval::new(0.0f64, 1.0, nan_on_a_tenth).unwrap();
    let rule = StoppingRule::new(0.0, 1e-2).unwrap();
    let result = run_until(&mut estimator, &mut Pcg32::new(3, 3), &rule);
    match result {
        Err(EstimateError::NonFiniteTerms { count, evaluated }) => {
            assert!(count > 0 && count <= evaluated, "{count} of {evaluated}");
        }
        other => panic!("expected NonFiniteTerms, got {other:?}"),
    }
    let replicated = run_replicated_until(
        &mut estimator,
        |r| Pcg32::from_seed_and_index(5, r),
        8,
        &StoppingRule {
            batch_size: 64,
            ..rule
        },
    );
    assert!(
        matches!(replicated, Err(EstimateError::NonFiniteTerms { count, .. }) if count > 0),
        "{replicated:?}"
    );
}

#[test]
fn counting_as_zero_is_unbiased_for_an_integrand_that_is_zero_there() {
    // The integrand is x·1[x < 0.9] where it evaluates; as zeros, ∫ = 0.405.
    let mut estimator = UniformInterval::new(0.0f64, 1.0, nan_on_a_tenth).unwrap();
    let estimate = estimator.estimate_with(
        &mut Pcg32::new(11, 2),
        100_000,
        NonFinitePolicy::CountAsZero,
    );
    assert!(estimate.is_trustworthy());
    assert_eq!(estimate.samples, 100_000);
    assert!(estimate.non_finite > 9_000 && estimate.non_finite < 11_000);
    assert!((estimate.value - 0.405).abs() <= 5.0 * estimate.standard_error());
    assert!(estimate.to_string().contains("counted as 0"), "{estimate}");
    // Skipping estimates the conditional mean E[x | x < 0.9] = 0.45 from the finite terms.
    let skipped = estimator.estimate_with(&mut Pcg32::new(11, 2), 100_000, NonFinitePolicy::Skip);
    assert!(skipped.is_trustworthy());
    assert_eq!(skipped.samples + skipped.non_finite, 100_000);
    assert_eq!(skipped.non_finite, estimate.non_finite);
    assert!((skipped.value - 0.45).abs() <= 5.0 * skipped.standard_error());
    // An adaptive run that opted in converges, and reports the count.
    let rule = StoppingRule {
        non_finite: NonFinitePolicy::CountAsZero,
        ..StoppingRule::new(0.0, 1e-2).unwrap()
    };
    let result = run_until(&mut estimator, &mut Pcg32::new(3, 3), &rule).unwrap();
    assert!(result.converged);
    assert!(result.estimate.non_finite > 0);
    assert!((result.estimate.value - 0.405).abs() <= 5.0 * result.estimate.standard_error());
}

#[test]
fn count_as_zero_matches_pushing_zeros() {
    let mut with_nan = Accumulator::new();
    let mut with_zeros = Accumulator::new();
    let mut rng = Pcg32::new(1, 4);
    for i in 0..1000 {
        let x = rng.uniform::<f64>();
        if i % 7 == 3 {
            with_nan.push(if i % 2 == 0 {
                f64::NAN
            } else {
                f64::NEG_INFINITY
            });
            with_zeros.push(0.0);
        } else {
            with_nan.push(x);
            with_zeros.push(x);
        }
    }
    let as_zero = with_nan.to_estimate_with(NonFinitePolicy::CountAsZero);
    let reference = with_zeros.to_estimate();
    assert_eq!(as_zero.samples, reference.samples);
    assert!((as_zero.value - reference.value).abs() <= 1e-14);
    assert!(
        (as_zero.variance_of_mean - reference.variance_of_mean).abs()
            <= 1e-12 * reference.variance_of_mean
    );
    assert_eq!(as_zero.non_finite, 143);
    // The accumulator itself is unchanged by the policy: merges stay exact.
    let mut merged = Accumulator::new();
    merged.merge(&with_nan);
    assert_eq!(merged.to_estimate(), with_nan.to_estimate());
}

#[test]
fn replicated_reports_non_finite_terms_under_each_policy() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, nan_on_a_tenth).unwrap();
    let source = |r| Pcg32::from_seed_and_index(21, r);
    let rejected = replicated(&mut estimator, source, 16, 1024).unwrap();
    assert!(!rejected.is_trustworthy());
    let as_zero = replicated_with(
        &mut estimator,
        source,
        16,
        1024,
        NonFinitePolicy::CountAsZero,
    )
    .unwrap();
    assert!(as_zero.is_trustworthy());
    assert_eq!(as_zero.non_finite, rejected.non_finite);
    assert!((as_zero.value - 0.405).abs() <= 6.0 * as_zero.standard_error());
}
