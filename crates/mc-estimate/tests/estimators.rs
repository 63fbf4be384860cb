//! Exact answers, unbiasedness within 5σ, zero variance where the maths says so,
//! merge invariance, and the torture cases of shared/REFERENCE.md.
//!
//! (Over 600 lines: one exact-answer test per estimator, in both precisions; each is short.)

use mc_core::Float;
use mc_estimate::*;
use mc_rng::Pcg32;

const PI: f64 = core::f64::consts::PI;

fn within_5_sigma(estimate: &Estimate, truth: f64) -> bool {
    (estimate.value - truth).abs() <= 5.0 * estimate.standard_error()
}

fn basic_estimators<F: Float>() {
    let mut rng = Pcg32::new(11, F::MANTISSA_DIGITS as u64);
    // ∫₁³ x³ dx = 20.
    let estimate = UniformInterval::new(F::ONE, F::from_f64(3.0), |x: F| x * x * x)
        .unwrap()
        .estimate(&mut rng, 200_000);
    assert!(within_5_sigma(&estimate, 20.0), "{} {estimate:?}", F::NAME);
    // ∫ over [−1,1]×[0,2]×[0,1] of x² + y z = 2·2·1·(1/3)... = (2/3)·2·1 + 2·(2·1)·1·(1/2) = 4/3 + 2.
    let estimate = UniformBox::new(
        [-F::ONE, F::ZERO, F::ZERO],
        [F::ONE, F::TWO, F::ONE],
        |p: &[F; 3]| p[0] * p[0] + p[1] * p[2],
    )
    .unwrap()
    .estimate(&mut rng, 200_000);
    assert!(
        within_5_sigma(&estimate, 4.0 / 3.0 + 2.0),
        "{} {estimate:?}",
        F::NAME
    );
}

#[test]
fn basic_estimators_are_unbiased_f32() {
    basic_estimators::<f32>();
}

#[test]
fn basic_estimators_are_unbiased_f64() {
    basic_estimators::<f64>();
}

#[test]
fn point_interval_costs_no_integrand_call() {
    let mut calls = 0;
    let estimate = UniformInterval::new(2.0f64, 2.0, |x| {
        calls += 1;
        x
    })
    .unwrap()
    .estimate(&mut Pcg32::new(1, 1), 100);
    assert_eq!(calls, 0);
    assert_eq!(estimate.value, 0.0);
    assert_eq!(estimate.standard_error(), 0.0);
}

#[test]
fn bad_domains_are_typed_errors() {
    let f = |x: f64| x;
    assert_eq!(
        UniformInterval::new(1.0, 0.0, f).err(),
        Some(EstimateError::InvertedDomain {
            dimension: 0,
            lower: 1.0,
            upper: 0.0
        })
    );
    assert!(matches!(
        UniformInterval::new(f64::NAN, 0.0, f).err(),
        Some(EstimateError::NonFiniteDomain { dimension: 0, lower, upper: 0.0 }) if lower.is_nan()
    ));
    assert_eq!(
        UniformInterval::new(-f64::MAX, f64::MAX, f).err(),
        Some(EstimateError::NonFiniteDomain {
            dimension: 0,
            lower: -f64::MAX,
            upper: f64::MAX
        })
    );
    assert_eq!(
        UniformBox::new([0.0, 0.0], [1.0, -1.0], |_: &[f64; 2]| 1.0).err(),
        Some(EstimateError::InvertedDomain {
            dimension: 1,
            lower: 0.0,
            upper: -1.0
        })
    );
    assert_eq!(
        UniformBox::new([0.0, 0.0], [1e200, 1e200], |_: &[f64; 2]| 1.0).err(),
        Some(EstimateError::VolumeOverflow {
            volume: f64::INFINITY
        })
    );
    assert_eq!(
        UniformBox::new([0.0f32; 0], [], |_: &[f32; 0]| 1.0).err(),
        Some(EstimateError::ZeroCount { what: "dimensions" })
    );
    assert_eq!(
        StratifiedInterval::new(0.0, 1.0, 4, 1, f).err(),
        Some(EstimateError::TooFewSamplesPerStratum {
            samples_per_stratum: 1
        })
    );
    assert!(StratifiedInterval::new(0.0, 1.0, 0, 2, f).is_err());
    assert!(matches!(
        ControlVariate::new(0.0, 1.0, f, f, f64::INFINITY).err(),
        Some(EstimateError::NonFiniteControlMean { mean }) if mean == f64::INFINITY
    ));
    assert_eq!(
        StoppingRule::new(0.0, 0.0).err(),
        Some(EstimateError::InvalidTolerance {
            absolute: 0.0,
            relative: 0.0
        })
    );
    assert!(matches!(
        StoppingRule::new(f64::NAN, 0.1).err(),
        Some(EstimateError::InvalidTolerance { absolute, relative: 0.1 }) if absolute.is_nan()
    ));
    assert!(StoppingRule::new(-1.0, 0.1).is_err());
    assert!(matches!(
        SphereLight::new(glam::DVec3::new(0.0, 0.0, 2.0), 0.25).err(),
        Some(EstimateError::InvalidLightParameter {
            name: "direction",
            value: 2.0,
            ..
        })
    ));
    assert!(matches!(
        SphereLight::new(glam::DVec3::Z, 0.0).err(),
        Some(EstimateError::InvalidLightParameter {
            name: "sin_squared_angular_radius",
            value: 0.0,
            ..
        })
    ));
    assert!(matches!(
        SphereLight::new(glam::DVec3::Z, f64::NAN).err(),
        Some(EstimateError::InvalidLightParameter { name: "sin_squared_angular_radius", value, .. }) if value.is_nan()
    ));
    let estimate = Accumulator::new().to_estimate();
    assert_eq!(
        estimate.confidence_interval(1.0).err(),
        Some(EstimateError::InvalidConfidenceLevel { level: 1.0 })
    );
    assert!(matches!(
        estimate.confidence_interval(f64::NAN).err(),
        Some(EstimateError::InvalidConfidenceLevel { level }) if level.is_nan()
    ));
}

