//! Run until the error meets the target, with the target's coverage held by design.
//!
//! A run has two kinds of batch. **Pilot** batches only measure: their variance (and, for RQMC,
//! the rate at which the replicates' variance falls as points are added) predicts how many
//! terms the target needs. The prediction is inflated by one standard error of the pilot's own
//! σ̂ and taken at the pilot's lower bound for |mean|, so that the target holds with at least
//! the nominal probability. Once the pilot is large enough for the prediction to be reliable,
//! the **final** size is fixed from the pilot's variance alone, and the final estimate must
//! confirm the target with its own half-width; if it does not (a pilot that missed a rare
//! spike), the run plans again from what the final estimate measured.
//!
//! - [`run_until`] (i.i.d. terms) draws a final batch of *fresh* terms (indices never used
//!   before) and reports the estimate from it alone: its error is an ordinary fixed-size error,
//!   and the optional-stopping bias of "stop the first time the half-width looks small enough"
//!   never enters.
//! - [`run_replicated_until`] (RQMC) extends the pilot's own replicates to the planned number of
//!   points and adds fresh replicates if the plan asks for more (Stein's two-stage procedure):
//!   the plan depends on the pilot only through the replicates' sample variances, which for
//!   near-normal replicate means are independent of their mean, so the final error is again a
//!   fixed-size one, and the pilot's points are not thrown away.

use mc_core::{Float, UniformSource};

use crate::{Accumulator, Estimate, EstimateError, Estimator, NonFinitePolicy};

/// When to stop: the actual error should be at most max(`absolute_tolerance`,
/// `relative_tolerance`·|integral|) with probability `confidence_level`; a run reports
/// convergence when a final batch of fresh terms, sized from the pilot batches, has a
/// `confidence_level` half-width within that target (see the module notes), and gives up
/// when `max_samples` terms have been spent.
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
    /// The first pilot batch (for replicated runs: points per replicate, doubled at each
    /// pilot look so that QMC points stay in powers of 2; final batches are powers of 2
    /// times this). Later pilot batches and the final batch are sized from the observed
    /// variance. Default 64.
    pub batch_size: u64,
    /// What to do with NaN and ±∞ terms. Default [`NonFinitePolicy::Reject`]: the run stops
    /// with [`EstimateError::NonFiniteTerms`] at the first look that sees one, and never
    /// reports convergence.
    pub non_finite: NonFinitePolicy,
}

