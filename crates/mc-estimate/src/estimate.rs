use crate::special::{normal_quantile, student_t_quantile};
use crate::{EstimateError, NonFinitePolicy};

/// Degrees of freedom above which the normal quantile replaces Student's t (the two differ by
/// less than 0.03% at 95% there).
const NORMAL_ABOVE_DEGREES_OF_FREEDOM: u64 = 10_000;

/// A Monte Carlo estimate with its error: the value, the variance of the mean and what it rests
/// on. All in f64, whatever precision the integrand ran in.
///
/// ```
/// use mc_estimate::Estimate;
/// let estimate = Estimate { value: 2.0, variance_of_mean: 0.01, samples: 1000, degrees_of_freedom: 999, non_finite: 0, non_finite_policy: Default::default() };
/// assert_eq!(estimate.standard_error(), 0.1);
/// assert!(estimate.is_trustworthy());
/// let interval = estimate.confidence_interval(0.95).unwrap();
/// assert!(interval.lower < 2.0 && 2.0 < interval.upper);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Estimate {
    /// The estimate of the integral.
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    pub value: f64,
    /// The estimated variance of `value`, σ̂²/n; +∞ when it cannot be estimated (n < 2).
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    pub variance_of_mean: f64,
    /// The number of finite terms averaged (samples, or replicates for RQMC).
    pub samples: u64,
    /// Degrees of freedom of the variance estimate: n − 1 for i.i.d. terms, R − 1 for R
    /// replicates.
    pub degrees_of_freedom: u64,
    /// Terms that were NaN or ±∞, whatever the policy did with them.
    pub non_finite: u64,
    /// What was done with the non-finite terms: under the default
    /// [`NonFinitePolicy::Reject`], one such term makes [`Estimate::is_trustworthy`] false.
    #[cfg_attr(feature = "serde", serde(default))]
    pub non_finite_policy: NonFinitePolicy,
}

/// A two-sided confidence interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConfidenceInterval {
    /// The lower bound.
    pub lower: f64,
    /// The upper bound.
    pub upper: f64,
    /// The nominal coverage, e.g. 0.95.
    pub level: f64,
}

impl ConfidenceInterval {
    /// Whether `x` lies in [lower, upper]; false for NaN.
    pub fn contains(&self, x: f64) -> bool {
        self.lower <= x && x <= self.upper
    }

    /// (upper − lower)/2.
    pub fn half_width(&self) -> f64 {
        0.5 * (self.upper - self.lower)
    }
}

/// `value ± half-width (95%)`, with as many digits as the half-width's leading two need (the
/// precision given, `{:.3}`, overrides it), and the count of non-finite terms if there were any
/// (with "not trustworthy" under [`NonFinitePolicy::Reject`]):
/// "2.0003 ± 0.0041 (95%)", "1.5 ± inf (95%)" for n < 2.
///
/// ```
/// use mc_estimate::Estimate;
/// let estimate = Estimate { value: 2.00031, variance_of_mean: 4.4e-6, samples: 10_000, degrees_of_freedom: 9_999, non_finite: 0, non_finite_policy: Default::default() };
/// assert_eq!(estimate.to_string(), "2.0003 ± 0.0041 (95%)");
/// assert_eq!(format!("{estimate:.2}"), "2.00 ± 0.00 (95%)");
/// ```
impl core::fmt::Display for Estimate {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let half_width = self.half_width_at(0.95).unwrap_or(f64::NAN);
        let digits = f.precision().unwrap_or_else(|| {
            if half_width.is_finite() && half_width > 0.0 {
                // Two significant digits of the half-width.
                let exponent = libm::floor(libm::log10(half_width)) as i32;
                (1 - exponent).clamp(0, 17) as usize
            } else {
                6
            }
        });
        write!(
            f,
            "{:.*} ± {:.*} (95%)",
            digits, self.value, digits, half_width
        )?;
        if self.non_finite > 0 {
            match self.non_finite_policy {
                NonFinitePolicy::Reject => {
                    write!(f, ", {} non-finite terms: not trustworthy", self.non_finite)?
                }
                NonFinitePolicy::CountAsZero => {
                    write!(f, ", {} non-finite terms counted as 0", self.non_finite)?
                }
                NonFinitePolicy::Skip => {
                    write!(f, ", {} non-finite terms left out", self.non_finite)?
                }
            }
        }
        Ok(())
    }
}

