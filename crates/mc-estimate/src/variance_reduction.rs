//! Stratified (jittered) sampling, antithetic variates and control variates.

use mc_core::{Float, UniformSource};

use crate::estimator::{box_volume, check_bounds};
use crate::{Accumulator, CovarianceAccumulator, Estimate, EstimateError, Estimator};

/// `(stratum + u)/strata`, clamped below 1 (pbrt's jitter can round to exactly 1.0).
#[inline]
pub fn jitter<F: Float>(stratum: u64, strata: u64, u: F) -> F {
    ((F::from_u64(stratum) + u) / F::from_u64(strata)).clamp_below_one()
}

/// Stratified (jittered) sampling of ∫ₐᵇ f: K equal strata with m ≥ 2 uniform samples each.
///
/// F = (b − a)/K Σₖ f̄ₖ, with variance ((b − a)/K)² Σₖ sₖ²/m estimated from the spread
/// inside each stratum, on K(m − 1) degrees of freedom. For smooth f the error falls as
/// N^(−3/2) instead of N^(−1/2).
///
/// ```
/// use mc_estimate::StratifiedInterval;
/// use mc_rng::Pcg32;
/// let mut stratified = StratifiedInterval::new(0.0f64, 1.0, 256, 2, |x: f64| x * x).unwrap();
/// let estimate = stratified.estimate(&mut Pcg32::new(1, 1));
/// assert!((estimate.value - 1.0 / 3.0).abs() <= 5.0 * estimate.standard_error());
/// assert!(estimate.standard_error() < 1e-4);
/// ```
pub struct StratifiedInterval<F, I> {
    lower: F,
    width: F,
    strata: u64,
    samples_per_stratum: u64,
    integrand: I,
}

impl<F: Float, I: FnMut(F) -> F> StratifiedInterval<F, I> {
    /// Errors on a bad interval, zero strata, or fewer than 2 samples per stratum.
    pub fn new(
        a: F,
        b: F,
        strata: u64,
        samples_per_stratum: u64,
        integrand: I,
    ) -> Result<Self, EstimateError> {
        check_bounds(0, a, b)?;
        if strata == 0 {
            return Err(EstimateError::ZeroCount { what: "strata" });
        }
        if samples_per_stratum < 2 {
            return Err(EstimateError::TooFewSamplesPerStratum {
                samples_per_stratum,
            });
        }
        Ok(Self {
            lower: a,
            width: b - a,
            strata,
            samples_per_stratum,
            integrand,
        })
    }

    /// Runs all K·m samples (numbered stratum-major from 0).
    pub fn estimate<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S) -> Estimate {
        let width = self.width.into_f64();
        let stratum_weight = width / self.strata as f64;
        let mut value = 0.0f64;
        let mut variance = 0.0f64;
        let mut non_finite = 0;
        let mut index = 0u64;
        for stratum in 0..self.strata {
            let mut inside = Accumulator::new();
            for _ in 0..self.samples_per_stratum {
                source.start_sample(index);
                index += 1;
                let u = jitter(stratum, self.strata, source.next_1d());
                let x = self.lower + self.width * u;
                inside.push((self.integrand)(x).into_f64());
            }
            non_finite += inside.non_finite_count();
            value += stratum_weight * inside.mean();
            variance += stratum_weight * stratum_weight * inside.variance_of_mean();
        }
        Estimate {
            value,
            variance_of_mean: variance,
            samples: self.strata * self.samples_per_stratum,
            degrees_of_freedom: self.strata * (self.samples_per_stratum - 1),
            non_finite,
            non_finite_policy: crate::NonFinitePolicy::Reject,
        }
    }
}

/// Antithetic variates on a box: each term averages f at u and at its mirror
/// u' = (1 − ε) − u, which maps the 2⁻ᵖ lattice of canonical uniforms onto itself, so the
/// pair is exactly antithetic and every point stays in [0, 1). Lowers the variance for
/// monotone f.
///
/// ```
/// use mc_estimate::{Antithetic, Estimator};
/// use mc_rng::Pcg32;
/// // f(x) = x is exactly linear, so every antithetic pair averages to the midpoint.
/// let mut estimator = Antithetic::new([0.0f64], [1.0], |p: &[f64; 1]| p[0]).unwrap();
/// let estimate = estimator.estimate(&mut Pcg32::new(2, 2), 1000);
/// assert!((estimate.value - 0.5).abs() <= 1e-9);
/// ```
pub struct Antithetic<F, I, const D: usize> {
    lower: [F; D],
    width: [F; D],
    volume: f64,
    integrand: I,
}

