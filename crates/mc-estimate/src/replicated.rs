//! Randomized QMC: R independent randomizations, a t-interval over the replicates (and, with
//! the means kept, the bootstrap-t interval for heavy tails, `bootstrap_t_interval`).

#[cfg(feature = "alloc")]
use alloc::vec::Vec;

use mc_core::{Float, UniformSource};

#[cfg(feature = "alloc")]
use crate::ConfidenceInterval;
use crate::{Accumulator, Estimate, EstimateError, Estimator, NonFinitePolicy};

/// Runs `estimator` on `replicates` independent randomizations of a point set
/// (`make_source(r)` gives replicate r's source, e.g. an Owen scramble seeded by
/// `mc_qmc::replicate_seed(seed, r)`, which derives every replicate's scramble from one seed
/// without the collisions of hand-made seeds such as `seed + r`) with
/// `samples_per_replicate` points each, and treats the R replicate means as i.i.d.:
/// the value is their mean, the error a Student-t interval on R − 1 degrees of freedom.
/// This is the error bar that stays honest for QMC, where points within one replicate are
/// not independent, as long as the replicate means are near normal: on an integrand unbounded
/// at the cube's edge, 8 replicates' t-interval covers only 85–87% of the time.
/// [`replicated_with_diagnostics`] says when an interval is fragile, and `replicated_with_means`
/// gives the bootstrap-t interval that holds there over 128 replicates. Zero replicates or zero points give the estimate of 0 samples (value 0,
/// variance +∞, [`Estimate::is_trustworthy`] false), as `estimate(source, 0)` does everywhere.
///
/// ```
/// use mc_estimate::{replicated, UniformInterval};
/// use mc_qmc::{replicate_seed, Sequence, Sobol, SobolScramble};
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x.exp()).unwrap();
/// let scramble = |r| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(2026, r)));
/// let estimate = replicated(&mut estimator, scramble, 8, 256).unwrap();
/// assert!((estimate.value - (1f64.exp() - 1.0)).abs() <= 6.0 * estimate.standard_error());
/// ```
///
/// Sources that are QMC sequences should be built to fail rather than fall back when the
/// estimator needs more dimensions or points than the set has (`mc_qmc::Sequence::strict`):
/// the out-of-range coordinates are then NaN, and under the default
/// [`NonFinitePolicy::Reject`] the estimate reports itself untrustworthy.
///
/// ```
/// use mc_estimate::{replicated, UniformInterval};
/// use mc_rng::Pcg32;
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
/// let estimate = replicated(&mut estimator, |r| Pcg32::from_seed_and_index(9, r), 16, 1024).unwrap();
/// assert_eq!(estimate.degrees_of_freedom, 15);
/// assert!((estimate.value - 0.5).abs() <= 6.0 * estimate.standard_error());
/// ```
pub fn replicated<F, E, S, M>(
    estimator: &mut E,
    make_source: M,
    replicates: u64,
    samples_per_replicate: u64,
) -> Result<Estimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    replicated_with(
        estimator,
        make_source,
        replicates,
        samples_per_replicate,
        NonFinitePolicy::Reject,
    )
}

/// [`replicated`] under a chosen [`NonFinitePolicy`]: each replicate's mean is taken under the
/// policy, and the estimate reports the total count of non-finite terms over all replicates
/// (under [`NonFinitePolicy::Reject`], one makes the estimate untrustworthy).
pub fn replicated_with<F, E, S, M>(
    estimator: &mut E,
    make_source: M,
    replicates: u64,
    samples_per_replicate: u64,
    policy: NonFinitePolicy,
) -> Result<Estimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    replicated_with_diagnostics(
        estimator,
        make_source,
        replicates,
        samples_per_replicate,
        policy,
    )
    .map(|report| report.estimate)
}

/// A replicated (RQMC) estimate with a diagnostic of how far its t-interval can be trusted.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct ReplicatedEstimate {
    /// The estimate: the same as [`replicated_with`] gives.
    pub estimate: Estimate,
    /// The replicate means' adjusted sample skewness
    /// G₁ = √(R(R − 1))/(R − 2) · m₃/m₂^(3/2); NaN for fewer than 3 replicates or equal means.
    /// Strongly right-skewed replicates (an integrand unbounded at the edge of the cube, a
    /// payoff after an inverse-normal map) make the t-interval under-cover, with the misses
    /// on the side of the tail.
    pub skewness: f64,
    /// The largest replicate's within-replicate sample variance of the terms over the mean of
    /// the R of them, in [1, R]; NaN for fewer than 2 replicates or 2 points per replicate.
    ///
    /// Each replicate estimates the same term variance σ² from its own points. For a
    /// finite-variance integrand the R estimates agree more and more closely as points are
    /// added (within 0.1% for a smooth one at 512 points; within 15% for a call payoff after Φ⁻¹
    /// or x^(−1/4) at 4096). For an integrand of infinite variance, such as x^(−1/2) at the edge
    /// of the cube, σ² does not exist: each replicate's estimate is dominated by its point
    /// nearest the singularity and they never agree (the largest is typically twice the
    /// others' mean at any number of points). Then no variance-based interval can be
    /// calibrated, and [`ReplicatedEstimate::has_unstable_variance`] says so.
    pub variance_spread: f64,
}

