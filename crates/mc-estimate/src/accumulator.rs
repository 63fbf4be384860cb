//! A streaming mean and variance that stays exact where it can and stable everywhere.

/// Samples gathered with plain shifted sums before they are folded into the running
/// (mean, M₂) by Chan's formula. 64 keeps the shifted sums' cancellation error at a few ulps
/// while making the per-sample cost one subtraction, two additions and one multiplication.
const BLOCK: u32 = 64;

/// What an estimate does with terms that are NaN or ±∞ (an integrand that overflows, a 0/0,
/// a singularity hit exactly). The count of such terms is always reported in
/// [`crate::Estimate::non_finite`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum NonFinitePolicy {
    /// The default: any non-finite term makes the estimate untrustworthy
    /// ([`crate::Estimate::is_trustworthy`] is false), and adaptive runs stop with
    /// [`crate::EstimateError::NonFiniteTerms`] instead of reporting convergence.
    #[default]
    Reject,
    /// Count a non-finite term as a term of value 0 (it enters the mean, the variance and the
    /// sample count): right for integrands that are 0 where they fail to evaluate.
    CountAsZero,
    /// Leave non-finite terms out of the mean and the count: the mean of the finite terms
    /// (the estimate of a conditional expectation, biased for the integral unless the
    /// non-finite region has measure zero).
    Skip,
}

/// A streaming mean and variance of f64 samples (f32 samples are widened exactly).
///
/// - Updates are Welford-stable: samples are summed in blocks of 64 as deviations from the
///   block's first sample, and blocks are folded in with Chan, Golub and LeVeque's pairwise
///   formula, `M₂ = M₂ᵃ + M₂ᵇ + δ²·nᵃnᵇ/n`. Data offset by 10¹² keeps its variance; constant
///   input has variance exactly 0 and its mean is exact.
/// - [`Accumulator::merge`] combines partial results from other threads, processes or machines
///   (enable the `serde` feature to ship them).
/// - Non-finite samples (NaN, ±∞) are counted apart and never enter the mean: see
///   [`Accumulator::nan_count`] and [`Accumulator::infinite_count`]. Whether they are an error is
///   the caller's decision.
///
/// ```
/// use mc_estimate::Accumulator;
/// let mut acc = Accumulator::new();
/// for x in [1.0, 2.0, 3.0, 4.0, f64::NAN] {
///     acc.push(x);
/// }
/// assert_eq!(acc.count(), 4);
/// assert_eq!(acc.mean(), 2.5);
/// assert_eq!(acc.sample_variance(), 5.0 / 3.0);
/// assert_eq!(acc.nan_count(), 1);
/// ```
#[derive(Clone, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Accumulator {
    folded_count: u64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    folded_mean: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    folded_m2: f64,
    block_count: u32,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    block_shift: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    block_sum: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    block_sum_of_squares: f64,
    nan_count: u64,
    infinite_count: u64,
}

/// (count, mean, M₂) of one group of samples.
#[derive(Clone, Copy)]
struct Moments {
    count: u64,
    mean: f64,
    m2: f64,
}

impl Moments {
    /// Chan et al.'s pairwise combination.
    #[inline]
    fn combine(self, other: Moments) -> Moments {
        if other.count == 0 {
            return self;
        }
        if self.count == 0 {
            return other;
        }
        let count = self.count + other.count;
        let delta = other.mean - self.mean;
        let weight_other = other.count as f64 / count as f64;
        Moments {
            count,
            mean: self.mean + delta * weight_other,
            m2: self.m2 + other.m2 + delta * delta * self.count as f64 * weight_other,
        }
    }
}

impl Accumulator {
    /// An empty accumulator.
    #[inline]
    pub const fn new() -> Self {
        Self {
            folded_count: 0,
            folded_mean: 0.0,
            folded_m2: 0.0,
            block_count: 0,
            block_shift: 0.0,
            block_sum: 0.0,
            block_sum_of_squares: 0.0,
            nan_count: 0,
            infinite_count: 0,
        }
    }

    /// Adds one sample. NaN and ±∞ are counted, not added.
    #[inline]
    pub fn push(&mut self, x: f64) {
        if !x.is_finite() {
            self.count_non_finite(x);
            return;
        }
        if self.block_count == 0 {
            self.block_shift = x;
        }
        let deviation = x - self.block_shift;
        self.block_sum += deviation;
        self.block_sum_of_squares += deviation * deviation;
        self.block_count += 1;
        if self.block_count == BLOCK {
            self.fold_block();
        }
    }

    #[inline]
    fn count_non_finite(&mut self, x: f64) {
        if x.is_nan() {
            self.nan_count += 1;
        } else {
            self.infinite_count += 1;
        }
    }