/// Every message names the offending value and the valid range.
#[test]
fn error_messages_carry_the_value_and_the_valid_range() {
    let cases = [
        (
            StratifiedInterval::new(0.0, 1.0, 4, 1, |x: f64| x)
                .err()
                .unwrap(),
            "`samples_per_stratum` = 1: stratified error estimates need at least 2",
        ),
        (
            StoppingRule::new(-1.0, 0.1).err().unwrap(),
            "tolerances absolute = -1, relative = 0.1: both must be >= 0 (not NaN) and not both 0",
        ),
        (
            Accumulator::new()
                .to_estimate()
                .confidence_interval(1.5)
                .err()
                .unwrap(),
            "confidence level 1.5: must lie in (0, 1)",
        ),
        (
            UniformInterval::new(2.0, 1.0, |x: f64| x).err().unwrap(),
            "domain [2, 1] in dimension 0 is inverted: lower must be <= upper",
        ),
        (
            SphereLight::new(glam::DVec3::Z, 1.5).err().unwrap(),
            "light parameter `sin_squared_angular_radius` = 1.5: must be in (0, 1] (sin² of an angular radius in (0°, 90°]) and give a cone that is not empty in this precision",
        ),
    ];
    for (error, message) in cases {
        assert_eq!(error.to_string(), message);
    }
}

/// A uniform environment of radiance L: E = πL. Cosine sampling has zero variance and must
/// report σ̂ = 0 exactly; uniform-hemisphere sampling has per-sample variance π²L²/3.
fn uniform_environment<F: Float>() {
    let radiance = 1.5;
    let mut rng = Pcg32::new(3, 3);
    let mut cosine = DirectLighting::new(LightingStrategy::CosineHemisphere, |_w: F::Vec3| {
        F::from_f64(radiance)
    });
    let estimate = cosine.estimate(&mut rng, 10_000);
    assert_eq!(estimate.value, PI * radiance);
    assert_eq!(estimate.standard_error(), 0.0);

    let mut uniform = DirectLighting::new(LightingStrategy::UniformHemisphere, |_w: F::Vec3| {
        F::from_f64(radiance)
    });
    let mut accumulator = Accumulator::new();
    uniform.accumulate(&mut rng, 0, 400_000, &mut accumulator);
    let estimate = accumulator.to_estimate();
    assert!(within_5_sigma(&estimate, PI * radiance), "{estimate:?}");
    let expected_variance = PI * PI * radiance * radiance / 3.0;
    // The sample variance of 4·10⁵ terms of a bounded variable: relative σ ≈ √(κ−1)/√n ≈ 0.0014.
    assert!((accumulator.sample_variance() / expected_variance - 1.0).abs() <= 0.01);
}

