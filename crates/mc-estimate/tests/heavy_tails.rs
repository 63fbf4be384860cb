//! Heavy tails under RQMC: the replicates' skewness diagnostic, exact on known replicate means,
//! and flagging the integrands whose t-intervals under-cover (x^(−1/2) at the cube's edge, a
//! call payoff after an inverse-normal map) far more often than a smooth one.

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
    // Today's t-interval under-covers on both heavy tails (the rows in `cargo xtask validate`
    // record the coverage): this test pins the diagnosis, not a fix.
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