    /// Adds every sample of a slice: the same statistics as pushing them one by one (equal
    /// up to the order of the additions, within rounding), about 5× faster on long slices.
    ///
    /// Runs of 64 finite values are summed as deviations from the run's first value in four
    /// independent chains with no per-value branch, and folded in as one block; a run holding a
    /// non-finite value is pushed value by value instead.
    pub fn extend_from_slice(&mut self, samples: &[f64]) {
        let mut rest = samples;
        // Finish a partly filled block value by value, so that blocks stay aligned.
        while self.block_count != 0 && !rest.is_empty() {
            self.push(rest[0]);
            rest = &rest[1..];
        }
        let mut runs = rest.chunks_exact(BLOCK as usize);
        for run in &mut runs {
            let shift = run[0];
            let mut sums = [0.0f64; 4];
            let mut squares = [0.0f64; 4];
            let mut finite = true;
            for lanes in run.chunks_exact(4) {
                for lane in 0..4 {
                    let deviation = lanes[lane] - shift;
                    sums[lane] += deviation;
                    squares[lane] += deviation * deviation;
                    finite &= lanes[lane].is_finite();
                }
            }
            if finite {
                self.block_count = BLOCK;
                self.block_shift = shift;
                self.block_sum = (sums[0] + sums[1]) + (sums[2] + sums[3]);
                self.block_sum_of_squares = (squares[0] + squares[1]) + (squares[2] + squares[3]);
                self.fold_block();
            } else {
                for &x in run {
                    self.push(x);
                }
                // The run's finite values form a short block: fold it so blocks stay aligned.
                if self.block_count > 0 {
                    self.fold_block();
                }
            }
        }
        for &x in runs.remainder() {
            self.push(x);
        }
    }

    #[inline]
    fn block_moments(&self) -> Moments {
        if self.block_count == 0 {
            return Moments {
                count: 0,
                mean: 0.0,
                m2: 0.0,
            };
        }
        let count = f64::from(self.block_count);
        let mean_deviation = self.block_sum / count;
        // Σ(x−s)² − (Σ(x−s))²/k, never negative; exactly 0 for a constant block.
        let m2 = (self.block_sum_of_squares - self.block_sum * mean_deviation).max(0.0);
        Moments {
            count: u64::from(self.block_count),
            mean: self.block_shift + mean_deviation,
            m2,
        }
    }

    #[inline]
    fn folded_moments(&self) -> Moments {
        Moments {
            count: self.folded_count,
            mean: self.folded_mean,
            m2: self.folded_m2,
        }
    }

    #[inline]
    fn fold_block(&mut self) {
        let combined = self.folded_moments().combine(self.block_moments());
        self.folded_count = combined.count;
        self.folded_mean = combined.mean;
        self.folded_m2 = combined.m2;
        self.block_count = 0;
        self.block_sum = 0.0;
        self.block_sum_of_squares = 0.0;
    }

    #[inline]
    fn moments(&self) -> Moments {
        self.folded_moments().combine(self.block_moments())
    }

    /// Combines another accumulator's samples into this one (Chan's formula). The result
    /// depends only on the two operands, so a fixed merge order reproduces bit for bit.
    ///
    /// ```
    /// use mc_estimate::Accumulator;
    /// let (mut left, mut right, mut all) = (Accumulator::new(), Accumulator::new(), Accumulator::new());
    /// for i in 0..100 { let x = i as f64; if i < 30 { left.push(x) } else { right.push(x) }; all.push(x); }
    /// left.merge(&right);
    /// assert!((left.mean() - all.mean()).abs() <= 1e-13);
    /// assert_eq!(left.count(), 100);
    /// ```
    pub fn merge(&mut self, other: &Accumulator) {
        let combined = self.moments().combine(other.moments());
        *self = Accumulator {
            folded_count: combined.count,
            folded_mean: combined.mean,
            folded_m2: combined.m2,
            nan_count: self.nan_count + other.nan_count,
            infinite_count: self.infinite_count + other.infinite_count,
            ..Accumulator::new()
        };
    }

    /// The number of finite samples.
    #[inline]
    pub fn count(&self) -> u64 {
        self.folded_count + u64::from(self.block_count)
    }

    /// The number of NaN samples seen (not part of the mean).
    #[inline]
    pub fn nan_count(&self) -> u64 {
        self.nan_count
    }

    /// The number of ±∞ samples seen (not part of the mean).
    #[inline]
    pub fn infinite_count(&self) -> u64 {
        self.infinite_count
    }

    /// NaN and ±∞ samples together.
    #[inline]
    pub fn non_finite_count(&self) -> u64 {
        self.nan_count + self.infinite_count
    }

    /// The mean of the finite samples; 0 when there are none.
    #[inline]
    pub fn mean(&self) -> f64 {
        self.moments().mean
    }

    /// M₂ = Σ (xᵢ − x̄)².
    #[inline]
    pub fn sum_of_squared_deviations(&self) -> f64 {
        self.moments().m2
    }

    /// The unbiased sample variance M₂/(n − 1); +∞ for fewer than two samples, since
    /// nothing is known of the spread.
    #[inline]
    pub fn sample_variance(&self) -> f64 {
        let moments = self.moments();
        if moments.count < 2 {
            f64::INFINITY
        } else {
            moments.m2 / (moments.count - 1) as f64
        }
    }