#[test]
fn uniform_environment_f32() {
    uniform_environment::<f32>();
}

#[test]
fn uniform_environment_f64() {
    uniform_environment::<f64>();
}

/// A sphere light of radiance 1 and angular radius 30° on the normal: E = π sin²α = π/4.
/// Per-sample variances from shared/REFERENCE.md: 3.9953 uniform, 1.8506 cosine, 0.00106 cone.
fn sphere_light<F: Float>() {
    let cos_alpha = F::from_f64(30f64.to_radians().cos());
    let radiance = move |w: F::Vec3| {
        if mc_core::Vector3::z(w) >= cos_alpha {
            F::ONE
        } else {
            F::ZERO
        }
    };
    let light = SphereLight::new(
        <F::Vec3 as mc_core::Vector3<F>>::new(F::ZERO, F::ZERO, F::ONE),
        F::from_f64(0.25),
    )
    .unwrap();
    let truth = PI / 4.0;
    let n = 200_000;
    for (strategy, variance) in [
        (LightingStrategy::UniformHemisphere, Some(3.9953)),
        (LightingStrategy::CosineHemisphere, Some(1.8506)),
        (LightingStrategy::LightCone(light), Some(0.00106)),
        (
            LightingStrategy::MultipleImportance(light, MisHeuristic::Balance),
            None,
        ),
        (
            LightingStrategy::MultipleImportance(light, MisHeuristic::Power),
            None,
        ),
    ] {
        let mut accumulator = Accumulator::new();
        let mut rng = Pcg32::new(77, 1);
        DirectLighting::new(strategy, radiance).accumulate(&mut rng, 0, n, &mut accumulator);
        let estimate = accumulator.to_estimate();
        assert!(
            within_5_sigma(&estimate, truth),
            "{} {strategy:?}: {estimate:?}",
            F::NAME
        );
        if let Some(variance) = variance {
            let ratio = accumulator.sample_variance() / variance;
            assert!(
                (ratio - 1.0).abs() <= 0.05,
                "{} {strategy:?}: variance ratio {ratio}",
                F::NAME
            );
        }
    }
}

#[test]
fn sphere_light_f32() {
    sphere_light::<f32>();
}

#[test]
fn sphere_light_f64() {
    sphere_light::<f64>();
}

#[test]
fn lighting_never_passes_directions_below_the_horizon() {
    // A light straddling the horizon: cone samples below it must not reach L.
    let light = SphereLight::new(glam::DVec3::X, 0.5).unwrap();
    for strategy in [
        LightingStrategy::UniformHemisphere,
        LightingStrategy::CosineHemisphere,
        LightingStrategy::LightCone(light),
        LightingStrategy::MultipleImportance(light, MisHeuristic::Power),
    ] {
        let radiance = |w: glam::DVec3| {
            assert!(w.z > 0.0, "{w:?} passed to L");
            1.0
        };
        let _ = DirectLighting::new(strategy, radiance).estimate(&mut Pcg32::new(1, 2), 20_000);
    }
}

#[test]
fn mis_heuristics_are_defined_everywhere() {
    assert_eq!(balance_heuristic(1.0f64, 0.0, 1.0, 0.0), 0.0);
    assert_eq!(power_heuristic(1.0f64, 0.0, 1.0, 0.0), 0.0);
    assert_eq!(power_heuristic(1.0f32, f32::MAX, 1.0, 1.0), 1.0);
    assert_eq!(power_heuristic(1.0f32, f32::INFINITY, 1.0, 1.0), 1.0);
    assert_eq!(power_heuristic(1.0f32, 1.0, 1.0, f32::MAX), 0.0);
    assert_eq!(balance_heuristic(1.0f32, f32::MAX, 1.0, f32::MAX), 0.5);
    assert_eq!(power_heuristic(1.0f64, 1e200, 1.0, 1e200), 0.5);
    for (f, g) in [(0.3, 0.7), (1e-30, 1e30), (2.0, 2.0)] {
        let sum = power_heuristic(1.0f64, f, 1.0, g) + power_heuristic(1.0f64, g, 1.0, f);
        assert!((sum - 1.0).abs() <= 1e-15);
        let sum = balance_heuristic(1.0f64, f, 1.0, g) + balance_heuristic(1.0f64, g, 1.0, f);
        assert!((sum - 1.0).abs() <= 1e-15);
    }
}