impl ReplicatedEstimate {
    /// The standard error of [`ReplicatedEstimate::skewness`] for normal replicate means,
    /// √(6R(R − 1)/((R − 2)(R + 1)(R + 3))); NaN for fewer than 3 replicates.
    pub fn skewness_standard_error(&self) -> f64 {
        let r = self.estimate.samples as f64;
        if self.estimate.samples < 3 {
            return f64::NAN;
        }
        libm::sqrt(6.0 * r * (r - 1.0) / ((r - 2.0) * (r + 1.0) * (r + 3.0)))
    }

    /// Whether the t-interval is fragile, its coverage possibly well below the nominal level:
    /// the replicates' skewness is more than two of its standard errors from 0 (or cannot be
    /// computed), or their term variances disagree
    /// ([`ReplicatedEstimate::has_unstable_variance`]). A false alarm for normal replicate means
    /// about 5% of the time (from the skewness).
    ///
    /// What to do then: for a finite-variance heavy tail, run 128 replicates (fewer points
    /// each, for the same budget) with `replicated_with_means` and take their bootstrap-t
    /// interval (`ReplicateMeans::bootstrap_t_interval`, feature `alloc`): calibrated on
    /// x^(−1/4) and on a call payoff after Φ⁻¹, where the t-interval over 8 replicates covers
    /// 85–87%. For infinite variance ([`ReplicatedEstimate::has_unstable_variance`]), no
    /// interval is calibrated: change variables, e.g. importance-sample an x^(−1/2) singularity
    /// by `mc_inversion::PowerLaw` with exponent 1/2.
    pub fn is_fragile(&self) -> bool {
        !(libm::fabs(self.skewness) <= 2.0 * self.skewness_standard_error())
            || self.has_unstable_variance()
    }

    /// Whether the replicates' within-replicate term variances disagree by more than a quarter:
    /// [`ReplicatedEstimate::variance_spread`] above 1.25 (or NaN). The signature of an
    /// integrand of infinite variance (x^(−1/2) at the cube's edge: flagged in 91–97% of runs of
    /// 8 replicates of 128 to 2048 points), or of a tail too heavy for the points taken (a call
    /// payoff after Φ⁻¹, x^(−1/4): flagged in half to two thirds of the runs at 512 points,
    /// about 30% at 2048), whose t-intervals under-cover too; never flagged for a smooth
    /// integrand, whose replicates agree to far better than that (spread 1.00x).
    pub fn has_unstable_variance(&self) -> bool {
        !(self.variance_spread <= 1.25)
    }

    /// Whether the estimate and its interval can be relied on: [`Estimate::is_trustworthy`]
    /// (terms finite, or accepted by the policy) and not [`ReplicatedEstimate::is_fragile`].
    pub fn is_trustworthy(&self) -> bool {
        self.estimate.is_trustworthy() && !self.is_fragile()
    }
}

/// [`replicated_with`], with the replicate means' skewness as a diagnostic
/// ([`ReplicatedEstimate`]). The skewness is accumulated on the fly (Terriberry's update), so
/// no replicate mean is stored.
///
/// ```
/// use mc_estimate::{replicated_with_diagnostics, NonFinitePolicy, UniformInterval};
/// use mc_rng::Pcg32;
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap();
/// let report = replicated_with_diagnostics(
///     &mut estimator, |r| Pcg32::from_seed_and_index(9, r), 16, 1024, NonFinitePolicy::Reject,
/// ).unwrap();
/// assert!(report.skewness.abs() <= 4.0 * report.skewness_standard_error());
/// ```
pub fn replicated_with_diagnostics<F, E, S, M>(
    estimator: &mut E,
    make_source: M,
    replicates: u64,
    samples_per_replicate: u64,
    policy: NonFinitePolicy,
) -> Result<ReplicatedEstimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    replicate_loop(
        estimator,
        make_source,
        replicates,
        samples_per_replicate,
        policy,
        |_| {},
    )
}

/// A replicated run's report with its replicate means kept, for intervals that need them
/// ([`ReplicateMeans::bootstrap_t_interval`]).
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct ReplicateMeans {
    /// The report: the same as [`replicated_with_diagnostics`] gives.
    pub report: ReplicatedEstimate,
    /// Replicate r's mean under the policy, in replicate order (empty for zero replicates or
    /// zero points).
    pub means: Vec<f64>,
}

