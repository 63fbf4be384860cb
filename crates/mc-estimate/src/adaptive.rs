//! Run until the confidence half-width meets the target, or the budget runs out.

use mc_core::{Float, UniformSource};

use crate::{Accumulator, Estimate, EstimateError, Estimator, NonFinitePolicy};

/// When to stop: the half-width of the `confidence_level` interval is at most
/// max(`absolute_tolerance`, `relative_tolerance`·|mean|), checked after every batch, or
/// `max_samples` terms have been spent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoppingRule {
    /// The absolute half-width target (≥ 0).
    pub absolute_tolerance: f64,
    /// The relative half-width target (≥ 0).
    pub relative_tolerance: f64,
    /// The interval's confidence level, in (0, 1). Default 0.95.
    pub confidence_level: f64,
    /// The sample budget. Default 10⁸.
    pub max_samples: u64,
    /// Terms per batch between checks (for replicated runs: the first batch per replicate,
    /// then doubled each round, so QMC points stay in powers of 2). Default 1024.
    pub batch_size: u64,
    /// What to do with NaN and ±∞ terms. Default [`NonFinitePolicy::Reject`]: the run stops
    /// with [`EstimateError::NonFiniteTerms`] at the first look that sees one, and never
    /// reports convergence.
    pub non_finite: NonFinitePolicy,
}

impl StoppingRule {
    /// A rule with the given tolerances, 95% confidence, a budget of 10⁸ and batches of 1024.
    /// Errors if a tolerance is negative or NaN, or both are 0.
    pub fn new(absolute_tolerance: f64, relative_tolerance: f64) -> Result<Self, EstimateError> {
        let rule = Self {
            absolute_tolerance,
            relative_tolerance,
            confidence_level: 0.95,
            max_samples: 100_000_000,
            batch_size: 1024,
            non_finite: NonFinitePolicy::Reject,
        };
        rule.validate()?;
        Ok(rule)
    }

    fn validate(&self) -> Result<(), EstimateError> {
        let tolerances_valid = self.absolute_tolerance >= 0.0
            && self.relative_tolerance >= 0.0
            && (self.absolute_tolerance > 0.0 || self.relative_tolerance > 0.0);
        if !tolerances_valid {
            return Err(EstimateError::InvalidTolerance);
        }
        if !(self.confidence_level > 0.0 && self.confidence_level < 1.0) {
            return Err(EstimateError::InvalidConfidenceLevel);
        }
        if self.batch_size == 0 {
            return Err(EstimateError::ZeroCount {
                what: "samples per batch",
            });
        }
        if self.max_samples == 0 {
            return Err(EstimateError::ZeroCount {
                what: "samples in the budget",
            });
        }
        Ok(())
    }

    /// Under [`NonFinitePolicy::Reject`], the error for `count` non-finite terms out of
    /// `evaluated`.
    fn check_non_finite(&self, count: u64, evaluated: u64) -> Result<(), EstimateError> {
        if count > 0 && self.non_finite == NonFinitePolicy::Reject {
            return Err(EstimateError::NonFiniteTerms { count, evaluated });
        }
        Ok(())
    }

    /// The target half-width for an estimate with this mean.
    pub fn target(&self, mean: f64) -> f64 {
        self.absolute_tolerance
            .max(self.relative_tolerance * mean.abs())
    }

    /// The half-width (exactly [`Estimate::half_width`]) and whether it meets the target.
    /// The critical value is taken from `critical` when it was computed for the same degrees
    /// of freedom (a replicated run keeps R − 1 throughout, and the t quantile costs far more
    /// than a batch of points); otherwise it is computed and kept there.
    fn is_met(
        &self,
        estimate: &Estimate,
        critical: &mut Option<(u64, f64)>,
    ) -> Result<(f64, bool), EstimateError> {
        let critical_value = match *critical {
            Some((degrees_of_freedom, value))
                if degrees_of_freedom == estimate.degrees_of_freedom =>
            {
                value
            }
            _ => {
                let value = estimate.critical_value(self.confidence_level)?;
                *critical = Some((estimate.degrees_of_freedom, value));
                value
            }
        };
        let standard_error = estimate.standard_error();
        // As in Estimate::half_width: a known-exact estimate has a zero-width interval.
        let half_width = if standard_error == 0.0 {
            0.0
        } else {
            critical_value * standard_error
        };
        // Written so that a NaN half-width or mean never counts as converged, nor an estimate
        // that is not trustworthy.
        let met = estimate.samples >= 2
            && estimate.is_trustworthy()
            && half_width <= self.target(estimate.value);
        Ok((half_width, met))
    }
}

