//! Estimator rows of `cargo xtask validate`: calibration of the 95% interval, calibration of
//! the reported standard error, and unbiasedness, each over many independent seeds with a
//! known answer.
//!
//! Each configuration gives three rows, all under the suite's Holm correction:
//! - **coverage**: the fraction of seeds whose 95% interval holds the truth. H₀: coverage in
//!   [0.93, 0.97] (shared/REFERENCE.md); the p-value is the one-sided binomial (normal) tail
//!   beyond the nearer edge, 1 inside the band.
//! - **σ̂ ratio**: mean reported standard error over the empirical spread of the estimates.
//!   H₀: ratio in [0.8, 1.25]; the spread's own sampling error, sd(log ratio) ≈ 1/√(2(S−1)),
//!   gives the p-value outside the band.
//! - **z-score**: (mean of the S estimates − truth)/(spread/√S). H₀: unbiased; two-sided normal.
//!
//! (Over 600 lines: the estimator rows of `validate`, each a short call of the shared calibration
//! loop.)

use mc_core::{Float, Vector3};
use mc_estimate::{
    Accumulator, Antithetic, ConfidenceInterval, ControlVariate, DirectLighting, EnvironmentLight,
    Estimate, Estimator, ImportanceSampled, Light, LightingStrategy, MisHeuristic, NonFinitePolicy,
    PolygonSampling, RectangleLight, SphereLight, StoppingRule, StratifiedInterval, TriangleLight,
    UniformBox, UniformInterval, replicated, replicated_with_diagnostics, replicated_with_means,
    run_replicated_until, run_until,
};
use mc_hemisphere::LatLong;
use mc_inversion::{Exponential, PowerLaw, StandardNormal};
use mc_qmc::{OpenInterval, Sequence, Sobol, SobolScramble, replicate_seed};
use mc_rng::Pcg32;
use statrs::function::erf::erfc;

use mc_validate::suite::{Histogram, Row};