impl StoppingRule {
    /// A rule with the given tolerances, 95% confidence, a budget of 10⁸ and a first pilot
    /// batch of 64.
    /// Errors if a tolerance is negative or NaN, or both are 0.
    pub fn new(absolute_tolerance: f64, relative_tolerance: f64) -> Result<Self, EstimateError> {
        let rule = Self {
            absolute_tolerance,
            relative_tolerance,
            confidence_level: 0.95,
            max_samples: 100_000_000,
            batch_size: 64,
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
            return Err(EstimateError::InvalidTolerance {
                absolute: self.absolute_tolerance,
                relative: self.relative_tolerance,
            });
        }
        if !(self.confidence_level > 0.0 && self.confidence_level < 1.0) {
            return Err(EstimateError::InvalidConfidenceLevel {
                level: self.confidence_level,
            });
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

    /// The half-width (exactly [`Estimate::half_width_at`]) and whether it meets the target.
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
        // As in Estimate::half_width_at: a known-exact estimate has a zero-width interval.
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
#[non_exhaustive]
pub struct AdaptiveEstimate {
    /// The final estimate, sized from the pilot: for [`run_until`] the last final batch of fresh
    /// terms alone; for [`run_replicated_until`] every replicate at the final size.
    pub estimate: Estimate,
    /// The confidence half-width of `estimate`.
    pub half_width: f64,
    /// True only if a final batch confirmed the target (its own half-width met it; see
    /// [`run_replicated_until`] for the replicated form); false when the budget ran out first.
    pub converged: bool,
    /// Integrand calls spent in all: pilot and final terms, over every replicate.
    pub calls: u64,
}

/// The pilot's prediction of the terms a final batch needs.
enum Prediction {
    /// The pilot cannot predict yet (fewer than 2 terms, or a mean not yet distinguishable
    /// from 0 under a purely relative target): grow it.
    Unknown,
    /// The final batch needs about this many terms (for replicated runs: points per replicate).
    Terms(f64),
}

impl StoppingRule {
    /// The half-width target the pilot plans for: the tolerance at the pilot's lower
    /// one-standard-error bound for |mean|, so that a mean that came out high does not
    /// loosen a relative target.
    fn planning_target(&self, pilot: &Estimate) -> f64 {
        let mean_low = (pilot.value.abs() - pilot.standard_error()).max(0.0);
        self.target(mean_low)
    }

    /// The quantile the prediction uses: the normal's at `confidence_level`.
    fn planning_quantile(&self) -> f64 {
        crate::special::normal_quantile(0.5 + 0.5 * self.confidence_level)
    }
}

/// One standard error of the pilot's σ̂, as a factor on σ̂: sd(s/σ) ≈ 1/√(2(n − 1)) for
/// near-normal terms.
fn sigma_inflation(degrees_of_freedom: u64) -> f64 {
    1.0 + 1.0 / libm::sqrt(2.0 * degrees_of_freedom.max(1) as f64)
}

/// The final batch size for plain Monte Carlo: n = (z·σ̂·(1 + 1/√(2(n_pilot − 1)))/target)².
fn predict_plain(rule: &StoppingRule, pilot: &Estimate) -> Prediction {
    if pilot.samples < 2 {
        return Prediction::Unknown;
    }
    let target = rule.planning_target(pilot);
    let sigma = libm::sqrt(pilot.variance_of_mean * pilot.samples as f64);
    if !(target > 0.0) || !sigma.is_finite() {
        return Prediction::Unknown;
    }
    let scale = rule.planning_quantile() * sigma * sigma_inflation(pilot.degrees_of_freedom);
    let terms = (scale / target) * (scale / target);
    Prediction::Terms(terms.max(2.0))
}

/// Adds pilot batches until the variance predicts the terms needed, then draws a final batch
/// of that many fresh terms and reports the estimate from it alone (see the module notes).
///
/// The pilot grows until it holds about n^(2/3) terms for a predicted final size n, which
/// keeps both the pilot's cost and the prediction's error small against n; the whole run costs
/// about 1.1–1.3× the smallest fixed sample size that meets the target, and the target holds
/// in at least `confidence_level` of runs.
///
/// ```
/// use mc_estimate::{run_until, StoppingRule, UniformInterval};
/// use mc_rng::Pcg32;
/// let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x * x).unwrap();
/// let rule = StoppingRule::new(0.0, 1e-3).unwrap();
/// let result = run_until(&mut estimator, &mut Pcg32::new(1, 1), &rule).unwrap();
/// assert!(result.converged);
/// assert!(result.half_width <= 1e-3 * result.estimate.value);
/// assert!(result.calls > result.estimate.samples);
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
    let mut pilot = Accumulator::new();
    let mut spent = 0u64;
    let mut critical = None;
    let mut batch = rule.batch_size.min(rule.max_samples);
    loop {
        // A pilot batch.
        estimator.accumulate(source, spent, batch, &mut pilot);
        spent += batch;
        rule.check_non_finite(pilot.non_finite_count(), spent)?;
        let pilot_estimate = pilot.to_estimate_with(rule.non_finite);
        let pilot_terms = pilot.count() + pilot.non_finite_count();
        let remaining = rule.max_samples - spent;
        let final_terms = match predict_plain(rule, &pilot_estimate) {
            Prediction::Unknown => {
                if remaining == 0 {
                    let (half_width, _) = rule.is_met(&pilot_estimate, &mut critical)?;
                    return Ok(AdaptiveEstimate {
                        estimate: pilot_estimate,
                        half_width,
                        converged: false,
                        calls: spent,
                    });
                }
                batch = pilot_terms.max(1).min(remaining);
                continue;
            }
            Prediction::Terms(terms) => terms,
        };
        // Grow the pilot to about n^(2/3) (at most ×4 per look) before trusting it.
        let wanted_pilot = libm::cbrt(final_terms * final_terms);
        if (pilot_terms as f64) < 0.5 * wanted_pilot && final_terms > pilot_terms as f64 {
            let growth = (wanted_pilot - pilot_terms as f64).min(3.0 * pilot_terms as f64);
            batch = (libm::ceil(growth) as u64).max(1).min(remaining);
            if batch > 0 {
                continue;
            }
        }
        // The final batch: fresh terms, a size fixed before any of them is seen.
        let size = if final_terms >= remaining as f64 {
            remaining
        } else {
            libm::ceil(final_terms) as u64
        };
        let mut fresh = Accumulator::new();
        if size > 0 {
            estimator.accumulate(source, spent, size, &mut fresh);
            spent += size;
            rule.check_non_finite(fresh.non_finite_count(), spent)?;
        }
        let estimate = if size > 0 {
            fresh.to_estimate_with(rule.non_finite)
        } else {
            pilot_estimate
        };
        let (half_width, met) = rule.is_met(&estimate, &mut critical)?;
        // Only a final batch can converge: a pilot that ran into the budget carries no margin.
        let met = met && size > 0;
        if met || spent >= rule.max_samples {
            return Ok(AdaptiveEstimate {
                estimate,
                half_width,
                converged: met,
                calls: spent,
            });
        }
        // Not confirmed: the final batch was a sample like any other; it joins the pilot,
        // and the next look plans again from the larger pilot.
        pilot.merge(&fresh);
        batch = 0;
    }
}

/// Randomized QMC until the rule is met: `replicates` independent sources (`make_source(r)`,
/// r = 0, 1, …, e.g. Owen scrambles seeded by `mc_qmc::replicate_seed(seed, r)`) are extended
/// by doubling (batch, 2·batch, 4·batch, … points, so Sobol nets stay complete) while the
/// pilot measures the replicate means' variance and its rate of decay in the number of points
/// m, V(m) ∝ m^(−β) (β from the last two looks, kept in [1, 3]).
///
/// **The plan.** From the pilot, the cheapest final size R_f·m_f that meets the target: m_f a
/// power-of-2 multiple of the first batch (a scrambled net loses its convergence between powers
/// of 2, so m_f is never rounded to anything else) and R_f ≥ `replicates`. The replicate count
/// is the fine-grained knob: a target just beyond a power of 2 is met with a few more replicates
/// of that power rather than with twice the points. As in [`run_until`], the prediction is
/// inflated by one standard error of the pilot's σ̂ and taken at the pilot's lower bound for
/// |mean|.
///
/// **Stein's two stages.** The final estimate is the pilot's own replicates, extended to m_f
/// points, together with R_f − R fresh ones (`make_source(r)` with r beyond every r used so
/// far). This costs no more than the final size itself, and it keeps the final error an
/// ordinary fixed-size one: the plan depends on the pilot only through the replicates' sample
/// variances, and for (near-)normal replicate means the mean is independent of the sample
/// variances (Stein 1945's two-stage argument, which holds jointly for the means at every size:
/// the mean vector of i.i.d. normal vectors is independent of their sample covariance), so
/// choosing the size from them does not bias the error. The final estimate confirms when z·σ̂ of
/// its mean (the normal quantile: the margin is in the plan) meets the target; otherwise its
/// own variance, measured at the final size, plans a larger final estimate from the same
/// replicates. [`AdaptiveEstimate::half_width`] is the Student-t one. The budget and
/// [`AdaptiveEstimate::calls`] count points over all replicates.
///
/// Measured (1000 seeds each, 8 Owen-scrambled Sobol replicates, ∫ e^(x+yz) over the unit cube,
/// first batch 16): see the `adaptive-rqmc` rows of `cargo xtask validate`.
///
/// **Heavy tails.** On an integrand unbounded at the cube's edge, 8 replicates stop too early:
/// their variance has not seen the tail. For a call payoff after Φ⁻¹ at relative 10⁻², 8
/// replicates end within the tolerance in 87% of runs; 128 replicates in 95–97%, at 1.42× the
/// calls of the smallest fixed size that does as well (the `adaptive-rqmc-call-payoff` rows).
/// When [`crate::ReplicatedEstimate::is_fragile`] flags an integrand, give it 128 replicates.
#[cfg(feature = "alloc")]
pub fn run_replicated_until<F, E, S, M>(
    estimator: &mut E,
    mut make_source: M,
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
    let mut runs: Vec<(S, Accumulator)> = (0..replicates)
        .map(|r| (make_source(r), Accumulator::new()))
        .collect();
    let mut next_replicate = replicates;
    // Points in every replicate so far.
    let mut points = 0u64;
    let mut critical = None;
    let mut spent = 0u64;
    let mut previous: Option<(u64, f64)> = None;
    let mut rate = 1.0;
    let z = rule.planning_quantile();
    // The next size: (points per replicate, replicates), from the pilot's doubling or a plan.
    let mut next = (rule.batch_size, replicates);
    let mut planned = false;
    loop {
        let (wanted_points, wanted_replicates) = next;
        let wanted_points = wanted_points.max(points);
        let cost = (wanted_replicates - runs.len() as u64)
            .saturating_mul(wanted_points)
            .saturating_add((wanted_points - points).saturating_mul(runs.len() as u64));
        if spent.saturating_add(cost) > rule.max_samples {
            // No room for the next step: report what there is, unconverged.
            let estimate = replicate_estimate_of(&runs, rule);
            let (half_width, _) = rule.is_met(&estimate, &mut critical)?;
            return Ok(AdaptiveEstimate {
                estimate,
                half_width,
                converged: false,
                calls: spent,
            });
        }
        // Extend the replicates to `wanted_points`, then add fresh ones of that many points.
        if wanted_points > points {
            for (source, accumulator) in runs.iter_mut() {
                estimator.accumulate(source, points, wanted_points - points, accumulator);
            }
        }
        while (runs.len() as u64) < wanted_replicates {
            let mut source = make_source(next_replicate);
            next_replicate += 1;
            let mut accumulator = Accumulator::new();
            estimator.accumulate(&mut source, 0, wanted_points, &mut accumulator);
            runs.push((source, accumulator));
        }
        spent += cost;
        points = wanted_points;
        let non_finite: u64 = runs.iter().map(|(_, a)| a.non_finite_count()).sum();
        rule.check_non_finite(non_finite, spent)?;
        let estimate = replicate_estimate_of(&runs, rule);
        let variance = estimate.variance_of_mean * runs.len() as f64;
        if planned {
            // The planned size: confirm, or plan again from what it measured.
            let met = estimate.is_trustworthy()
                && z * estimate.standard_error() <= rule.target(estimate.value);
            if met {
                let (half_width, _) = rule.is_met(&estimate, &mut critical)?;
                return Ok(AdaptiveEstimate {
                    estimate,
                    half_width,
                    converged: true,
                    calls: spent,
                });
            }
        } else {
            // A pilot look: the decay rate from the last two looks (points doubled between).
            rate = match previous {
                Some((earlier_points, earlier)) if earlier > 0.0 && variance > 0.0 => {
                    let ratio = libm::log2(earlier / variance)
                        / libm::log2(points as f64 / earlier_points as f64);
                    if ratio.is_finite() {
                        ratio.clamp(1.0, 3.0)
                    } else {
                        1.0
                    }
                }
                _ => 1.0,
            };
        }
        let first_look = previous.is_none();
        previous = Some((points, variance));
        let target = rule.planning_target(&estimate);
        // Two looks at least, so that the rate is measured.
        next = (2 * points, runs.len() as u64);
        if !(target > 0.0) || !variance.is_finite() || first_look {
            planned = false;
            continue;
        }
        let basis = VarianceBasis {
            points,
            variance,
            degrees_of_freedom: runs.len() as u64 - 1,
        };
        match plan_final(z, target, &basis, rate, runs.len() as u64) {
            // Keep doubling the pilot until it is at least a quarter of the planned size: the
            // rate and the variance are measured near where they are used.
            // After a failed confirmation, a plan of no more than there is (the plan says it would
            // pass) doubles the points instead, so that every planned step adds terms.
            Some(plan)
                if planned && plan.points == points && plan.replicates == runs.len() as u64 => {}
            Some(plan) if planned || plan.points <= 2 * points => {
                next = (plan.points, plan.replicates);
                planned = true;
            }
            _ => planned = false,
        }
    }
}

/// The t-estimate over the replicates' means under the rule's non-finite policy.
#[cfg(feature = "alloc")]
fn replicate_estimate_of<S>(runs: &[(S, Accumulator)], rule: &StoppingRule) -> Estimate {
    let mut means = Accumulator::new();
    let mut non_finite = 0;
    for (_, accumulator) in runs {
        means.push(accumulator.to_estimate_with(rule.non_finite).value);
        non_finite += accumulator.non_finite_count();
    }
    let mut estimate = means.to_estimate_with(rule.non_finite);
    estimate.non_finite = non_finite;
    estimate
}

/// A per-replicate variance measured at `points` points, with its degrees of freedom.
#[cfg(feature = "alloc")]
struct VarianceBasis {
    points: u64,
    variance: f64,
    degrees_of_freedom: u64,
}

#[cfg(feature = "alloc")]
impl VarianceBasis {
    /// The predicted per-replicate variance at `points` points, V·(m/points)^β.
    fn at(&self, points: u64, rate: f64) -> f64 {
        self.variance * libm::pow(self.points as f64 / points as f64, rate)
    }
}

/// A planned final size: `replicates` replicates of `points` points each.
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug)]
struct FinalPlan {
    points: u64,
    replicates: u64,
}

