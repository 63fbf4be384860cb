//! Randomized QMC: R independent randomizations, a t-interval over the replicates.

use mc_core::{Float, UniformSource};

use crate::{Accumulator, Estimate, EstimateError, Estimator, NonFinitePolicy};

/// Runs `estimator` on `replicates` independent randomizations of a point set
/// (`make_source(r)` gives replicate r's source, e.g. an Owen scramble with seed r) with
/// `samples_per_replicate` points each, and treats the R replicate means as i.i.d.:
/// the value is their mean, the error a Student-t interval on R − 1 degrees of freedom.
/// This is the error bar that stays honest for QMC, where points within one replicate are
/// not independent. Zero replicates or zero points give the estimate of 0 samples (value 0,
/// variance +∞, [`Estimate::is_trustworthy`] false), as `estimate(source, 0)` does everywhere.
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
    mut make_source: M,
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
    if replicates == 0 || samples_per_replicate == 0 {
        // No terms: the estimate of 0 samples, as from every estimator (value 0, variance +∞,
        // not trustworthy), rather than R replicate means of nothing with a zero variance.
        return Ok(Accumulator::new().estimate_with(policy));
    }
    let mut replicate_means = Accumulator::new();
    let mut non_finite = 0;
    for replicate in 0..replicates {
        let mut source = make_source(replicate);
        let mut inside = Accumulator::new();
        estimator.accumulate(&mut source, 0, samples_per_replicate, &mut inside);
        non_finite += inside.non_finite_count();
        replicate_means.push(inside.estimate_with(policy).value);
    }
    let mut estimate = replicate_means.estimate_with(policy);
    estimate.non_finite += non_finite;
    Ok(estimate)
}
