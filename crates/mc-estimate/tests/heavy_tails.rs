//! Heavy tails under RQMC: the replicates' skewness diagnostic, exact on known replicate means,
//! and flagging the integrands whose t-intervals under-cover (x^(−1/2) at the cube's edge, a
//! call payoff after an inverse-normal map) far more often than a smooth one; the bootstrap-t
//! interval that covers them over many replicates.

use mc_core::UniformSource;
use mc_estimate::*;
use mc_inversion::StandardNormal;
use mc_qmc::{Sequence, Sobol, SobolScramble};

/// A source whose every coordinate is one constant: replicate r's mean of x is exactly it.
struct Constant(f64);
impl UniformSource<f64> for Constant {
    fn start_sample(&mut self, _index: u64) {}
    fn next_1d(&mut self) -> f64 {
        self.0
    }
}

#[test]
fn skewness_is_the_adjusted_sample_skewness_of_the_replicate_means() {
    let values = [0.1, 0.2, 0.25, 0.3, 0.9];
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
    let report = replicated_with_diagnostics(
        &mut estimator,
        |r| Constant(values[r as usize]),
        5,
        3,
        NonFinitePolicy::Reject,
    )
    .unwrap();
    // Two-pass reference.
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let m2 = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let m3 = values.iter().map(|v| (v - mean).powi(3)).sum::<f64>() / n;
    let expected = m3 / m2.powf(1.5) * (n * (n - 1.0)).sqrt() / (n - 2.0);
    assert!(
        (report.skewness - expected).abs() <= 1e-12,
        "{} vs {expected}",
        report.skewness
    );
    assert!(expected > 1.5);
    assert_eq!(report.estimate.samples, 5);
    assert!((report.estimate.value - mean).abs() <= 1e-15);
    // SE for R = 5: √(6·5·4/(3·6·8)) = √(120/144).
    assert!((report.skewness_standard_error() - (120.0f64 / 144.0).sqrt()).abs() <= 1e-15);
    // Equal means: no skewness to speak of, and fragile (it cannot be judged).
    let flat = replicated_with_diagnostics(
        &mut estimator,
        |_| Constant(0.5),
        4,
        3,
        NonFinitePolicy::Reject,
    )
    .unwrap();
    assert!(flat.skewness.is_nan() && flat.is_fragile());
}

/// Replicate r's source: coordinates 0 and (r + 1)/4 at even and odd indices.
struct Alternating {
    high: f64,
    index: u64,
}
impl UniformSource<f64> for Alternating {
    fn start_sample(&mut self, index: u64) {
        self.index = index;
    }
    fn next_1d(&mut self) -> f64 {
        if self.index.is_multiple_of(2) {
            0.0
        } else {
            self.high
        }
    }
}

#[test]
fn variance_spread_is_the_largest_term_variance_over_their_mean() {
    // Two points per replicate, 0 and h_r = (r + 1)/4: s_r² = h_r²/2 ∝ 1, 4, 9, so the spread
    // is 9·3/14.
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
    let report = replicated_with_diagnostics(
        &mut estimator,
        |r| Alternating {
            high: (r + 1) as f64 / 4.0,
            index: 0,
        },
        3,
        2,
        NonFinitePolicy::Reject,
    )
    .unwrap();
    assert!(
        (report.variance_spread - 27.0 / 14.0).abs() <= 1e-12,
        "{report:?}"
    );
    assert!(report.has_unstable_variance() && report.is_fragile() && !report.is_trustworthy());
    // Exact replicates agree; one point per replicate has no term variance to compare.
    let exact = replicated_with_diagnostics(
        &mut estimator,
        |_| Constant(0.5),
        4,
        3,
        NonFinitePolicy::Reject,
    )
    .unwrap();
    assert_eq!(exact.variance_spread, 1.0);
    let single = replicated_with_diagnostics(
        &mut estimator,
        |r| Constant(r as f64 / 8.0),
        4,
        1,
        NonFinitePolicy::Reject,
    )
    .unwrap();
    assert!(single.variance_spread.is_nan() && single.has_unstable_variance());
}