#[cfg(feature = "alloc")]
impl FinalPlan {
    fn calls(&self) -> u64 {
        self.points.saturating_mul(self.replicates)
    }
}

/// The cheapest final size that meets `target`: over m_f = 2^k times the basis' points and
/// R_f ≥ `minimum` replicates (the replicates there are), the least R_f·m_f with
/// z·σ·(1 + 1/√(2ν))/√R_f ≤ target, σ² the basis extrapolated to m_f at the rate β (ν its
/// degrees of freedom). The replicates there are only grow, so the cheapest final size is the
/// cheapest step to it. On ties the larger m_f. Fewer than 2× the minimum replicates: with
/// β ≥ 1, 2R_f replicates of m_f points never beat R_f of 2m_f, so the cap loses nothing when
/// the rate is right, and when the pilot underestimates it (a pre-asymptotic rate near 1) it
/// keeps the plan from buying many replicates of few points instead of growing the pilot and
/// measuring the rate again. `None` if nothing fits in 2³² points per replicate.
#[cfg(feature = "alloc")]
fn plan_final(
    z: f64,
    target: f64,
    basis: &VarianceBasis,
    rate: f64,
    minimum: u64,
) -> Option<FinalPlan> {
    let inflation = sigma_inflation(basis.degrees_of_freedom);
    let scale = (z * inflation / target) * (z * inflation / target);
    let mut best: Option<FinalPlan> = None;
    let mut points = basis.points;
    while points <= 1 << 32 {
        let wanted = libm::ceil(scale * basis.at(points, rate));
        if wanted.is_finite() && wanted < (2 * minimum) as f64 {
            let plan = FinalPlan {
                points,
                replicates: (wanted as u64).max(minimum),
            };
            if best.is_none_or(|b| plan.calls() <= b.calls()) {
                best = Some(plan);
            }
            if plan.replicates == minimum {
                break;
            }
        }
        points = points.checked_mul(2)?;
    }
    best
}