#[test]
fn importance_sampling_reports_support_misses() {
    use mc_hemisphere::UniformHemisphere;
    // The integrand lives on the lower hemisphere too, which the sampler never reaches: but
    // only directions it draws are seen, so build a sampler whose pdf is 0 on part of its draws.
    struct HalfBlind;
    impl mc_core::Sampler<f64> for HalfBlind {
        type Uniform = f64;
        type Point = f64;
        fn sample(&self, u: f64) -> f64 {
            u
        }
        fn pdf(&self, x: f64) -> f64 {
            if x < 0.5 { 1.0 } else { 0.0 }
        }
        fn invert(&self, x: f64) -> f64 {
            x
        }
    }
    let mut estimator = ImportanceSampled::new(HalfBlind, |_x: f64| 1.0);
    let _ = estimator.estimate(&mut Pcg32::new(1, 1), 10_000);
    assert!(estimator.support_misses() > 4000);
    let mut covered = ImportanceSampled::new(UniformHemisphere, |w: glam::DVec3| w.z);
    let estimate = covered.estimate(&mut Pcg32::new(1, 1), 100_000);
    assert_eq!(covered.support_misses(), 0);
    assert!(within_5_sigma(&estimate, PI));
}

#[test]
fn accumulator_is_exact_on_constants_and_keeps_variance_at_large_offsets() {
    let mut constant = Accumulator::new();
    for _ in 0..1_000_003 {
        constant.push(0.1);
    }
    assert_eq!(constant.mean(), 0.1);
    assert_eq!(constant.sample_variance(), 0.0);
    assert_eq!(constant.to_estimate().standard_error(), 0.0);

    // Data offset by 1e12: the variance of {0, 1} repeated is 0.25·n/(n−1).
    let mut offset = Accumulator::new();
    let n = 100_000;
    for i in 0..n {
        offset.push(1e12 + (i % 2) as f64);
    }
    let expected = 0.25 * n as f64 / (n - 1) as f64;
    assert!(
        (offset.sample_variance() / expected - 1.0).abs() <= 1e-9,
        "{}",
        offset.sample_variance()
    );
    assert!((offset.mean() - (1e12 + 0.5)).abs() <= 1e-3);
}

#[test]
fn non_finite_samples_are_counted_not_mixed_in() {
    let mut accumulator = Accumulator::new();
    for x in [1.0, f64::NAN, 3.0, f64::INFINITY, f64::NEG_INFINITY] {
        accumulator.push(x);
    }
    assert_eq!(accumulator.count(), 2);
    assert_eq!(accumulator.mean(), 2.0);
    assert_eq!(accumulator.nan_count(), 1);
    assert_eq!(accumulator.infinite_count(), 2);
    assert_eq!(accumulator.to_estimate().non_finite, 3);
}

#[test]
fn merging_in_any_order_agrees() {
    let mut rng = Pcg32::new(5, 5);
    let values: Vec<f64> = (0..10_000)
        .map(|_| rng.uniform::<f64>() * 10.0 - 3.0)
        .collect();
    let mut sequential = Accumulator::new();
    sequential.extend_from_slice(&values);
    let parts: Vec<Accumulator> = values
        .chunks(777)
        .map(|chunk| {
            let mut part = Accumulator::new();
            part.extend_from_slice(chunk);
            part
        })
        .collect();
    let mut forward = Accumulator::new();
    for part in &parts {
        forward.merge(part);
    }
    let mut backward = Accumulator::new();
    for part in parts.iter().rev() {
        backward.merge(part);
    }
    // A balanced tree.
    let mut level = parts.clone();
    while level.len() > 1 {
        level = level
            .chunks(2)
            .map(|pair| {
                let mut merged = pair[0].clone();
                if let Some(second) = pair.get(1) {
                    merged.merge(second);
                }
                merged
            })
            .collect();
    }
    for other in [&forward, &backward, &level[0]] {
        assert_eq!(other.count(), sequential.count());
        assert!(
            (other.mean() - sequential.mean()).abs() <= 1e-13 * sequential.mean().abs().max(1.0)
        );
        assert!((other.sample_variance() / sequential.sample_variance() - 1.0).abs() <= 1e-12);
    }
}