/// The reports of 200 seeds, each 8 replicates of `points` Owen-scrambled Sobol points of `f`
/// on [0, 1), the replicate scrambles derived from the seed.
fn reports(points: u64, f: impl Fn(f64) -> f64 + Copy) -> Vec<ReplicatedEstimate> {
    (0..200u64)
        .map(|seed| {
            let mut estimator = UniformInterval::new(0.0f64, 1.0, f).unwrap();
            replicated_with_diagnostics(
                &mut estimator,
                |r| {
                    Sequence::strict(Sobol::new(
                        SobolScramble::Owen,
                        mc_qmc::replicate_seed(seed, r),
                    ))
                },
                8,
                points,
                NonFinitePolicy::Reject,
            )
            .unwrap()
        })
        .collect()
}

/// The fraction of `reports` for which `holds` is true.
fn fraction(reports: &[ReplicatedEstimate], holds: impl Fn(&ReplicatedEstimate) -> bool) -> f64 {
    reports.iter().filter(|&report| holds(report)).count() as f64 / reports.len() as f64
}

/// The fraction of 200 seeds whose 8 replicates of 512 Owen-scrambled Sobol points are flagged
/// fragile, and the fraction whose t-interval covers `truth`.
fn fragile_and_covered(truth: f64, f: impl Fn(f64) -> f64 + Copy) -> (f64, f64) {
    let reports = reports(512, f);
    let covers = |report: &ReplicatedEstimate| {
        report
            .estimate
            .confidence_interval(0.95)
            .unwrap()
            .contains(truth)
    };
    (
        fraction(&reports, ReplicatedEstimate::is_fragile),
        fraction(&reports, covers),
    )
}

#[test]
fn the_diagnostic_flags_heavy_tails_and_not_smooth_integrands() {
    let (smooth_fragile, smooth_covered) = fragile_and_covered(1f64.exp() - 1.0, |x: f64| x.exp());
    let (edge_fragile, edge_covered) = fragile_and_covered(2.0, |x: f64| 1.0 / x.sqrt());
    let normal_cdf_1 = 0.841_344_746_068_542_9;
    let call = (0.5f64).exp() * normal_cdf_1 - 0.5;
    let (call_fragile, call_covered) = fragile_and_covered(call, |u: f64| {
        let z: f64 = StandardNormal.sample(u);
        (z.exp() - 1.0).max(0.0)
    });
    println!(
        "fragile / covered: smooth {smooth_fragile} / {smooth_covered}, x^(-1/2) {edge_fragile} / {edge_covered}, call {call_fragile} / {call_covered}"
    );
    // Normal replicate means are flagged about 5% of the time (binomial, 200 seeds: ≤ 12% at
    // a false-alarm rate below 10⁻⁴); the heavy tails far more often.
    assert!(smooth_fragile <= 0.12);
    assert!(edge_fragile >= 0.3 && call_fragile >= 0.2);
    // The t-interval over 8 replicates under-covers on both heavy tails (the rows in `cargo
    // xtask validate` record the coverage): this test pins the diagnosis. The fix, many
    // replicates and the bootstrap-t, is tested below.
    assert!(smooth_covered >= 0.9);
    assert!(edge_covered <= 0.9 && call_covered <= 0.93);
}

/// The fraction of 200 seeds (8 replicates of `points` Owen-scrambled Sobol points) whose term
/// variances disagree ([`ReplicatedEstimate::has_unstable_variance`]), and whose interval is
/// flagged fragile.
fn unstable(points: u64, f: impl Fn(f64) -> f64 + Copy) -> (f64, f64) {
    let reports = reports(points, f);
    for report in &reports {
        assert_eq!(report.is_trustworthy(), !report.is_fragile());
    }
    (
        fraction(&reports, ReplicatedEstimate::has_unstable_variance),
        fraction(&reports, ReplicatedEstimate::is_fragile),
    )
}

#[test]
fn infinite_variance_is_flagged_and_smooth_integrands_are_not() {
    // Measured (200 seeds, 8 replicates): x^(−1/2) is flagged in 97%, 96%, 91% of runs at 128,
    // 512, 2048 points; e^x and a peak 1/(0.01 + (x − 0.3)²) never (their spread is 1.00x).
    // The finite-variance heavy tails, whose t-intervals also under-cover, are flagged in 81%,
    // 53%, 32% (x^(−1/4)) and 92%, 67%, 29% (call payoff after Φ⁻¹) of runs.
    for points in [128, 1024] {
        let (edge, edge_fragile) = unstable(points, |x: f64| 1.0 / x.sqrt());
        let (smooth, _) = unstable(points, |x: f64| x.exp());
        let (peak, _) = unstable(points, |x: f64| 1.0 / (0.01 + (x - 0.3) * (x - 0.3)));
        println!(
            "{points} points: unstable variance x^(-1/2) {edge} (fragile {edge_fragile}), e^x {smooth}, peak {peak}"
        );
        assert!(
            edge >= 0.85 && edge_fragile >= edge,
            "{edge} {edge_fragile}"
        );
        assert_eq!(smooth, 0.0);
        assert_eq!(peak, 0.0);
    }
}