    /// The estimated variance of the mean, s²/n; +∞ for fewer than two samples.
    #[inline]
    pub fn variance_of_mean(&self) -> f64 {
        let moments = self.moments();
        if moments.count < 2 {
            f64::INFINITY
        } else {
            moments.m2 / (moments.count - 1) as f64 / moments.count as f64
        }
    }

    /// The mean as an [`crate::Estimate`] with n − 1 degrees of freedom, under the default
    /// [`NonFinitePolicy::Reject`]: if any term was NaN or ±∞ the estimate is marked not
    /// trustworthy ([`crate::Estimate::is_trustworthy`]).
    pub fn to_estimate(&self) -> crate::Estimate {
        self.to_estimate_with(NonFinitePolicy::Reject)
    }

    /// The mean as an [`crate::Estimate`] under a chosen [`NonFinitePolicy`]; the count of
    /// non-finite terms is reported whatever the policy. With [`NonFinitePolicy::CountAsZero`]
    /// the non-finite terms enter the mean and variance as zeros (Chan's formula with k zeros,
    /// computed on the fly: the accumulator itself is unchanged).
    pub fn to_estimate_with(&self, policy: NonFinitePolicy) -> crate::Estimate {
        let non_finite = self.non_finite_count();
        let moments = match policy {
            NonFinitePolicy::CountAsZero => self.moments().combine(Moments {
                count: non_finite,
                mean: 0.0,
                m2: 0.0,
            }),
            NonFinitePolicy::Reject | NonFinitePolicy::Skip => self.moments(),
        };
        let variance_of_mean = if moments.count < 2 {
            f64::INFINITY
        } else {
            moments.m2 / (moments.count - 1) as f64 / moments.count as f64
        };
        crate::Estimate {
            value: moments.mean,
            variance_of_mean,
            samples: moments.count,
            degrees_of_freedom: moments.count.saturating_sub(1),
            non_finite,
            non_finite_policy: policy,
        }
    }
}

/// A streaming bivariate accumulator: means, variances and the covariance of pairs (x, y),
/// with Welford/Chan updates. Used by control variates.
#[derive(Clone, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CovarianceAccumulator {
    count: u64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    mean_x: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    mean_y: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    m2_x: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    m2_y: f64,
    #[cfg_attr(feature = "serde", serde(with = "crate::exact_float"))]
    co_moment: f64,
    non_finite: u64,
}

impl CovarianceAccumulator {
    /// An empty accumulator.
    pub const fn new() -> Self {
        Self {
            count: 0,
            mean_x: 0.0,
            mean_y: 0.0,
            m2_x: 0.0,
            m2_y: 0.0,
            co_moment: 0.0,
            non_finite: 0,
        }
    }

    /// Adds a pair; a pair with a non-finite member is counted and skipped.
    #[inline]
    pub fn push(&mut self, x: f64, y: f64) {
        if !(x.is_finite() && y.is_finite()) {
            self.non_finite += 1;
            return;
        }
        self.count += 1;
        let n = self.count as f64;
        let delta_x = x - self.mean_x;
        let delta_y = y - self.mean_y;
        self.mean_x += delta_x / n;
        self.mean_y += delta_y / n;
        self.m2_x += delta_x * (x - self.mean_x);
        self.m2_y += delta_y * (y - self.mean_y);
        self.co_moment += delta_x * (y - self.mean_y);
    }

    /// Combines another accumulator's pairs into this one.
    pub fn merge(&mut self, other: &CovarianceAccumulator) {
        if other.count == 0 {
            self.non_finite += other.non_finite;
            return;
        }
        if self.count == 0 {
            let non_finite = self.non_finite + other.non_finite;
            *self = other.clone();
            self.non_finite = non_finite;
            return;
        }
        let count = self.count + other.count;
        let weight_other = other.count as f64 / count as f64;
        let delta_x = other.mean_x - self.mean_x;
        let delta_y = other.mean_y - self.mean_y;
        let cross = self.count as f64 * weight_other;
        self.m2_x += other.m2_x + delta_x * delta_x * cross;
        self.m2_y += other.m2_y + delta_y * delta_y * cross;
        self.co_moment += other.co_moment + delta_x * delta_y * cross;
        self.mean_x += delta_x * weight_other;
        self.mean_y += delta_y * weight_other;
        self.count = count;
        self.non_finite += other.non_finite;
    }

    /// The number of finite pairs.
    pub fn count(&self) -> u64 {
        self.count
    }
    /// Pairs skipped for a non-finite member.
    pub fn non_finite_count(&self) -> u64 {
        self.non_finite
    }
    /// The mean of x.
    pub fn mean_x(&self) -> f64 {
        self.mean_x
    }
    /// The mean of y.
    pub fn mean_y(&self) -> f64 {
        self.mean_y
    }
    /// Σ (xᵢ − x̄)².
    pub fn sum_of_squared_deviations_x(&self) -> f64 {
        self.m2_x
    }
    /// Σ (yᵢ − ȳ)².
    pub fn sum_of_squared_deviations_y(&self) -> f64 {
        self.m2_y
    }
    /// Σ (xᵢ − x̄)(yᵢ − ȳ).
    pub fn co_moment(&self) -> f64 {
        self.co_moment
    }
}