/// Calibration: over 1000 seeds, the 95% interval of a 1000-sample estimate of ∫₀¹ x² covers
/// 1/3 between 93% and 97% of the time. Coverage is Binomial(1000, 0.95): σ = 0.69%, so the
/// band is ±2.9σ, a false-alarm rate of 0.4% for an exact interval (the t-interval's
/// finite-sample skew moves the mean coverage by < 0.3%). σ̂ against the spread of the
/// estimates must lie in [0.8, 1.25].
fn calibration<F: Float>() {
    let seeds = 1000;
    let mut covered = 0;
    let mut values = Accumulator::new();
    let mut reported = Accumulator::new();
    for seed in 0..seeds {
        let mut rng = Pcg32::from_seed_and_index(2026, seed);
        let estimate = UniformInterval::new(F::ZERO, F::ONE, |x: F| x * x)
            .unwrap()
            .estimate(&mut rng, 1000);
        if estimate
            .confidence_interval(0.95)
            .unwrap()
            .contains(1.0 / 3.0)
        {
            covered += 1;
        }
        values.push(estimate.value);
        reported.push(estimate.standard_error());
    }
    let coverage = covered as f64 / seeds as f64;
    assert!(
        (0.93..=0.97).contains(&coverage),
        "{} coverage {coverage}",
        F::NAME
    );
    let ratio = reported.mean() / values.sample_variance().sqrt();
    assert!((0.8..=1.25).contains(&ratio), "{} σ̂ ratio {ratio}", F::NAME);
}

#[test]
fn calibration_f32() {
    calibration::<f32>();
}

#[test]
fn calibration_f64() {
    calibration::<f64>();
}

#[test]
fn student_t_intervals_for_few_replicates() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
    let estimate = replicated(&mut estimator, |r| Pcg32::from_seed_and_index(1, r), 5, 64).unwrap();
    assert_eq!(estimate.degrees_of_freedom, 4);
    let t = estimate.critical_value(0.95).unwrap();
    assert!((t - 2.776_445_105_197_793_4).abs() <= 1e-9);
    let large = Estimate {
        degrees_of_freedom: 1_000_000,
        ..estimate
    };
    assert!((large.critical_value(0.95).unwrap() - 1.959_963_984_540_054).abs() <= 1e-12);
}

#[test]
fn stratified_and_antithetic_and_control_variates_are_unbiased_and_better() {
    let f = |x: f64| x.exp();
    let truth = 1f64.exp() - 1.0;
    let plain = UniformInterval::new(0.0, 1.0, f)
        .unwrap()
        .estimate(&mut Pcg32::new(1, 9), 2048);
    let stratified = StratifiedInterval::new(0.0, 1.0, 1024, 2, f)
        .unwrap()
        .estimate(&mut Pcg32::new(1, 9));
    let antithetic = Antithetic::new([0.0], [1.0], |p: &[f64; 1]| p[0].exp())
        .unwrap()
        .estimate(&mut Pcg32::new(1, 9), 1024);
    let control = ControlVariate::new(0.0, 1.0, f, |x: f64| 1.0 + x, 1.5)
        .unwrap()
        .estimate(&mut Pcg32::new(1, 9), 2048);
    for estimate in [&plain, &stratified, &antithetic, &control] {
        assert!(within_5_sigma(estimate, truth), "{estimate:?}");
    }
    assert!(stratified.standard_error() < plain.standard_error() / 10.0);
    assert!(antithetic.standard_error() < plain.standard_error() / 3.0);
    assert!(control.standard_error() < plain.standard_error() / 3.0);
}

#[test]
fn jitter_never_returns_one() {
    assert_eq!(
        jitter(9, 10, f32::ONE_MINUS_EPSILON),
        f32::ONE_MINUS_EPSILON
    );
    assert_eq!(
        jitter(1023, 1024, f64::ONE_MINUS_EPSILON),
        f64::ONE_MINUS_EPSILON
    );
    assert!(jitter(0, 3, 0.0f32) == 0.0);
}