#[cfg(feature = "alloc")]
impl ReplicateMeans {
    /// The bootstrap-t interval at `level` over the replicate means, from
    /// [`crate::BOOTSTRAP_RESAMPLES`] resamples ([`crate::bootstrap_t_interval`]): the interval
    /// for heavy tails, calibrated where the t-interval is fragile once there are 128
    /// replicates.
    pub fn bootstrap_t_interval(&self, level: f64) -> Result<ConfidenceInterval, EstimateError> {
        crate::bootstrap_t_interval(&self.means, level, crate::BOOTSTRAP_RESAMPLES)
    }
}

/// [`replicated_with_diagnostics`], keeping the replicate means ([`ReplicateMeans`]) for the
/// bootstrap-t interval. The report is the same, bit for bit.
///
/// ```
/// use mc_estimate::{replicated_with_means, NonFinitePolicy, UniformInterval};
/// use mc_qmc::{replicate_seed, Sequence, Sobol, SobolScramble};
/// // ∫₀¹ x^(−1/4) dx = 4/3, unbounded at 0: 128 replicates of 128 points, bootstrap-t.
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| 1.0 / x.sqrt().sqrt()).unwrap();
/// let scramble = |r| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(7, r)));
/// let run = replicated_with_means(&mut estimator, scramble, 128, 128, NonFinitePolicy::Reject)
///     .unwrap();
/// let interval = run.bootstrap_t_interval(0.95).unwrap();
/// assert_eq!(run.means.len(), 128);
/// assert!(interval.upper - run.report.estimate.value > run.report.estimate.value - interval.lower);
/// ```
#[cfg(feature = "alloc")]
pub fn replicated_with_means<F, E, S, M>(
    estimator: &mut E,
    make_source: M,
    replicates: u64,
    samples_per_replicate: u64,
    policy: NonFinitePolicy,
) -> Result<ReplicateMeans, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    let mut means = Vec::new();
    let report = replicate_loop(
        estimator,
        make_source,
        replicates,
        samples_per_replicate,
        policy,
        |mean| means.push(mean),
    )?;
    Ok(ReplicateMeans { report, means })
}

/// The loop of [`replicated_with_diagnostics`], handing each replicate's mean to `keep`.
fn replicate_loop<F, E, S, M>(
    estimator: &mut E,
    mut make_source: M,
    replicates: u64,
    samples_per_replicate: u64,
    policy: NonFinitePolicy,
    mut keep: impl FnMut(f64),
) -> Result<ReplicatedEstimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    if replicates == 0 || samples_per_replicate == 0 {
        // No terms: the estimate of 0 samples, as from every estimator (value 0, variance +∞,
        // not trustworthy), rather than R replicate means of nothing with a zero variance.
        return Ok(ReplicatedEstimate {
            estimate: Accumulator::new().to_estimate_with(policy),
            skewness: f64::NAN,
            variance_spread: f64::NAN,
        });
    }
    let mut replicate_means = Accumulator::new();
    let mut non_finite = 0;
    // Terriberry's streaming central moments of the replicate means.
    let (mut count, mut mean, mut m2, mut m3) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    // The within-replicate term variances: their sum and largest.
    let (mut variance_sum, mut variance_max) = (0.0f64, 0.0f64);
    for replicate in 0..replicates {
        let mut source = make_source(replicate);
        let mut inside = Accumulator::new();
        estimator.accumulate(&mut source, 0, samples_per_replicate, &mut inside);
        non_finite += inside.non_finite_count();
        let term_variance = inside.sample_variance();
        variance_sum += term_variance;
        variance_max = if term_variance > variance_max || term_variance.is_nan() {
            term_variance
        } else {
            variance_max
        };
        let value = inside.to_estimate_with(policy).value;
        replicate_means.push(value);
        keep(value);
        if value.is_finite() {
            let previous = count;
            count += 1.0;
            let delta = value - mean;
            let delta_n = delta / count;
            let term = delta * delta_n * previous;
            mean += delta_n;
            m3 += term * delta_n * (count - 2.0) - 3.0 * delta_n * m2;
            m2 += term;
        }
    }
    let mut estimate = replicate_means.to_estimate_with(policy);
    estimate.non_finite += non_finite;
    let skewness = if count >= 3.0 && m2 > 0.0 {
        let g1 = libm::sqrt(count) * m3 / (m2 * libm::sqrt(m2));
        g1 * libm::sqrt(count * (count - 1.0)) / (count - 2.0)
    } else {
        f64::NAN
    };
    let variance_spread = if replicates >= 2 && variance_sum > 0.0 {
        variance_max * replicates as f64 / variance_sum
    } else if replicates >= 2 && variance_sum == 0.0 {
        // Every replicate exact: they agree.
        1.0
    } else {
        f64::NAN
    };
    Ok(ReplicatedEstimate {
        estimate,
        skewness,
        variance_spread,
    })
}