/// The result of an adaptive run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveEstimate {
    /// The estimate at the stop.
    pub estimate: Estimate,
    /// The confidence half-width at the stop.
    pub half_width: f64,
    /// True only if the half-width met the target; false when the budget ran out first.
    pub converged: bool,
}

/// Adds batches of `rule.batch_size` terms until the rule is met or the budget is spent.
///
/// ```
/// use mc_estimate::{run_until, StoppingRule, UniformInterval};
/// use mc_rng::Pcg32;
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x * x).unwrap();
/// let rule = StoppingRule::new(0.0, 1e-3).unwrap();
/// let result = run_until(&mut estimator, &mut Pcg32::new(1, 1), &rule).unwrap();
/// assert!(result.converged);
/// assert!(result.half_width <= 1e-3 * result.estimate.value);
/// ```
pub fn run_until<F, E, S>(
    estimator: &mut E,
    source: &mut S,
    rule: &StoppingRule,
) -> Result<AdaptiveEstimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F> + ?Sized,
{
    rule.validate()?;
    let mut accumulator = Accumulator::new();
    let mut spent = 0u64;
    let mut critical = None;
    loop {
        let batch = rule.batch_size.min(rule.max_samples - spent);
        estimator.accumulate(source, spent, batch, &mut accumulator);
        spent += batch;
        rule.check_non_finite(accumulator.non_finite_count(), spent)?;
        let estimate = accumulator.estimate_with(rule.non_finite);
        let (half_width, met) = rule.is_met(&estimate, &mut critical)?;
        if met || spent >= rule.max_samples {
            return Ok(AdaptiveEstimate {
                estimate,
                half_width,
                converged: met,
            });
        }
    }
}

/// Randomized QMC until the rule is met: `replicates` independent sources, each extended by
/// doubling (batch, 2·batch, 4·batch, … points, so Sobol nets stay complete), with a
/// t-interval over the replicate means. The budget counts points over all replicates.
#[cfg(feature = "alloc")]
pub fn run_replicated_until<F, E, S, M>(
    estimator: &mut E,
    make_source: M,
    replicates: u64,
    rule: &StoppingRule,
) -> Result<AdaptiveEstimate, EstimateError>
where
    F: Float,
    E: Estimator<F>,
    S: UniformSource<F>,
    M: FnMut(u64) -> S,
{
    use alloc::vec::Vec;
    rule.validate()?;
    if replicates < 2 {
        return Err(EstimateError::ZeroCount {
            what: "replicates beyond the first",
        });
    }
    let mut sources: Vec<S> = (0..replicates).map(make_source).collect();
    let mut accumulators: Vec<Accumulator> = (0..replicates).map(|_| Accumulator::new()).collect();
    let mut per_replicate = 0u64;
    let mut batch = rule.batch_size;
    let mut critical = None;
    loop {
        for (source, accumulator) in sources.iter_mut().zip(accumulators.iter_mut()) {
            estimator.accumulate(source, per_replicate, batch, accumulator);
        }
        per_replicate += batch;
        let mut means = Accumulator::new();
        let mut non_finite = 0;
        for accumulator in &accumulators {
            means.push(accumulator.estimate_with(rule.non_finite).value);
            non_finite += accumulator.non_finite_count();
        }
        rule.check_non_finite(non_finite, per_replicate.saturating_mul(replicates))?;
        let mut estimate = means.estimate_with(rule.non_finite);
        estimate.non_finite = non_finite;
        let (half_width, met) = rule.is_met(&estimate, &mut critical)?;
        let spent = per_replicate.saturating_mul(replicates);
        let next_spent = spent.saturating_add(per_replicate.saturating_mul(replicates));
        if met || next_spent > rule.max_samples {
            return Ok(AdaptiveEstimate {
                estimate,
                half_width,
                converged: met,
            });
        }
        batch = per_replicate;
    }
}