#[test]
fn adaptive_stops_when_met_and_never_claims_convergence_on_budget() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
    let rule = StoppingRule::new(1e-3, 0.0).unwrap();
    let result = run_until(&mut estimator, &mut Pcg32::new(1, 1), &rule).unwrap();
    assert!(result.converged);
    assert!(result.half_width <= 1e-3);
    // σ = 0.2887, so n ≈ (1.96·0.2887/1e-3)² ≈ 320 000: it stops within one batch of that.
    assert!(
        result.estimate.samples <= 340_000,
        "{}",
        result.estimate.samples
    );
    let tight = StoppingRule {
        max_samples: 10_000,
        ..StoppingRule::new(1e-6, 0.0).unwrap()
    };
    let result = run_until(&mut estimator, &mut Pcg32::new(1, 1), &tight).unwrap();
    assert!(!result.converged);
    assert_eq!(result.estimate.samples, 10_000);
    // NaN integrands never converge: by default the run stops with a typed error, and a
    // caller who skips such terms gets no estimate to converge on.
    let mut broken = UniformInterval::new(0.0f64, 1.0, |_x: f64| f64::NAN).unwrap();
    assert!(matches!(
        run_until(&mut broken, &mut Pcg32::new(1, 1), &tight),
        Err(EstimateError::NonFiniteTerms { count, .. }) if count > 0
    ));
    let skipping = StoppingRule {
        non_finite: NonFinitePolicy::Skip,
        ..tight
    };
    let result = run_until(&mut broken, &mut Pcg32::new(1, 1), &skipping).unwrap();
    assert!(!result.converged);
    assert_eq!(result.estimate.non_finite, 10_000);
}

#[test]
fn adaptive_replicated_doubles_and_converges() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x * x).unwrap();
    let rule = StoppingRule {
        batch_size: 64,
        ..StoppingRule::new(0.0, 1e-3).unwrap()
    };
    let result = run_replicated_until(
        &mut estimator,
        |r| Pcg32::from_seed_and_index(3, r),
        16,
        &rule,
    )
    .unwrap();
    assert!(result.converged);
    // At least the 16 replicates asked for: the plan may add replicates (the fine-grained knob).
    assert!(result.estimate.degrees_of_freedom >= 15);
    assert!(within_5_sigma(&result.estimate, 1.0 / 3.0));
    // The critical value is computed once per run; the reported half-width is still exactly
    // the estimate's own.
    assert_eq!(
        result.half_width,
        result
            .estimate
            .half_width_at(rule.confidence_level)
            .unwrap()
    );
    let plain = run_until(&mut estimator, &mut Pcg32::new(2, 2), &rule).unwrap();
    assert!(plain.converged);
    assert_eq!(
        plain.half_width,
        plain.estimate.half_width_at(rule.confidence_level).unwrap()
    );
}

#[cfg(feature = "serde")]
#[test]
fn accumulators_round_trip_through_serde() {
    let mut accumulator = Accumulator::new();
    for i in 0..1000 {
        accumulator.push(i as f64 * 0.5);
    }
    accumulator.push(f64::NAN);
    let text = serde_json::to_string(&accumulator).unwrap();
    let back: Accumulator = serde_json::from_str(&text).unwrap();
    assert_eq!(back, accumulator);
}

#[cfg(feature = "parallel")]
#[test]
fn parallel_is_bit_identical_to_chunked_for_any_thread_count() {
    let make = || UniformInterval::new(0.0f64, 1.0, |x: f64| (10.0 * x).sin()).unwrap();
    let source = |chunk| Pcg32::from_seed_and_index(8, chunk);
    let serial = parallel::estimate_chunked(make, source, 300_001, 1000).unwrap();
    for threads in [1, 2, 3, 8] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let result =
            pool.install(|| parallel::estimate_parallel(make, source, 300_001, 1000).unwrap());
        assert_eq!(result, serial, "{threads} threads");
    }
    // More chunks than one wave of partial results (4096), and a short last chunk.
    let serial = parallel::estimate_chunked(make, source, 9_001, 2).unwrap();
    for threads in [1, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let result = pool.install(|| parallel::estimate_parallel(make, source, 9_001, 2).unwrap());
        assert_eq!(result, serial, "{threads} threads, many chunks");
    }
    assert_eq!(serial.samples, 9_001);
}