/// P(Z > z) for a standard normal Z.
fn upper_tail(z: f64) -> f64 {
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

/// The p-value of H₀: θ ∈ [low, high], for an estimate `observed` with standard error `sigma`.
fn band_p_value(observed: f64, low: f64, high: f64, sigma: f64) -> f64 {
    if observed.is_nan() || sigma.is_nan() {
        return f64::NAN;
    }
    if observed < low {
        upper_tail((low - observed) / sigma)
    } else if observed > high {
        upper_tail((observed - high) / sigma)
    } else {
        1.0
    }
}

fn row(
    name: &str,
    params: &str,
    precision: &'static str,
    test: String,
    n: usize,
    statistic: f64,
    p_value: f64,
) -> Row {
    Row {
        sampler: name.to_string(),
        params: params.to_string(),
        precision,
        test,
        n,
        statistic,
        p_value,
        mutant: false,
        histogram: Histogram::default(),
        verdict: String::new(),
        failed: false,
    }
}

/// The three rows of one configuration, from `seeds` runs of `run(seed)`.
fn calibrate<F: Float>(
    name: &str,
    params: &str,
    truth: f64,
    seeds: u64,
    base_seed: u64,
    unbiased: bool,
    mut run: impl FnMut(u64) -> Estimate,
) -> Vec<Row> {
    let mut covered = 0u64;
    let mut values = Accumulator::new();
    let mut sum_standard_error = 0.0;
    for seed in 0..seeds {
        let estimate = run(base_seed.wrapping_mul(1_000_003).wrapping_add(seed));
        let interval = estimate
            .confidence_interval(0.95)
            .expect("0.95 is a valid level");
        if interval.contains(truth) {
            covered += 1;
        }
        values.push(estimate.value);
        sum_standard_error += estimate.standard_error();
    }
    let s = seeds as f64;
    let (mean, spread) = (values.mean(), values.sample_variance().sqrt());
    let coverage = covered as f64 / s;
    let ratio = (sum_standard_error / s) / spread;
    let log_ratio_sigma = 1.0 / (2.0 * (s - 1.0)).sqrt();
    let mut rows = vec![
        coverage_row::<F>(name, params, coverage, seeds),
        row(
            name,
            params,
            F::NAME,
            "σ̂ / spread ∈ [0.8, 1.25]".into(),
            seeds as usize,
            ratio,
            band_p_value(ratio.ln(), 0.8f64.ln(), 1.25f64.ln(), log_ratio_sigma),
        ),
    ];
    if unbiased {
        let z = (mean - truth) / (spread / s.sqrt());
        // An exact estimator (zero spread at the truth) has z = 0/0: that is a pass.
        let z = if spread == 0.0 && mean == truth {
            0.0
        } else {
            z
        };
        rows.push(z_score_row::<F>(name, params, z, seeds));
    }
    rows
}

/// The coverage row: H₀ coverage in [0.93, 0.97], the one-sided binomial (normal) tail beyond
/// the nearer edge.
fn coverage_row<F: Float>(name: &str, params: &str, coverage: f64, seeds: u64) -> Row {
    row(
        name,
        params,
        F::NAME,
        "95% interval coverage ∈ [0.93, 0.97]".into(),
        seeds as usize,
        coverage,
        band_p_value(coverage, 0.93, 0.97, (0.95 * 0.05 / seeds as f64).sqrt()),
    )
}

/// The unbiasedness row: H₀ z = 0, two-sided normal.
fn z_score_row<F: Float>(name: &str, params: &str, z: f64, seeds: u64) -> Row {
    row(
        name,
        params,
        F::NAME,
        "unbiasedness z-score".into(),
        seeds as usize,
        z,
        2.0 * upper_tail(z.abs()),
    )
}

/// The rows of a configuration whose interval is not value ± t·σ̂ (the bootstrap-t), from
/// `seeds` runs of `run(seed)`, each giving (value, the interval, the t-interval of the same
/// replicates):
/// - **coverage**, as in [`calibrate`];
/// - **z-score**, as in [`calibrate`];
/// - with `max_width_ratio`: **width / t-interval's**, the mean over runs of the interval's
///   width over the t-interval's. H₀: mean ratio ≤ the bound; one-sided normal from the
///   ratios' spread.
fn calibrate_interval<F: Float>(
    name: &str,
    params: &str,
    truth: f64,
    seeds: u64,
    base_seed: u64,
    max_width_ratio: Option<f64>,
    mut run: impl FnMut(u64) -> (f64, ConfidenceInterval, ConfidenceInterval),
) -> Vec<Row> {
    let mut covered = 0u64;
    let (mut values, mut ratios) = (Accumulator::new(), Accumulator::new());
    for seed in 0..seeds {
        let (value, interval, t_interval) =
            run(base_seed.wrapping_mul(1_000_003).wrapping_add(seed));
        covered += u64::from(interval.contains(truth));
        values.push(value);
        ratios.push(interval.half_width() / t_interval.half_width());
    }
    let s = seeds as f64;
    let coverage = covered as f64 / s;
    let z = (values.mean() - truth) / (values.sample_variance().sqrt() / s.sqrt());
    let mut rows = vec![
        coverage_row::<F>(name, params, coverage, seeds),
        z_score_row::<F>(name, params, z, seeds),
    ];
    if let Some(bound) = max_width_ratio {
        let (ratio, ratio_spread) = (ratios.mean(), ratios.sample_variance().sqrt());
        rows.push(row(
            name,
            params,
            F::NAME,
            format!("width / t-interval's ≤ {bound}"),
            seeds as usize,
            ratio,
            band_p_value(ratio, 0.0, bound, ratio_spread / s.sqrt()),
        ));
    }
    rows
}

/// The two rows of an adaptive-stopping configuration, from `seeds` runs of `run(seed)`, each
/// giving (actual error within the tolerance, integrand calls):
/// - **within tolerance**: the fraction of runs whose actual error is within the tolerance.
///   H₀: that probability is ≥ 0.95; the one-sided binomial (normal) lower tail below 0.95.
/// - **calls / oracle**: mean calls over `oracle`, the smallest fixed sample size that meets
///   the tolerance in 95% of runs. H₀: ratio ≤ 1.5; one-sided normal from the calls' spread.
fn calibrate_adaptive<F: Float>(
    name: &str,
    params: &str,
    seeds: u64,
    base_seed: u64,
    oracle: f64,
    mut run: impl FnMut(u64) -> (bool, u64),
) -> Vec<Row> {
    let mut within = 0u64;
    let mut ratios = Accumulator::new();
    for seed in 0..seeds {
        let (hit, calls) = run(base_seed.wrapping_mul(1_000_003).wrapping_add(seed));
        within += u64::from(hit);
        ratios.push(calls as f64 / oracle);
    }
    let s = seeds as f64;
    let fraction = within as f64 / s;
    let fraction_sigma = (0.95 * 0.05 / s).sqrt();
    let (mean, spread) = (ratios.mean(), ratios.sample_variance().sqrt());
    vec![
        row(
            name,
            params,
            F::NAME,
            "P(|error| ≤ tolerance) ≥ 0.95 (one-sided binomial)".into(),
            seeds as usize,
            fraction,
            band_p_value(fraction, 0.95, 1.0, fraction_sigma),
        ),
        row(
            name,
            params,
            F::NAME,
            "calls / oracle fixed size ≤ 1.5".into(),
            seeds as usize,
            mean,
            band_p_value(mean, 0.0, 1.5, spread / s.sqrt()),
        ),
    ]
}

/// Replicate `replicate` of an RQMC run with seed `run_seed`: a strict Owen-scrambled Sobol
/// sequence (an error becomes NaN terms, never a silent fallback), scrambled by
/// [`replicate_seed`].
fn owen_replicate(run_seed: u64, replicate: u64) -> Sequence<Sobol> {
    Sequence::strict(Sobol::new(
        SobolScramble::Owen,
        replicate_seed(run_seed, replicate),
    ))
}

/// [`owen_replicate`] with every coordinate in the open interval (0, 1).
fn open_owen_replicate(run_seed: u64, replicate: u64) -> Sequence<OpenInterval<Sobol>> {
    Sequence::strict(OpenInterval::new(Sobol::new(
        SobolScramble::Owen,
        replicate_seed(run_seed, replicate),
    )))
}

/// The row of a diagnostic's flag rate over `seeds` runs of `flagged(seed)`: H₀ is
/// P(flagged) ≥ `bound` (`at_least`) or ≤ `bound`; the one-sided binomial (normal) tail.
fn flag_rate<F: Float>(
    name: &str,
    params: &str,
    test: &str,
    seeds: u64,
    bound: f64,
    at_least: bool,
    mut flagged: impl FnMut(u64) -> bool,
) -> Row {
    let hits = (0..seeds).filter(|&s| flagged(s)).count();
    let s = seeds as f64;
    let fraction = hits as f64 / s;
    let sigma = (bound * (1.0 - bound) / s).sqrt();
    let p_value = if at_least {
        band_p_value(fraction, bound, 1.0, sigma)
    } else {
        band_p_value(fraction, 0.0, bound, sigma)
    };
    row(
        name,
        params,
        F::NAME,
        test.into(),
        seeds as usize,
        fraction,
        p_value,
    )
}

/// Every estimator configuration's rows in precision `F`.
pub fn rows<F: Float>(quick: bool, seed: u64, keep: &dyn Fn(&str) -> bool) -> Vec<Row> {
    let seeds: u64 = if quick { 1000 } else { 4000 };
    let e = std::f64::consts::E;
    let mut rows = Vec::new();
    let stream = |name: &str| -> u64 {
        name.bytes().fold(seed ^ F::MANTISSA_DIGITS as u64, |h, b| {
            mc_rng::mix64(h ^ b as u64)
        })
    };

    if keep("uniform-interval") {
        let base = stream("uniform-interval");
        rows.extend(calibrate::<F>(
            "uniform-interval",
            "∫₀¹ x², N=1000",
            1.0 / 3.0,
            seeds,
            base,
            true,
            |s| {
                UniformInterval::new(F::ZERO, F::ONE, |x: F| x * x)
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 1000)
            },
        ));
    }
    if keep("uniform-box") {
        let base = stream("uniform-box");
        let half_pi = F::FRAC_PI_2;
        rows.extend(calibrate::<F>(
            "uniform-box",
            "∫ Π sin xᵢ on [0,π/2]⁵, N=1000",
            1.0,
            seeds,
            base,
            true,
            |s| {
                UniformBox::new([F::ZERO; 5], [half_pi; 5], |p: &[F; 5]| {
                    p.iter().map(|x| x.sin()).fold(F::ONE, |a, b| a * b)
                })
                .expect("valid")
                .estimate(&mut Pcg32::from_seed_and_index(base, s), 1000)
            },
        ));
    }
    if keep("importance-exponential") {
        let base = stream("importance-exponential");
        let sampler = Exponential::<F>::new(F::ONE).expect("valid");
        rows.extend(calibrate::<F>(
            "importance-exponential",
            "∫₀^∞ x²e^(−x) by Exp(1), N=1000",
            2.0,
            seeds,
            base,
            true,
            |s| {
                ImportanceSampled::new(sampler, |x: F| x * x * (-x).exp())
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 1000)
            },
        ));
    }
    let cos_alpha = F::from_f64(30f64.to_radians().cos());
    let light = SphereLight::new(
        <F::Vec3 as Vector3<F>>::new(F::ZERO, F::ZERO, F::ONE),
        F::from_f64(0.25),
    )
    .expect("valid");
    let radiance = move |w: F::Vec3| if w.z() >= cos_alpha { F::ONE } else { F::ZERO };
    for (name, strategy) in [
        (
            "direct-lighting-uniform",
            LightingStrategy::UniformHemisphere,
        ),
        ("direct-lighting-cosine", LightingStrategy::CosineHemisphere),
        ("direct-lighting-cone", LightingStrategy::LightCone(light)),
        (
            "direct-lighting-mis",
            LightingStrategy::MultipleImportance(light, MisHeuristic::Power),
        ),
    ] {
        if keep(name) {
            let base = stream(name);
            rows.extend(calibrate::<F>(
                name,
                "sphere light α=30°, E=π/4, N=256",
                std::f64::consts::FRAC_PI_4,
                seeds,
                base,
                true,
                |s| {
                    DirectLighting::new(strategy, radiance)
                        .estimate(&mut Pcg32::from_seed_and_index(base, s), 256)
                },
            ));
        }
    }
    // Polygon and environment lights against closed forms (Lambert's formula, shared/REFERENCE.md):
    // the unit square centred 1 above the point gives E = 0.75227468845410748, the triangle
    // (0,0,1), (1,0,1), (0,1,1) gives 0.30229989403903631, a uniform sky of radiance 1 gives π.
    let vector = |x: f64, y: f64, z: f64| {
        <F::Vec3 as Vector3<F>>::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
    };
    for (name, sampling) in [
        ("rectangle-light-solid-angle", PolygonSampling::SolidAngle),
        ("rectangle-light-area", PolygonSampling::Area),
    ] {
        if keep(name) {
            let base = stream(name);
            let light = RectangleLight::new(
                vector(-0.5, -0.5, 1.0),
                vector(1.0, 0.0, 0.0),
                vector(0.0, 1.0, 0.0),
                F::ONE,
                sampling,
            )
            .expect("valid");
            rows.extend(calibrate::<F>(
                name,
                "unit square at height 1, E=0.7522747, N=256",
                0.752_274_688_454_107_5,
                seeds,
                base,
                true,
                |s| {
                    DirectLighting::light_sampling(&light, |w| light.radiance(w))
                        .estimate(&mut Pcg32::from_seed_and_index(base, s), 256)
                },
            ));
        }
    }
    if keep("triangle-light-mis") {
        let base = stream("triangle-light-mis");
        let light = TriangleLight::new(
            vector(0.0, 0.0, 1.0),
            vector(1.0, 0.0, 1.0),
            vector(0.0, 1.0, 1.0),
            F::ONE,
            PolygonSampling::SolidAngle,
        )
        .expect("valid");
        rows.extend(calibrate::<F>(
            "triangle-light-mis",
            "(0,0,1) (1,0,1) (0,1,1), power heuristic, E=0.3022999, N=256",
            0.302_299_894_039_036_3,
            seeds,
            base,
            true,
            |s| {
                DirectLighting::light_and_cosine(&light, MisHeuristic::Power, |w| light.radiance(w))
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 256)
            },
        ));
    }
    if keep("environment-light") {
        let base = stream("environment-light");
        // A uniform sky in a 16 × 8 lat-long table, sampled by the table: E = π exactly, and
        // every term is L cos θ / p, so the row checks the pdf's solid-angle conversion.
        let sky = vec![F::ONE; 16 * 8];
        let light = EnvironmentLight::new(&sky, 16, 8, LatLong::z_up()).expect("valid");
        rows.extend(calibrate::<F>(
            "environment-light",
            "uniform sky 16×8, table sampling, E=π, N=256",
            std::f64::consts::PI,
            seeds,
            base,
            true,
            |s| {
                DirectLighting::light_sampling(&light, |w| light.radiance(w))
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 256)
            },
        ));
    }
    if keep("rqmc-owen-sobol") {
        let base = stream("rqmc-owen-sobol");
        let truth = (e - 1.0) * 1.317_902_151_454_403_8;
        rows.extend(calibrate::<F>(
            "rqmc-owen-sobol",
            "∫ e^(x+yz) on [0,1]³, 8 scrambles × 256",
            truth,
            seeds,
            base,
            true,
            |s| {
                let mut estimator = UniformBox::new([F::ZERO; 3], [F::ONE; 3], |p: &[F; 3]| {
                    (p[0] + p[1] * p[2]).exp()
                })
                .expect("valid");
                replicated(
                    &mut estimator,
                    |r| owen_replicate(replicate_seed(base, s), r),
                    8,
                    256,
                )
                .expect("positive counts")
            },
        ));
    }
    if keep("adaptive-relative") {
        // ∫₀¹ x² = 1/3 at relative tolerance 10⁻²: σ² = 4/45, so the smallest fixed size that
        // meets the tolerance in 95% of runs is (1.96·σ/(10⁻²/3))² ≈ 30 732.
        let base = stream("adaptive-relative");
        let rule = StoppingRule::new(0.0, 1e-2).expect("valid");
        let truth = 1.0 / 3.0;
        let oracle = (1.959_963_984_540_054 * (4.0f64 / 45.0).sqrt() / (1e-2 * truth)).powi(2);
        rows.extend(calibrate_adaptive::<F>(
            "adaptive-relative",
            "∫₀¹ x², run_until at relative 1e-2",
            seeds,
            base,
            oracle,
            |s| {
                let mut estimator =
                    UniformInterval::new(F::ZERO, F::ONE, |x: F| x * x).expect("valid");
                let result = run_until(
                    &mut estimator,
                    &mut Pcg32::from_seed_and_index(base, s),
                    &rule,
                )
                .expect("finite terms");
                (
                    (result.estimate.value - truth).abs() <= 1e-2 * truth,
                    result.calls,
                )
            },
        ));
    }
    if keep("adaptive-rqmc") {
        // 8 Owen-scrambled Sobol replicates on ∫ e^(x+yz) at relative 10⁻³, against the smallest
        // fixed power-of-2 size that meets the tolerance in 95% of runs: 128 points per
        // replicate (64 meets it in about 70% of runs), 1024 calls.
        let base = stream("adaptive-rqmc");
        let truth = (e - 1.0) * 1.317_902_151_454_403_8;
        let rule = StoppingRule {
            batch_size: 16,
            ..StoppingRule::new(0.0, 1e-3).expect("valid")
        };
        rows.extend(calibrate_adaptive::<F>(
            "adaptive-rqmc",
            "∫ e^(x+yz) on [0,1]³, 8 scrambles, run_replicated_until at relative 1e-3",
            seeds,
            base,
            1024.0,
            |s| {
                let mut estimator = UniformBox::new([F::ZERO; 3], [F::ONE; 3], |p: &[F; 3]| {
                    (p[0] + p[1] * p[2]).exp()
                })
                .expect("valid");
                let result = run_replicated_until(
                    &mut estimator,
                    |r| owen_replicate(replicate_seed(base, s), r),
                    8,
                    &rule,
                )
                .expect("finite terms");
                (
                    (result.estimate.value - truth).abs() <= 1e-3 * truth,
                    result.calls,
                )
            },
        ));
    }
    // Heavy tails and singularities (issue 16). The call payoff (e^Z − 1)⁺ with Z = Φ⁻¹(u) has
    // E = e^(1/2)Φ(1) − 1/2; ∫₀¹ x^(−1/4) = 4/3 (finite variance 2/9, infinite fourth moment);
    // ∫₀¹ x^(−1/2) = 2 (infinite variance).
    let call_truth = 0.5f64.exp() * 0.841_344_746_068_542_9 - 0.5;
    let call = |u: F| {
        let z: F = StandardNormal.sample(u);
        (z.exp() - F::ONE).max(F::ZERO)
    };
    if keep("mc-call-payoff") {
        let base = stream("mc-call-payoff");
        rows.extend(calibrate::<F>(
            "mc-call-payoff",
            "(e^Z − 1)⁺, Z = Φ⁻¹(u), N=1000",
            call_truth,
            seeds,
            base,
            true,
            |s| {
                UniformInterval::new(F::ZERO, F::ONE, call)
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 1000)
            },
        ));
    }
    if keep("mc-quarter-root-singularity") {
        let base = stream("mc-quarter-root-singularity");
        rows.extend(calibrate::<F>(
            "mc-quarter-root-singularity",
            "∫₀¹ x^(−1/4), N=1000",
            4.0 / 3.0,
            seeds,
            base,
            true,
            |s| {
                UniformInterval::new(F::ZERO, F::ONE, |x: F| F::ONE / x.sqrt().sqrt())
                    .expect("valid")
                    .estimate_with(
                        &mut Pcg32::from_seed_and_index(base, s),
                        1000,
                        NonFinitePolicy::Reject,
                    )
            },
        ));
    }
    if keep("non-finite-as-zero") {
        // x on [0, 0.9), NaN on [0.9, 1) counted as 0: ∫ = 0.405, calibrated like any other.
        let base = stream("non-finite-as-zero");
        let cut = F::from_f64(0.9);
        rows.extend(calibrate::<F>(
            "non-finite-as-zero",
            "x·1[x < 0.9], NaN beyond counted as 0, N=1000",
            0.405,
            seeds,
            base,
            true,
            |s| {
                UniformInterval::new(F::ZERO, F::ONE, |x: F| if x < cut { x } else { F::nan() })
                    .expect("valid")
                    .estimate_with(
                        &mut Pcg32::from_seed_and_index(base, s),
                        1000,
                        NonFinitePolicy::CountAsZero,
                    )
            },
        ));
    }
    // Adaptive RQMC on the call payoff at relative 10⁻²: 8 replicates stop too early (their
    // variance misses the tail: within tolerance in about 88% of runs, a must-be-rejected row);
    // 128 replicates hold. The oracle: 128 replicates of 128 points meet the tolerance in 94.6%
    // of runs (64 points: 72%), 16384 calls.
    for (name, params, replicates) in [
        (
            "adaptive-rqmc-call-payoff-8",
            "(e^Z − 1)⁺, Z = Φ⁻¹(u), u open, 8 scrambles, relative 1e-2 (known to stop early)",
            8u64,
        ),
        (
            "adaptive-rqmc-call-payoff",
            "(e^Z − 1)⁺, Z = Φ⁻¹(u), u open, 128 scrambles, relative 1e-2",
            128,
        ),
    ] {
        if keep(name) {
            let base = stream(name);
            let rule = StoppingRule {
                batch_size: 16,
                ..StoppingRule::new(0.0, 1e-2).expect("valid")
            };
            let mut adaptive = calibrate_adaptive::<F>(name, params, seeds, base, 16384.0, |s| {
                let mut estimator = UniformInterval::new(F::ZERO, F::ONE, call).expect("valid");
                let result = run_replicated_until(
                    &mut estimator,
                    |r| open_owen_replicate(replicate_seed(base, s), r),
                    replicates,
                    &rule,
                )
                .expect("finite terms");
                (
                    (result.estimate.value - call_truth).abs() <= 1e-2 * call_truth,
                    result.calls,
                )
            });
            if replicates == 8 {
                adaptive.truncate(1);
                adaptive[0].mutant = true;
            }
            rows.extend(adaptive);
        }
    }
    // The RQMC t-interval over 8 replicates on heavy tails: known under-coverage. The replicate
    // means are right-skewed, each dominated by its one point in the extreme cell, and 8 of them
    // do not show the tail: no interval over 8 replicates reaches [0.93, 0.97] (bootstrap-t:
    // 0.89, and 10% wider on eˣ). Kept as must-be-rejected rows, beside the configuration
    // that is calibrated (128 replicates, bootstrap-t, below). x^(−1/2) has infinite variance:
    // no interval is calibrated at any number of replicates, and `rqmc-unstable-variance` shows
    // it flagged. The call payoff takes its uniforms in the open interval (OpenInterval), as an
    // integrand composed with Φ⁻¹ should.
    for (name, params, truth, integrand) in [
        (
            "rqmc-edge-singularity",
            "∫₀¹ x^(−1/2), 8 scrambles × 512, t (infinite variance: known under-coverage)",
            2.0,
            0u8,
        ),
        (
            "rqmc-quarter-root-singularity",
            "∫₀¹ x^(−1/4), 8 scrambles × 512, t (known under-coverage)",
            4.0 / 3.0,
            1,
        ),
        (
            "rqmc-call-payoff",
            "(e^Z − 1)⁺, Z = Φ⁻¹(u), u open, 8 scrambles × 512, t (known under-coverage)",
            call_truth,
            2,
        ),
    ] {
        if keep(name) {
            let base = stream(name);
            let f = move |x: F| match integrand {
                0 => F::ONE / x.sqrt(),
                1 => F::ONE / x.sqrt().sqrt(),
                _ => call(x),
            };
            let mut coverage = calibrate::<F>(name, params, truth, seeds, base, false, |s| {
                let mut estimator = UniformInterval::new(F::ZERO, F::ONE, f).expect("valid");
                if integrand == 2 {
                    replicated(
                        &mut estimator,
                        |r| open_owen_replicate(replicate_seed(base, s), r),
                        8,
                        512,
                    )
                } else {
                    replicated(
                        &mut estimator,
                        |r| owen_replicate(replicate_seed(base, s), r),
                        8,
                        512,
                    )
                }
                .expect("positive counts")
            });
            coverage.truncate(1);
            coverage[0].mutant = true;
            rows.extend(coverage);
        }
    }
    // The fix for finite-variance heavy tails: 128 replicates of 128 points and the bootstrap-t
    // interval, whose quantiles of the resampled t* reach into the tail the replicates show.
    // On a smooth integrand it costs at most 10% of the t-interval's width (measured 0.6–0.7%).
    for (name, params, truth, integrand, width_bound) in [
        (
            "rqmc-bootstrap-quarter-root",
            "∫₀¹ x^(−1/4), 128 scrambles × 128, bootstrap-t",
            4.0 / 3.0,
            1u8,
            None,
        ),
        (
            "rqmc-bootstrap-call-payoff",
            "(e^Z − 1)⁺, Z = Φ⁻¹(u), u open, 128 scrambles × 128, bootstrap-t",
            call_truth,
            2,
            None,
        ),
        (
            "rqmc-bootstrap-smooth",
            "∫₀¹ eˣ, 128 scrambles × 128, bootstrap-t",
            e - 1.0,
            3,
            Some(1.10),
        ),
    ] {
        if keep(name) {
            let base = stream(name);
            let f = move |x: F| match integrand {
                1 => F::ONE / x.sqrt().sqrt(),
                2 => call(x),
                _ => x.exp(),
            };
            rows.extend(calibrate_interval::<F>(
                name,
                params,
                truth,
                seeds,
                base,
                width_bound,
                |s| {
                    let mut estimator = UniformInterval::new(F::ZERO, F::ONE, f).expect("valid");
                    let policy = NonFinitePolicy::Reject;
                    let run = if integrand == 2 {
                        replicated_with_means(
                            &mut estimator,
                            |r| open_owen_replicate(replicate_seed(base, s), r),
                            128,
                            128,
                            policy,
                        )
                    } else {
                        replicated_with_means(
                            &mut estimator,
                            |r| owen_replicate(replicate_seed(base, s), r),
                            128,
                            128,
                            policy,
                        )
                    }
                    .expect("positive counts");
                    let estimate = run.report.estimate;
                    (
                        estimate.value,
                        run.bootstrap_t_interval(0.95).expect("128 finite means"),
                        estimate.confidence_interval(0.95).expect("valid level"),
                    )
                },
            ));
        }
    }
    // The calibrated path for an integrable singularity of infinite variance: importance
    // sampling by the power law p(x) = ½x^(−1/2) (x = u²) turns x^(−1/2)·eˣ into 2eˣ, smooth in
    // u, whose 8-replicate t-interval is calibrated. ∫₀¹ x^(−1/2)eˣ dx = √π·erfi(1). At u = 0
    // the sample is the smallest positive float (PowerLaw::lowest_sample), where f/p is still 2.
    if keep("rqmc-power-law-singularity") {
        let base = stream("rqmc-power-law-singularity");
        let sampler = PowerLaw::<F>::new(F::from_f64(0.5)).expect("valid exponent");
        rows.extend(calibrate::<F>(
            "rqmc-power-law-singularity",
            "∫₀¹ x^(−1/2)eˣ by PowerLaw(1/2), 8 scrambles × 512",
            2.925_303_491_814_363,
            seeds,
            base,
            true,
            |s| {
                let mut estimator = ImportanceSampled::new(sampler, |x: F| x.exp() / x.sqrt());
                replicated(
                    &mut estimator,
                    |r| owen_replicate(replicate_seed(base, s), r),
                    8,
                    512,
                )
                .expect("positive counts")
            },
        ));
    }
    // The diagnostic that says so: the replicates' term variances disagree (variance_spread
    // > 1.25) for an integrand of infinite variance, and never for a smooth one.
    if keep("rqmc-unstable-variance") {
        let base = stream("rqmc-unstable-variance");
        let singular = |x: F| F::ONE / x.sqrt();
        rows.push(flag_rate::<F>(
            "rqmc-unstable-variance",
            "∫₀¹ x^(−1/2), 8 scrambles × 512: has_unstable_variance",
            "P(flagged) ≥ 0.85 (one-sided binomial)",
            seeds,
            0.85,
            true,
            |s| {
                let mut estimator = UniformInterval::new(F::ZERO, F::ONE, singular).expect("valid");
                replicated_with_diagnostics(
                    &mut estimator,
                    |r| owen_replicate(replicate_seed(base, s), r),
                    8,
                    512,
                    NonFinitePolicy::Reject,
                )
                .expect("positive counts")
                .has_unstable_variance()
            },
        ));
        let smooth = |x: F| x.exp();
        rows.push(flag_rate::<F>(
            "rqmc-unstable-variance",
            "∫₀¹ eˣ, 8 scrambles × 512: has_unstable_variance",
            "P(flagged) ≤ 0.01 (one-sided binomial)",
            seeds,
            0.01,
            false,
            |s| {
                let mut estimator = UniformInterval::new(F::ZERO, F::ONE, smooth).expect("valid");
                replicated_with_diagnostics(
                    &mut estimator,
                    |r| owen_replicate(replicate_seed(base ^ 1, s), r),
                    8,
                    512,
                    NonFinitePolicy::Reject,
                )
                .expect("positive counts")
                .has_unstable_variance()
            },
        ));
    }
    if keep("stratified-interval") {
        let base = stream("stratified-interval");
        rows.extend(calibrate::<F>(
            "stratified-interval",
            "∫₀¹ eˣ, 128 strata × 2",
            e - 1.0,
            seeds,
            base,
            true,
            |s| {
                StratifiedInterval::new(F::ZERO, F::ONE, 128, 2, |x: F| x.exp())
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(base, s))
            },
        ));
    }
    if keep("antithetic") {
        let base = stream("antithetic");
        rows.extend(calibrate::<F>(
            "antithetic",
            "∫₀¹ eˣ, 500 pairs",
            e - 1.0,
            seeds,
            base,
            true,
            |s| {
                Antithetic::new([F::ZERO], [F::ONE], |p: &[F; 1]| p[0].exp())
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 500)
            },
        ));
    }
    if keep("control-variate") {
        // β is estimated from the same samples: an O(1/N) bias, so no z-score row.
        let base = stream("control-variate");
        rows.extend(calibrate::<F>(
            "control-variate",
            "∫₀¹ eˣ with 1 + x, N=1000",
            e - 1.0,
            seeds,
            base,
            false,
            |s| {
                ControlVariate::new(F::ZERO, F::ONE, |x: F| x.exp(), |x: F| F::ONE + x, 1.5)
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(base, s), 1000)
            },
        ));
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_p_values() {
        assert_eq!(band_p_value(0.95, 0.93, 0.97, 0.01), 1.0);
        assert!((band_p_value(0.91, 0.93, 0.97, 0.01) - upper_tail(2.0)).abs() <= 1e-15);
        assert!((band_p_value(0.99, 0.93, 0.97, 0.01) - upper_tail(2.0)).abs() <= 1e-15);
        assert!(band_p_value(f64::NAN, 0.93, 0.97, 0.01).is_nan());
    }

    #[test]
    fn a_miscalibrated_estimator_is_caught() {
        // Reporting half the true standard error: coverage ≈ 68% and σ̂ ratio ≈ 0.5.
        let rows = calibrate::<f64>("halved", "", 0.5, 1000, 1, true, |s| {
            let mut estimate = UniformInterval::new(0.0f64, 1.0, |x| x)
                .expect("valid")
                .estimate(&mut Pcg32::from_seed_and_index(9, s), 100);
            estimate.variance_of_mean /= 4.0;
            estimate
        });
        assert!(rows[0].p_value < 1e-10, "{:?}", rows[0]);
        assert!(rows[1].p_value < 1e-10, "{:?}", rows[1]);
        assert!(rows[2].p_value > 1e-6, "{:?}", rows[2]);
    }

    /// Prints the rows named in `MC_ROWS` (comma-separated) in quick mode, both precisions:
    /// `MC_ROWS=adaptive-relative cargo test -p xtask --release -- --ignored --nocapture show_rows`.
    #[test]
    #[ignore = "a study: run by hand in release mode"]
    fn show_rows() {
        let names = std::env::var("MC_ROWS").unwrap_or_default();
        let keep = |name: &str| names.split(',').any(|n| n == name);
        for row in rows::<f32>(true, 2026, &keep)
            .into_iter()
            .chain(rows::<f64>(true, 2026, &keep))
        {
            println!(
                "{} [{}] {} {}: {:.4} (p = {:.3e}, n = {})",
                row.sampler, row.params, row.precision, row.test, row.statistic, row.p_value, row.n
            );
        }
    }

    #[test]
    fn a_short_or_wide_interval_is_caught() {
        // The t-interval of 100 uniform terms, and the same interval halved or widened 1.5×.
        let run = |scale: f64| {
            move |s: u64| {
                let estimate = UniformInterval::new(0.0f64, 1.0, |x| x)
                    .expect("valid")
                    .estimate(&mut Pcg32::from_seed_and_index(9, s), 100);
                let t = estimate.confidence_interval(0.95).expect("valid level");
                let half = scale * t.half_width();
                let scaled = ConfidenceInterval {
                    lower: estimate.value - half,
                    upper: estimate.value + half,
                    level: 0.95,
                };
                (estimate.value, scaled, t)
            }
        };
        let same = calibrate_interval::<f64>("same", "", 0.5, 1000, 1, Some(1.1), run(1.0));
        assert!(same.iter().all(|row| row.p_value > 1e-3), "{same:?}");
        let short = calibrate_interval::<f64>("short", "", 0.5, 1000, 1, None, run(0.5));
        assert!(short[0].p_value < 1e-10, "{:?}", short[0]);
        let wide = calibrate_interval::<f64>("wide", "", 0.5, 1000, 1, Some(1.1), run(1.5));
        assert!(wide[2].p_value < 1e-10, "{:?}", wide[2]);
    }

    /// The study behind the bootstrap-t rows: the coverage of the t-interval and of the
    /// bootstrap-t interval over 1000 seeds, and the bootstrap-t's mean width over the t's, for
    /// R replicates of n Owen-scrambled Sobol points (f64):
    /// `cargo test -p xtask --release -- --ignored --nocapture heavy_tail_interval_study`.
    #[test]
    #[ignore = "a study: run by hand in release mode"]
    fn heavy_tail_interval_study() {
        let call = |u: f64| {
            let z: f64 = StandardNormal.sample(u);
            (z.exp() - 1.0).max(0.0)
        };
        let call_truth = 0.5f64.exp() * 0.841_344_746_068_542_9 - 0.5;
        type Integrand<'a> = &'a dyn Fn(f64) -> f64;
        let integrands: [(&str, f64, Integrand); 4] = [
            ("x^(-1/4)", 4.0 / 3.0, &|x: f64| 1.0 / x.sqrt().sqrt()),
            ("call payoff", call_truth, &call),
            ("e^x", std::f64::consts::E - 1.0, &|x: f64| x.exp()),
            ("x^(-1/2)", 2.0, &|x: f64| 1.0 / x.sqrt()),
        ];
        println!("| integrand | R × n | t | bootstrap-t | width / t's |");
        for (name, truth, f) in integrands {
            for (replicates, points) in [(8, 512), (32, 128), (64, 128), (128, 128)] {
                let (mut t_covered, mut covered, mut ratio) = (0, 0, 0.0);
                for seed in 0..1000u64 {
                    let mut estimator = UniformInterval::new(0.0f64, 1.0, f).expect("valid");
                    let run = replicated_with_means(
                        &mut estimator,
                        |r| open_owen_replicate(replicate_seed(seed, 0x5eed), r),
                        replicates,
                        points,
                        NonFinitePolicy::Reject,
                    )
                    .expect("positive counts");
                    let t = run
                        .report
                        .estimate
                        .confidence_interval(0.95)
                        .expect("valid");
                    let bootstrap = run.bootstrap_t_interval(0.95).expect("finite means");
                    t_covered += u32::from(t.contains(truth));
                    covered += u32::from(bootstrap.contains(truth));
                    ratio += bootstrap.half_width() / t.half_width() / 1000.0;
                }
                println!(
                    "| {name} | {replicates} × {points} | {:.3} | {:.3} | {ratio:.3} |",
                    f64::from(t_covered) / 1000.0,
                    f64::from(covered) / 1000.0
                );
            }
        }
    }

    #[test]
    fn an_adaptive_rule_without_margin_is_caught() {
        // Within tolerance in 90% of runs: rejected; in 96%: accepted.
        let rows = calibrate_adaptive::<f64>("short", "", 1000, 1, 100.0, |s| (s % 10 != 0, 100));
        assert!(rows[0].p_value < 1e-3, "{:?}", rows[0]);
        assert_eq!(rows[1].p_value, 1.0);
        let rows = calibrate_adaptive::<f64>("fine", "", 1000, 1, 100.0, |s| (s % 25 != 0, 100));
        assert_eq!(rows[0].p_value, 1.0, "{:?}", rows[0]);
        // Twice the oracle's calls: rejected.
        let rows =
            calibrate_adaptive::<f64>("costly", "", 1000, 1, 100.0, |s| (true, 190 + s % 20));
        assert!(rows[1].p_value < 1e-10, "{:?}", rows[1]);
    }

    #[test]
    fn a_biased_estimator_is_caught() {
        let rows = calibrate::<f64>("biased", "", 0.5, 1000, 1, true, |s| {
            UniformInterval::new(0.0f64, 1.0, |x| x + 0.01)
                .expect("valid")
                .estimate(&mut Pcg32::from_seed_and_index(9, s), 1000)
        });
        assert!(rows[2].p_value < 1e-10, "{:?}", rows[2]);
    }
}