/// Right-skewed replicate means: 15 near 1 and one far out.
const SKEWED: [f64; 16] = [
    1.0, 1.02, 0.97, 1.01, 0.99, 1.03, 0.98, 1.0, 1.04, 0.96, 1.01, 0.99, 1.0, 1.02, 0.98, 1.9,
];

#[test]
fn bootstrap_t_errors_carry_the_values() {
    assert_eq!(
        bootstrap_t_interval(&SKEWED, 1.0, BOOTSTRAP_RESAMPLES),
        Err(EstimateError::InvalidConfidenceLevel { level: 1.0 })
    );
    assert!(matches!(
        bootstrap_t_interval(&SKEWED, f64::NAN, BOOTSTRAP_RESAMPLES),
        Err(EstimateError::InvalidConfidenceLevel { level }) if level.is_nan()
    ));
    assert_eq!(
        bootstrap_t_interval(&[1.0], 0.95, BOOTSTRAP_RESAMPLES),
        Err(EstimateError::TooFewReplicates {
            replicates: 1,
            minimum: 2
        })
    );
    // At 95%, (B + 1)·0.025 ≥ 1 needs B ≥ 39.
    let too_few = bootstrap_t_interval(&SKEWED, 0.95, 38).unwrap_err();
    assert_eq!(
        too_few,
        EstimateError::TooFewResamples {
            resamples: 38,
            minimum: 39
        }
    );
    assert_eq!(
        too_few.to_string(),
        "38 bootstrap resamples: this level needs at least 39"
    );
    assert!(bootstrap_t_interval(&SKEWED, 0.95, 39).is_ok());
    assert!(matches!(
        bootstrap_t_interval(&[1.0, 2.0, f64::NAN], 0.95, BOOTSTRAP_RESAMPLES),
        Err(EstimateError::NonFiniteReplicateMean { index: 2, mean }) if mean.is_nan()
    ));
    assert_eq!(
        bootstrap_t_interval(&[1.0, f64::INFINITY], 0.95, BOOTSTRAP_RESAMPLES),
        Err(EstimateError::NonFiniteReplicateMean {
            index: 1,
            mean: f64::INFINITY
        })
    );
}