impl Estimate {
    /// Whether the value and its error bar can be relied on as far as the terms go: false when
    /// there were no terms (the estimate of 0 samples: value 0, variance +∞, the same from every
    /// estimator), the value is not finite, the variance is NaN, or any term was non-finite under the
    /// default [`NonFinitePolicy::Reject`]. (A caller who chose [`NonFinitePolicy::CountAsZero`]
    /// or [`NonFinitePolicy::Skip`] has accepted such terms; their count stays in
    /// [`Estimate::non_finite`].)
    ///
    /// ```
    /// use mc_estimate::{Accumulator, NonFinitePolicy};
    /// let mut terms = Accumulator::new();
    /// for x in [1.0, 2.0, f64::NAN, 3.0] {
    ///     terms.push(x);
    /// }
    /// assert!(!terms.to_estimate().is_trustworthy());
    /// let as_zero = terms.to_estimate_with(NonFinitePolicy::CountAsZero);
    /// assert!(as_zero.is_trustworthy());
    /// assert_eq!((as_zero.value, as_zero.samples, as_zero.non_finite), (1.5, 4, 1));
    /// ```
    pub fn is_trustworthy(&self) -> bool {
        let terms_accepted =
            self.non_finite == 0 || self.non_finite_policy != NonFinitePolicy::Reject;
        self.samples > 0
            && terms_accepted
            && self.value.is_finite()
            && !self.variance_of_mean.is_nan()
    }

    /// √(variance of the mean).
    pub fn standard_error(&self) -> f64 {
        libm::sqrt(self.variance_of_mean)
    }

    /// standard error / |value|; +∞ for a zero value with a non-zero error, 0 for an exact 0.
    pub fn relative_error(&self) -> f64 {
        let standard_error = self.standard_error();
        if standard_error == 0.0 {
            0.0
        } else {
            standard_error / self.value.abs()
        }
    }

    /// The quantile multiplying the standard error at confidence `level`: Student's t with
    /// [`Estimate::degrees_of_freedom`] for up to 10⁴ degrees of freedom, the normal beyond.
    pub fn critical_value(&self, level: f64) -> Result<f64, EstimateError> {
        if !(level > 0.0 && level < 1.0) {
            return Err(EstimateError::InvalidConfidenceLevel { level });
        }
        let p = 0.5 + 0.5 * level;
        Ok(match self.degrees_of_freedom {
            0 => f64::INFINITY,
            dof if dof <= NORMAL_ABOVE_DEGREES_OF_FREEDOM => student_t_quantile(p, dof as f64),
            _ => normal_quantile(p),
        })
    }

    /// The half-width of the confidence interval at `level`.
    pub fn half_width_at(&self, level: f64) -> Result<f64, EstimateError> {
        let critical = self.critical_value(level)?;
        let standard_error = self.standard_error();
        // 0·∞ would be NaN: a known-exact estimate has a zero-width interval.
        Ok(if standard_error == 0.0 {
            0.0
        } else {
            critical * standard_error
        })
    }

    /// value ± t·σ̂/√n at confidence `level` (for example 0.95).
    pub fn confidence_interval(&self, level: f64) -> Result<ConfidenceInterval, EstimateError> {
        let half_width = self.half_width_at(level)?;
        Ok(ConfidenceInterval {
            lower: self.value - half_width,
            upper: self.value + half_width,
            level,
        })
    }

    /// (value − truth)/standard error: the unbiasedness z-score against a known answer.
    pub fn z_score(&self, truth: f64) -> f64 {
        (self.value - truth) / self.standard_error()
    }
}