impl<F: Float, I: FnMut(&[F; D]) -> F, const D: usize> Antithetic<F, I, D> {
    /// The antithetic estimator of ∫ f over Π [lowerᵢ, upperᵢ].
    pub fn new(lower: [F; D], upper: [F; D], integrand: I) -> Result<Self, EstimateError> {
        let volume = box_volume(&lower, &upper)?;
        Ok(Self {
            lower,
            width: core::array::from_fn(|i| upper[i] - lower[i]),
            volume,
            integrand,
        })
    }
}

impl<F: Float, I: FnMut(&[F; D]) -> F, const D: usize> Estimator<F> for Antithetic<F, I, D> {
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        let mut point = self.lower;
        let mut mirror = self.lower;
        for index in first_index..first_index + count {
            source.start_sample(index);
            for dimension in 0..D {
                let u = source.next_1d();
                let u_mirror = F::ONE_MINUS_EPSILON - u;
                point[dimension] = self.lower[dimension] + self.width[dimension] * u;
                mirror[dimension] = self.lower[dimension] + self.width[dimension] * u_mirror;
            }
            let sum = (self.integrand)(&point).into_f64() + (self.integrand)(&mirror).into_f64();
            into.push(0.5 * self.volume * sum);
        }
    }
}

/// Control variates on [a, b]: with a control g of known integral G,
/// F = (b − a)·[f̄ − β(ḡ − G/(b − a))], β = Cov(f, g)/Var(g) estimated from the same samples.
///
/// Estimating β from the same samples biases F by O(1/N) (Lavenberg & Welch 1981); the
/// reported variance (1 − ρ²)s_f²/n, on n − 2 degrees of freedom, is the usual large-sample one.
///
/// ```
/// use mc_estimate::ControlVariate;
/// use mc_rng::Pcg32;
/// // eˣ on [0,1] with the control 1 + x (integral 1.5).
/// let mut estimator = ControlVariate::new(0.0f64, 1.0, |x: f64| x.exp(), |x: f64| 1.0 + x, 1.5).unwrap();
/// let estimate = estimator.estimate(&mut Pcg32::new(4, 4), 10_000);
/// assert!((estimate.value - (1f64.exp() - 1.0)).abs() <= 5.0 * estimate.standard_error());
/// ```
pub struct ControlVariate<F, I, C> {
    lower: F,
    width: F,
    integrand: I,
    control: C,
    control_integral: f64,
}

impl<F: Float, I: FnMut(F) -> F, C: FnMut(F) -> F> ControlVariate<F, I, C> {
    /// Errors on a bad interval or a non-finite control integral.
    pub fn new(
        a: F,
        b: F,
        integrand: I,
        control: C,
        control_integral: f64,
    ) -> Result<Self, EstimateError> {
        check_bounds(0, a, b)?;
        if !control_integral.is_finite() {
            return Err(EstimateError::NonFiniteControlMean {
                mean: control_integral,
            });
        }
        Ok(Self {
            lower: a,
            width: b - a,
            integrand,
            control,
            control_integral,
        })
    }

    /// The estimate from `samples` uniform points.
    pub fn estimate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        samples: u64,
    ) -> Estimate {
        let width = self.width.into_f64();
        let mut pairs = CovarianceAccumulator::new();
        for index in 0..samples {
            source.start_sample(index);
            let x = self.lower + self.width * source.next_1d();
            pairs.push(
                width * (self.integrand)(x).into_f64(),
                width * (self.control)(x).into_f64(),
            );
        }
        let n = pairs.count();
        let variance_control = pairs.sum_of_squared_deviations_y();
        let beta = if variance_control > 0.0 {
            pairs.co_moment() / variance_control
        } else {
            0.0
        };
        let value = pairs.mean_x() - beta * (pairs.mean_y() - self.control_integral);
        let variance_of_mean = if n < 3 {
            f64::INFINITY
        } else {
            // Residual sum of squares of f on g, over n − 2 degrees of freedom.
            let residual =
                (pairs.sum_of_squared_deviations_x() - beta * pairs.co_moment()).max(0.0);
            residual / (n - 2) as f64 / n as f64
        };
        Estimate {
            value,
            variance_of_mean,
            samples: n,
            degrees_of_freedom: n.saturating_sub(2),
            non_finite: pairs.non_finite_count(),
            non_finite_policy: crate::NonFinitePolicy::Reject,
        }
    }
}