/// Randomized QMC over Owen-scrambled Sobol: the t-interval over 16 scrambles covers the truth,
/// and its error is far below plain MC's at equal N on a smooth 3-D integrand.
#[test]
fn rqmc_with_owen_sobol_and_latin_hypercube_sources() {
    use mc_qmc::{LatinHypercube, Sequence, Sobol, SobolScramble};
    let integrand = |p: &[f64; 3]| (p[0] + p[1] * p[2]).exp();
    // ∫ e^x dx · ∫∫ e^{yz} dy dz = (e − 1)·1.3179021514544038.
    let truth = (1f64.exp() - 1.0) * 1.317_902_151_454_403_8;
    let mut estimator = UniformBox::new([0.0; 3], [1.0; 3], integrand).unwrap();
    let sobol = replicated(
        &mut estimator,
        |r| Sequence::new(Sobol::new(SobolScramble::Owen, r)),
        16,
        4096,
    )
    .unwrap();
    let plain = replicated(
        &mut estimator,
        |r| Pcg32::from_seed_and_index(4, r),
        16,
        4096,
    )
    .unwrap();
    assert!(within_5_sigma(&sobol, truth), "{sobol:?}");
    assert!(within_5_sigma(&plain, truth), "{plain:?}");
    assert!(
        sobol.standard_error() < plain.standard_error() / 20.0,
        "{sobol:?} vs {plain:?}"
    );
    let latin = replicated(
        &mut estimator,
        |r| Sequence::new(LatinHypercube::new(4096, r).unwrap()),
        16,
        4096,
    )
    .unwrap();
    assert!(within_5_sigma(&latin, truth), "{latin:?}");
    assert!(
        latin.standard_error() < plain.standard_error(),
        "{latin:?} vs {plain:?}"
    );
}

/// Importance sampling with mc-inversion samplers: ∫₀^∞ x²e^(−x) dx = 2 by Exponential(1),
/// where f/p = x², and a tabulated density matched to a step integrand, where f/p is constant.
fn importance_with_inversion<F: Float>() {
    use mc_inversion::{Exponential, PiecewiseConstant1D};
    let exponential = Exponential::<F>::new(F::ONE).unwrap();
    let mut estimator = ImportanceSampled::new(exponential, |x: F| x * x * (-x).exp());
    let estimate = estimator.estimate(&mut Pcg32::new(6, 1), 200_000);
    assert!(within_5_sigma(&estimate, 2.0), "{} {estimate:?}", F::NAME);
    assert_eq!(estimator.support_misses(), 0);

    let weights = [F::ONE, F::from_f64(3.0), F::ZERO, F::TWO];
    let table = PiecewiseConstant1D::new(&weights, F::ZERO, F::from_f64(4.0)).unwrap();
    let step = move |x: F| weights[(x.into_f64() as usize).min(3)];
    let mut estimator = ImportanceSampled::new(table, step);
    let estimate = estimator.estimate(&mut Pcg32::new(6, 2), 1000);
    // f/p = the table's integral, 6, for every sample: exact up to rounding.
    assert!(
        (estimate.value - 6.0).abs() <= 1e-5,
        "{} {estimate:?}",
        F::NAME
    );
    assert!(estimate.standard_error() <= 1e-5);
}

#[test]
fn importance_with_inversion_samplers_f32() {
    importance_with_inversion::<f32>();
}

#[test]
fn importance_with_inversion_samplers_f64() {
    importance_with_inversion::<f64>();
}

/// The slice fast path agrees with pushing value by value, across partial blocks, runs that
/// hold a NaN or an infinity, and a constant run (exactly zero variance).
#[test]
fn extend_from_slice_matches_push() {
    let mut rng = Pcg32::new(12, 34);
    let mut values: Vec<f64> = (0..1000).map(|_| 1e6 + rng.uniform::<f64>()).collect();
    values[70] = f64::NAN;
    values[300] = f64::INFINITY;
    values[301] = f64::NEG_INFINITY;
    for start in [0usize, 1, 37, 64] {
        let mut pushed = Accumulator::new();
        let mut extended = Accumulator::new();
        for &x in &values[..start] {
            pushed.push(x);
            extended.push(x);
        }
        for &x in &values[start..] {
            pushed.push(x);
        }
        extended.extend_from_slice(&values[start..]);
        assert_eq!(extended.count(), pushed.count());
        assert_eq!(extended.nan_count(), pushed.nan_count());
        assert_eq!(extended.infinite_count(), pushed.infinite_count());
        assert!((extended.mean() - pushed.mean()).abs() <= 1e-15 * pushed.mean());
        assert!((extended.sample_variance() / pushed.sample_variance() - 1.0).abs() <= 1e-9);
    }
    let mut constant = Accumulator::new();
    constant.extend_from_slice(&[0.3; 1000]);
    assert_eq!(constant.mean(), 0.3);
    assert_eq!(constant.sample_variance(), 0.0);
}