#[test]
fn bootstrap_t_is_a_pure_function_that_follows_the_means() {
    let interval = bootstrap_t_interval(&SKEWED, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert_eq!(
        interval,
        bootstrap_t_interval(&SKEWED, 0.95, BOOTSTRAP_RESAMPLES).unwrap()
    );
    // Doubling and negating the means are exact in floating point, and so is the interval's
    // answer to them: doubled, and mirrored.
    let doubled: Vec<f64> = SKEWED.iter().map(|y| 2.0 * y).collect();
    let twice = bootstrap_t_interval(&doubled, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert_eq!(
        (twice.lower, twice.upper),
        (2.0 * interval.lower, 2.0 * interval.upper)
    );
    let negated: Vec<f64> = SKEWED.iter().map(|y| -y).collect();
    let mirrored = bootstrap_t_interval(&negated, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert_eq!(
        (mirrored.lower, mirrored.upper),
        (-interval.upper, -interval.lower)
    );
    // Shifted by 1000: the same interval moved, up to the shift's rounding.
    let shifted: Vec<f64> = SKEWED.iter().map(|y| y + 1000.0).collect();
    let moved = bootstrap_t_interval(&shifted, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert!((moved.lower - 1000.0 - interval.lower).abs() <= 1e-10);
    assert!((moved.upper - 1000.0 - interval.upper).abs() <= 1e-10);
    // The one far mean pulls the interval up: it reaches further above the mean than below,
    // where the t-interval is symmetric.
    let mean = SKEWED.iter().sum::<f64>() / 16.0;
    assert!(interval.contains(mean));
    assert!(
        interval.upper - mean > 1.5 * (mean - interval.lower),
        "{interval:?}"
    );
    // Equal means: the interval is the point; two means: no spread to studentize by.
    let point = bootstrap_t_interval(&[0.5; 8], 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert_eq!((point.lower, point.upper), (0.5, 0.5));
    let two = bootstrap_t_interval(&[0.0, 1.0], 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    assert_eq!((two.lower, two.upper), (f64::NEG_INFINITY, f64::INFINITY));
}

#[test]
fn bootstrap_t_is_the_t_interval_on_normal_means() {
    // 64 means at the normal quantiles Φ⁻¹((i + ½)/64): symmetric, no tail. The bootstrap-t
    // interval is then close to the t-interval on both sides: within 15%, the Monte Carlo
    // error of the 25th of 999 resampled t* (about ±4%) with room (measured: +7% and +11%).
    let means: Vec<f64> = (0..64)
        .map(|i| StandardNormal.sample((i as f64 + 0.5) / 64.0))
        .collect();
    let mut estimate = Accumulator::new();
    for &y in &means {
        estimate.push(y);
    }
    let t = estimate.to_estimate().confidence_interval(0.95).unwrap();
    let bootstrap = bootstrap_t_interval(&means, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
    let mean = estimate.to_estimate().value;
    for (b, t) in [
        (bootstrap.upper - mean, t.upper - mean),
        (mean - bootstrap.lower, mean - t.lower),
    ] {
        assert!((b / t - 1.0).abs() <= 0.15, "{bootstrap:?}: {b} vs {t}");
    }
}

#[test]
fn replicated_with_means_keeps_the_means_of_the_same_report() {
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| 1.0 / x.sqrt().sqrt()).unwrap();
    let scramble = |r| {
        Sequence::strict(Sobol::new(
            SobolScramble::Owen,
            mc_qmc::replicate_seed(5, r),
        ))
    };
    let run =
        replicated_with_means(&mut estimator, scramble, 12, 64, NonFinitePolicy::Reject).unwrap();
    let report =
        replicated_with_diagnostics(&mut estimator, scramble, 12, 64, NonFinitePolicy::Reject)
            .unwrap();
    assert_eq!(run.report, report);
    assert_eq!(run.means.len(), 12);
    for (r, &mean) in run.means.iter().enumerate() {
        let one = replicated(&mut estimator, |_| scramble(r as u64), 1, 64).unwrap();
        assert_eq!(mean, one.value);
    }
    let empty =
        replicated_with_means(&mut estimator, scramble, 0, 64, NonFinitePolicy::Reject).unwrap();
    assert!(empty.means.is_empty());
    assert_eq!(
        empty.bootstrap_t_interval(0.95),
        Err(EstimateError::TooFewReplicates {
            replicates: 0,
            minimum: 2
        })
    );
}

/// The fraction of 200 seeds whose interval over 128 replicates of 128 Owen-scrambled Sobol
/// points of x^(−1/4) covers 4/3, for the bootstrap-t and the t-interval, and the fraction
/// that misses below the truth (the side of the tail).
#[test]
fn bootstrap_t_over_many_replicates_covers_a_quarter_root_singularity() {
    let truth = 4.0 / 3.0;
    let (mut covered, mut below) = (0u32, 0u32);
    let seeds = 200u64;
    for seed in 0..seeds {
        let mut estimator =
            UniformInterval::new(0.0f64, 1.0, |x: f64| 1.0 / x.sqrt().sqrt()).unwrap();
        let run = replicated_with_means(
            &mut estimator,
            |r| {
                Sequence::strict(Sobol::new(
                    SobolScramble::Owen,
                    mc_qmc::replicate_seed(1000 + seed, r),
                ))
            },
            128,
            128,
            NonFinitePolicy::Reject,
        )
        .unwrap();
        let interval = run.bootstrap_t_interval(0.95).unwrap();
        covered += u32::from(interval.contains(truth));
        below += u32::from(interval.upper < truth);
    }
    let coverage = f64::from(covered) / seeds as f64;
    println!("bootstrap-t, 128 × 128, x^(-1/4): coverage {coverage}, {below} below");
    // Measured 0.933–0.945 over three sets of 1000 seeds (8 × 512 t-intervals: 0.85): over 200,
    // below 0.885 has probability < 10⁻³ (binomial, σ = 0.017). The misses fall mostly below
    // the truth, on the tail's side: 4% of runs (39–45 of 1000); more than 18 of 200 has
    // probability < 10⁻³.
    assert!(coverage >= 0.885, "{coverage}");
    assert!(below <= 18, "{below}");
}
