//! Samplers with closed-form inverse CDFs: [`Exponential`], [`TruncatedExponential`],
//! [`PowerLaw`], [`Linear`] and [`Tent`]. None allocates.
//!
//! (Over 800 lines: five closed-form samplers in one layout, sharing the math helpers; about 150
//! lines each with their docs.)

use mc_core::{Float, Sampler, kernels};

use crate::math::{self, below_one, clamp};
use crate::{ContinuousSampler, InversionError};

/// The first value from `start` (inclusive), stepping towards `up`, where `positive` holds,
/// within a few steps. `None` if there is none.
fn first_where<F: Float>(start: F, up: bool, positive: impl Fn(F) -> bool) -> Option<F> {
    let mut x = start;
    for _ in 0..64 {
        if positive(x) {
            return Some(x);
        }
        x = if up { x.next_up() } else { x.next_down() };
    }
    None
}

fn check_finite_positive<F: Float>(name: &'static str, value: F) -> Result<f64, InversionError> {
    let v = value.into_f64();
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(InversionError::InvalidParameter {
            name,
            value: v,
            requirement: "must be finite and > 0",
        })
    }
}

// ---------------------------------------------------------------------------------------------

/// The exponential distribution of rate λ on `[0, ∞)`.
///
/// - pdf `p(x) = λ·e^(−λx)` for `x ≥ 0` (length measure), 0 for `x < 0`;
/// - cdf `P(x) = 1 − e^(−λx) = −expm1(−λx)`;
/// - sample `x = −ln_1p(−u)/λ` by [`kernels::ln_1p`]; in f32 the whole expression is evaluated
///   in f64 (as `−ln_1p(−u)·(1/λ)`) and rounded once. Unlike the naive `−ln(1 − u)/λ`, which in f32
///   returns 0 for every `u < 2⁻²⁵` and is twice too large near `u = 3·10⁻⁸` (because `1 − u`
///   rounds), it keeps full relative precision as `u → 0`;
/// - invert `u = −expm1(−λx)`, clamped below 1.
///
/// The tail stops where the uniform stops: the largest output, at `u = F::ONE_MINUS_EPSILON`,
/// is `ln(2²⁴)/λ ≈ 16.64/λ` in f32 and `ln(2⁵³)/λ ≈ 36.74/λ` in f64
/// ([`Exponential::max_sample`]). No output is NaN, infinite or negative.
///
/// Accuracy (measured, see the crate docs): the f32 sample is within 1 ulp of the correctly
/// rounded value at every f32 `u` in `[0, 1)`, for every rate; in f64 the division by λ adds
/// its rounding, at most 1 more ulp, for λ ≠ 1.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, Exponential};
/// let exponential = Exponential::<f32>::new(2.0)?;
/// let x = exponential.sample(0.5);
/// assert!((x - core::f32::consts::LN_2 / 2.0).abs() <= 1e-7);
/// assert_eq!(exponential.sample(0.0), 0.0);
/// assert!((exponential.cdf(x) - 0.5).abs() <= 1e-7);
/// assert!(exponential.sample(f32::ONE_MINUS_EPSILON).is_finite());
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponential<F: Float> {
    rate: F,
    /// 1/λ in f64, for the f32 path.
    inverse_rate: f64,
    max_sample: F,
}

impl<F: Float> Exponential<F> {
    /// The exponential of rate `rate` (λ).
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"rate"`) if the rate is NaN, ≤ 0 or infinite, or
    /// so small that the largest sample overflows `F` or its density underflows to 0.
    pub fn new(rate: F) -> Result<Self, InversionError> {
        check_finite_positive("rate", rate)?;
        let candidate = Self {
            rate,
            inverse_rate: 1.0 / rate.into_f64(),
            max_sample: F::ZERO,
        };
        let max_sample = candidate.sample(F::ONE_MINUS_EPSILON);
        if !max_sample.is_finite() || candidate.pdf(max_sample) <= F::ZERO {
            return Err(InversionError::InvalidParameter {
                name: "rate",
                value: rate.into_f64(),
                requirement: "must be finite and > 0, with a finite largest sample of positive density",
            });
        }
        Ok(Self {
            max_sample,
            ..candidate
        })
    }

    /// λ.
    #[inline]
    pub fn rate(&self) -> F {
        self.rate
    }

    /// The mean, 1/λ.
    #[inline]
    pub fn mean(&self) -> F {
        F::ONE / self.rate
    }

    /// The largest value [`Sampler::sample`] returns: `sample(F::ONE_MINUS_EPSILON)`.
    #[inline]
    pub fn max_sample(&self) -> F {
        self.max_sample
    }
}

impl<F: Float> Sampler<F> for Exponential<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        if F::MANTISSA_DIGITS <= 24 {
            F::from_f64(-kernels::ln_1p_wide(-u) * self.inverse_rate)
        } else {
            -kernels::ln_1p(-u) / self.rate
        }
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        if x >= F::ZERO && x.is_finite() {
            self.rate * kernels::exp(-self.rate * x)
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Exponential<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for Exponential<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        if x > F::ZERO {
            -kernels::exp_m1(-self.rate * x)
        } else if x.is_nan() {
            x
        } else {
            F::ZERO
        }
    }

    /// `(0, ∞)`: the mathematical support. Samples stop at [`Exponential::max_sample`].
    #[inline]
    fn support(&self) -> (F, F) {
        (F::ZERO, F::infinity())
    }
}

// ---------------------------------------------------------------------------------------------

/// Below this `k = λ·max` the truncated exponential switches to its first-order series, which
/// is then exact to f64 precision (the next term is `O(k²) < 10⁻¹⁸`).
const SERIES_BELOW: f64 = 1e-9;

/// The exponential of rate λ ≥ 0 truncated to `[0, max]`: free-flight distances in a medium
/// up to the next surface.
///
/// With `k = λ·max`:
/// - pdf `p(x) = λ·e^(−λx) / (1 − e^(−k))` on `[0, max]` (length measure), 0 outside;
/// - cdf `P(x) = expm1(−λx) / expm1(−k)`;
/// - sample `x = −ln_1p(u·expm1(−k))/λ`;
/// - invert `u = P(x)`, clamped below 1.
///
/// As `λ → 0` it tends smoothly to the uniform on `[0, max]`, and `λ = 0` *is* the uniform:
/// below `k = 10⁻⁹` it evaluates the first-order series `p = (1 + k/2 − λx)/max`,
/// `P = s(1 + k(1 − s)/2)` with `s = x/max`, `x = max·u·(1 − k(1 − u)/2)`, which agree with the
/// closed forms to f64 precision there, so nothing divides by zero or loses digits to
/// underflow. Computed in f64 and rounded to `F`.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, TruncatedExponential};
/// let flight = TruncatedExponential::<f64>::new(1.0, 2.0)?;
/// let x = flight.sample(0.5);
/// assert!(x > 0.0 && x < 2.0);
/// assert!((flight.cdf(x) - 0.5).abs() <= 1e-15);
/// // Rate 0 is the uniform distribution.
/// let uniform = TruncatedExponential::<f64>::new(0.0, 2.0)?;
/// assert_eq!(uniform.sample(0.25), 0.5);
/// assert_eq!(uniform.pdf(1.0), 0.5);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TruncatedExponential<F: Float> {
    rate: f64,
    max: f64,
    /// λ·max.
    k: f64,
    /// expm1(−k).
    expm1_minus_k: f64,
    /// k / (1 − e^(−k)), the density at 0 times max.
    normalization: f64,
    max_f: F,
}

impl<F: Float> TruncatedExponential<F> {
    /// The exponential of rate `rate` ≥ 0 truncated to `[0, max]`.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] with `"rate"` if the rate is NaN, negative or
    /// infinite, with `"max"` if `max` is NaN, ≤ 0 or infinite, and with `"rate"` if the
    /// density underflows to 0 inside the range samples reach.
    pub fn new(rate: F, max: F) -> Result<Self, InversionError> {
        let rate64 = rate.into_f64();
        if !(rate64.is_finite() && rate64 >= 0.0) {
            return Err(InversionError::InvalidParameter {
                name: "rate",
                value: rate64,
                requirement: "must be finite and ≥ 0",
            });
        }
        let max64 = check_finite_positive("max", max)?;
        let k = rate64 * max64;
        let expm1_minus_k = math::exp_m1(-k);
        let normalization = if k < SERIES_BELOW {
            1.0 + 0.5 * k
        } else {
            k / -expm1_minus_k
        };
        let sampler = Self {
            rate: rate64,
            max: max64,
            k,
            expm1_minus_k,
            normalization,
            max_f: max,
        };
        let largest = sampler.sample(F::ONE_MINUS_EPSILON);
        if !(sampler.pdf(largest) > F::ZERO && sampler.pdf(F::ZERO).is_finite()) {
            return Err(InversionError::InvalidParameter {
                name: "rate",
                value: rate64,
                requirement: "must keep the density finite and positive on [0, max] in this precision",
            });
        }
        Ok(sampler)
    }

    /// λ.
    #[inline]
    pub fn rate(&self) -> F {
        F::from_f64(self.rate)
    }

    /// The upper end of the support.
    #[inline]
    pub fn max(&self) -> F {
        self.max_f
    }

    #[inline]
    fn cdf64(&self, x: f64) -> f64 {
        if self.k < SERIES_BELOW {
            let s = x / self.max;
            s * (1.0 + 0.5 * self.k * (1.0 - s))
        } else {
            math::exp_m1(-self.rate * x) / self.expm1_minus_k
        }
    }
}

impl<F: Float> Sampler<F> for TruncatedExponential<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let u = u.into_f64();
        let x = if self.k < SERIES_BELOW {
            self.max * u * (1.0 - 0.5 * self.k * (1.0 - u))
        } else {
            -math::ln_1p(u * self.expm1_minus_k) / self.rate
        };
        F::from_f64(clamp(x, 0.0, self.max))
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if !(x >= 0.0 && x <= self.max) {
            return F::ZERO;
        }
        let decay = if self.k < SERIES_BELOW {
            1.0 - self.rate * x
        } else {
            math::exp(-self.rate * x)
        };
        F::from_f64(self.normalization * decay / self.max)
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        F::from_f64(below_one(clamp(
            self.cdf64(clamp(x.into_f64(), 0.0, self.max)),
            0.0,
            1.0,
        )))
        .clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for TruncatedExponential<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for TruncatedExponential<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        F::from_f64(clamp(self.cdf64(clamp(x, 0.0, self.max)), 0.0, 1.0))
    }

    #[inline]
    fn support(&self) -> (F, F) {
        (F::ZERO, self.max_f)
    }
}

// ---------------------------------------------------------------------------------------------

/// How [`PowerLaw`] evaluates `u^(1/a)`, `x^a` and `a·x^(a−1)`: exactly for the three exponents
/// with a correctly rounded form, else through the logarithm and the exponential.
#[derive(Clone, Copy, Debug, PartialEq)]
enum PowerForm {
    /// `a = 1`: `x = u`, the uniform.
    Uniform,
    /// `a = ½`: `x = u·u`, `P(x) = √x`.
    Square,
    /// `a = 2`: `x = √u`, `P(x) = x·x`.
    SquareRoot,
    /// Any other `a`: `x = exp(ln u / a)`, `P(x) = exp(a·ln x)`.
    General,
}

/// The power-law distribution of exponent `a > 0` on `[0, 1]`, Beta(a, 1): importance sampling
/// of integrands with an integrable singularity at 0.
///
/// - pdf `p(x) = a·x^(a−1)` for `0 ≤ x ≤ 1` (length measure), 0 outside: `+∞` at 0 for
///   `a < 1`, 0 at 0 for `a > 1`, 1 everywhere for `a = 1`; samples stay in `[0, 1)`, but the
///   density is `a` at 1, as for [`Linear`], so that a point rounded to 1 keeps its density;
/// - cdf `P(x) = x^a`;
/// - sample `x = u^(1/a) = exp(ln u / a)` by [`kernels::ln`] and [`kernels::exp`], evaluated in
///   f64 and rounded once to `F`; exactly (one rounding) `x = u` for `a = 1`, `x = u·u` for
///   `a = ½` and `x = √u` for `a = 2`;
/// - invert `u = x^a`, clamped below 1.
///
/// With `a = ½`, `f(x) = x^(−½)·g(x)` has `f/p = 2·g(x)`: bounded weights and finite variance,
/// where uniform sampling of `x^(−½)` has infinite variance.
///
/// Samples are clamped to `[lowest, 1 − ulp]` ([`PowerLaw::lowest_sample`]): `lowest` is 0
/// for `a = 1`, otherwise the smallest `x` of finite positive density: the smallest positive
/// subnormal for every accepted `a < 1`, and for `a > 1` where `a·x^(a−1)` stops underflowing
/// (`1.5·10⁻²³` at `a = 3`, 0.895 at `a = 10³` in f32). So `u = 0` returns 0 only for `a = 1`,
/// and no sample has a density of 0 or `+∞`. At the top, `u^(1/a)` rounds to 1 for `u` near 1
/// once `a > 2`; those samples are the largest value below 1, `1 − 2⁻²⁴` or `1 − 2⁻⁵³`. No
/// output is NaN, infinite or outside `[0, 1)`.
///
/// Valid exponents (measured): those with less than ε of the mass (2⁻²³ in f32, 2⁻⁵² in f64)
/// below `lowest`, `a ≥` about 0.1544 in f32 and 0.0484 in f64 (at `a = 10⁻³` 91% of the mass
/// lies below the smallest positive f32, and 49% below the smallest positive f64, so no uniform
/// could reach it), up to `a ≤ 1/ε` (2²³ ≈ 8.4·10⁶ in f32, 2⁵² ≈ 4.5·10¹⁵ in f64): beyond it
/// the density changes by more than a factor e from one float to the next below 1 (at
/// `a = 3.5·10⁸` in f32, `P` jumps from `e⁻²⁰·⁶` to 1 across the last ulp), so the samples
/// would pile onto a few floats and no round-trip bound would hold.
///
/// Accuracy (measured): the f32 sample is within 1 ulp of the correctly rounded `u^(1/a)`, and
/// equal to it (0 ulps from the f64 `powf` reference) at every `u = k·2⁻²⁴` for twelve
/// exponents from 0.1544 to 8·10⁶ (`tests/power_law_lattice.rs`). In f64 the rounding of `ln u / a` is amplified by
/// `|ln x|`: the relative error is about `1.5·|ln x|` ulps (measured against 200-bit values
/// at 3000 uniforms per exponent: 0.65 ulp at `a = 10³`, 31 at `a = 3` near `x = 4·10⁻¹⁷`,
/// 373 at `a = 0.3` near `x = 4·10⁻¹¹⁵`); it is one rounding for `a ∈ {½, 1, 2}`. The round trip is not affected:
/// `P = x^a` has `a` times the relative error of `x`, about `1.5·|ln u|` ulps of `u`, at most
/// 0.55ε absolute.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, PowerLaw};
/// let singular = PowerLaw::<f32>::new(0.5)?; // p(x) = 1/(2√x)
/// assert_eq!(singular.sample(0.5), 0.25);
/// assert_eq!(singular.pdf(0.25), 1.0);
/// assert_eq!(singular.cdf(0.25), 0.5);
/// assert!(singular.sample(0.0) > 0.0 && singular.pdf(singular.sample(0.0)).is_finite());
/// let steep = PowerLaw::<f32>::new(1e3)?;
/// assert!(steep.sample(f32::ONE_MINUS_EPSILON) < 1.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw<F: Float> {
    exponent: F,
    /// a in f64.
    exponent64: f64,
    form: PowerForm,
    lowest: F,
}

impl<F: Float> PowerLaw<F> {
    /// The power law of exponent `exponent` (a): density `a·x^(a−1)` on `[0, 1]`.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"exponent"`) if it is NaN, ≤ 0 or infinite; so
    /// small that ε or more of the mass lies below the smallest positive sample (`a <` about
    /// 0.1544 in f32, 0.0484 in f64); or above `1/ε` (2²³ ≈ 8.4·10⁶ in f32, 2⁵² ≈ 4.5·10¹⁵ in
    /// f64), where the density changes by more than a factor e between adjacent floats below 1
    /// and the samples crowd into a few of them.
    pub fn new(exponent: F) -> Result<Self, InversionError> {
        let exponent64 = check_finite_positive("exponent", exponent)?;
        let form = if exponent64 == 1.0 {
            PowerForm::Uniform
        } else if exponent64 == 0.5 {
            PowerForm::Square
        } else if exponent64 == 2.0 {
            PowerForm::SquareRoot
        } else {
            PowerForm::General
        };
        let candidate = Self {
            exponent,
            exponent64,
            form,
            lowest: F::ZERO,
        };
        // The density does not depend on `lowest`.
        let usable = |x: F| {
            let density = candidate.pdf(x);
            density > F::ZERO && density.is_finite()
        };
        let top = F::ONE_MINUS_EPSILON;
        let lowest = if usable(F::ZERO) {
            F::ZERO
        } else {
            math::bisect(top, F::ZERO, usable)
        };
        // Over one ulp of x (at most ε·x) ln p changes by (a − 1)·ε at most: for a ≤ 1/ε the
        // density changes by less than a factor e between adjacent samples, so rounding a
        // sample moves P(x) by the p(x)·ulp(x) of the round-trip bound.
        let smooth = exponent64 <= 1.0 / F::epsilon().into_f64();
        if !(smooth && usable(top) && usable(lowest) && candidate.cdf(lowest) <= F::epsilon()) {
            return Err(InversionError::InvalidParameter {
                name: "exponent",
                value: exponent64,
                requirement: if F::MANTISSA_DIGITS <= 24 {
                    "must be finite, ≥ about 0.1544 (less than ε of the mass below the smallest positive f32) and ≤ 1/ε = 2²³ (the density changing by less than a factor e per ulp)"
                } else {
                    "must be finite, ≥ about 0.0484 (less than ε of the mass below the smallest positive f64) and ≤ 1/ε = 2⁵² (the density changing by less than a factor e per ulp)"
                },
            });
        }
        Ok(Self {
            lowest,
            ..candidate
        })
    }

    /// a.
    #[inline]
    pub fn exponent(&self) -> F {
        self.exponent
    }

    /// The mean, `a/(a + 1)`.
    #[inline]
    pub fn mean(&self) -> F {
        F::from_f64(self.exponent64 / (self.exponent64 + 1.0))
    }

    /// The smallest value [`Sampler::sample`] returns, `sample(0)`: 0 for `a = 1`, else the
    /// smallest `x > 0` of finite positive density.
    #[inline]
    pub fn lowest_sample(&self) -> F {
        self.lowest
    }

    /// `x^a` for `0 ≤ x < 1`, in f64.
    #[inline]
    fn power(&self, x: f64) -> f64 {
        match self.form {
            PowerForm::Uniform => x,
            PowerForm::Square => math::sqrt(x),
            PowerForm::SquareRoot => x * x,
            PowerForm::General => math::exp(self.exponent64 * kernels::ln_f64(x)),
        }
    }
}

impl<F: Float> Sampler<F> for PowerLaw<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let x = match self.form {
            PowerForm::Uniform => u,
            // One rounding each: u·u of two f32 is exact in f64, √ is correctly rounded.
            PowerForm::Square => F::from_f64(u.into_f64() * u.into_f64()),
            PowerForm::SquareRoot => kernels::sqrt(u),
            PowerForm::General => {
                F::from_f64(math::exp(kernels::ln_f64(u.into_f64()) / self.exponent64))
            }
        };
        if x < self.lowest {
            self.lowest
        } else if x > F::ONE_MINUS_EPSILON {
            F::ONE_MINUS_EPSILON
        } else {
            x
        }
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if !(0.0..=1.0).contains(&x) {
            return F::ZERO;
        }
        let density = match self.form {
            PowerForm::Uniform => 1.0,
            PowerForm::Square => 0.5 / math::sqrt(x),
            PowerForm::SquareRoot => 2.0 * x,
            PowerForm::General => {
                self.exponent64 * math::exp((self.exponent64 - 1.0) * kernels::ln_f64(x))
            }
        };
        F::from_f64(density)
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for PowerLaw<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for PowerLaw<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            F::nan()
        } else if x <= 0.0 {
            F::ZERO
        } else if x >= 1.0 {
            F::ONE
        } else {
            F::from_f64(clamp(self.power(x), 0.0, 1.0))
        }
    }

    /// `(0, 1)`: every sample is in `[lowest_sample, 1 − ulp]`.
    #[inline]
    fn support(&self) -> (F, F) {
        (F::ZERO, F::ONE)
    }
}

// ---------------------------------------------------------------------------------------------

/// The density linear between `a` at 0 and `b` at 1, on `[0, 1]`.
///
/// - pdf `p(x) = 2((1 − x)·a + x·b)/(a + b)` (length measure), 0 outside `[0, 1]`;
/// - cdf `P(x) = x·(a(2 − x) + b·x)/(a + b)`;
/// - sample: the root of `P(x) = u` in the cancellation-free form
///   `x = u(a + b)/(a + √((1 − u)a² + u·b²))`, exact for `a = b` (`x = u`) and free of 0/0;
/// - invert `u = P(x)`, clamped below 1.
///
/// Where the density vanishes at an end (`a = 0` or `b = 0`), samples are kept off that single
/// point, so the returned pdf is never 0. Computed in f64 and rounded to `F`.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::Linear;
/// let ramp = Linear::<f64>::new(0.0, 1.0)?; // p(x) = 2x
/// assert!((ramp.sample(0.25) - 0.5).abs() <= 1e-15);
/// assert_eq!(ramp.pdf(0.5), 1.0);
/// assert!(ramp.pdf(ramp.sample(0.0)) > 0.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linear<F: Float> {
    a: f64,
    b: f64,
    lowest: F,
    highest: F,
}

impl<F: Float> Linear<F> {
    /// The density proportional to `(1 − x)·a + x·b` on `[0, 1]`.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"a"` or `"b"`) for a NaN, negative or infinite
    /// end value; [`InversionError::AllZero`] if both are 0.
    pub fn new(a: F, b: F) -> Result<Self, InversionError> {
        let check = |name, value: F| {
            let v = value.into_f64();
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(InversionError::InvalidParameter {
                    name,
                    value: v,
                    requirement: "must be finite and ≥ 0",
                })
            }
        };
        let (a64, b64) = (check("a", a)?, check("b", b)?);
        if a64 == 0.0 && b64 == 0.0 {
            return Err(InversionError::AllZero { entries: 2 });
        }
        let scale = if a64 > b64 { a64 } else { b64 };
        let mut sampler = Self {
            a: a64 / scale,
            b: b64 / scale,
            lowest: F::ZERO,
            highest: F::ONE,
        };
        let positive = |x: F| sampler.pdf(x) > F::ZERO;
        let lowest = first_where(F::ZERO, true, positive);
        let highest = first_where(F::ONE, false, positive);
        match (lowest, highest) {
            (Some(lowest), Some(highest)) => {
                sampler.lowest = lowest;
                sampler.highest = highest;
                Ok(sampler)
            }
            _ => Err(InversionError::InvalidParameter {
                name: if a64 == 0.0 { "b" } else { "a" },
                value: if a64 == 0.0 { b64 } else { a64 },
                requirement: "must keep the density finite and positive over [0, 1] in this precision",
            }),
        }
    }
}

impl<F: Float> Sampler<F> for Linear<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let x = F::from_f64(math::invert_linear(u.into_f64(), self.a, self.b));
        if x < self.lowest {
            self.lowest
        } else if x > self.highest {
            self.highest
        } else {
            x
        }
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if !(0.0..=1.0).contains(&x) {
            return F::ZERO;
        }
        F::from_f64(2.0 * ((1.0 - x) * self.a + x * self.b) / (self.a + self.b))
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Linear<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for Linear<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        F::from_f64(math::linear_cdf(clamp(x, 0.0, 1.0), self.a, self.b))
    }

    #[inline]
    fn support(&self) -> (F, F) {
        (F::ZERO, F::ONE)
    }
}

// ---------------------------------------------------------------------------------------------

/// The tent (triangle) of half-width `r` centred on 0, on `[−r, r]`: a reconstruction filter.
///
/// - pdf `p(x) = (1 − |x|/r)/r` (length measure), 0 outside `[−r, r]`;
/// - cdf `P(x) = (1 + x/r)²/2` for `x ≤ 0`, `1 − (1 − x/r)²/2` for `x ≥ 0`;
/// - sample: for `u < ½`, with `v = 2u`, `x = −r(1 − v)/(1 + √v)`; otherwise, with
///   `v = 2u − 1`, `x = r·v/(1 + √(1 − v))`. Both are the cancellation-free forms of
///   `∓r(1 − √(·))`, and each is monotone in `u` operation by operation;
/// - invert `u = P(x)`, clamped below 1.
///
/// Samples are kept off the two ends `±r`, where the density is 0. Computed in f64 and rounded
/// to `F`.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::Tent;
/// let tent = Tent::<f32>::new(2.0)?;
/// assert_eq!(tent.sample(0.5), 0.0);
/// assert_eq!(tent.pdf(0.0), 0.5);
/// assert!(tent.sample(0.0) > -2.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tent<F: Float> {
    radius: f64,
    lowest: F,
    highest: F,
    radius_f: F,
}

impl<F: Float> Tent<F> {
    /// The tent of half-width `radius`.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"radius"`) if it is NaN, ≤ 0 or infinite, or so
    /// small or large that the density is not representable in `F`.
    pub fn new(radius: F) -> Result<Self, InversionError> {
        let radius64 = check_finite_positive("radius", radius)?;
        let mut sampler = Self {
            radius: radius64,
            lowest: -radius,
            highest: radius,
            radius_f: radius,
        };
        let positive = |x: F| sampler.pdf(x) > F::ZERO;
        let lowest = first_where(-radius, true, positive);
        let highest = first_where(radius, false, positive);
        match (lowest, highest) {
            (Some(lowest), Some(highest)) if sampler.pdf(F::ZERO).is_finite() => {
                sampler.lowest = lowest;
                sampler.highest = highest;
                Ok(sampler)
            }
            _ => Err(InversionError::InvalidParameter {
                name: "radius",
                value: radius64,
                requirement: "must be finite and > 0, with a finite peak density",
            }),
        }
    }

    /// The half-width r.
    #[inline]
    pub fn radius(&self) -> F {
        self.radius_f
    }
}

impl<F: Float> Sampler<F> for Tent<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let u = u.into_f64();
        let r = self.radius;
        let x = if u < 0.5 {
            let v = 2.0 * u;
            -r * ((1.0 - v) / (1.0 + math::sqrt(v)))
        } else {
            let v = 2.0 * u - 1.0;
            r * (v / (1.0 + math::sqrt(1.0 - v)))
        };
        let x = F::from_f64(x);
        if x < self.lowest {
            self.lowest
        } else if x > self.highest {
            self.highest
        } else {
            x
        }
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        let magnitude = if x < 0.0 { -x } else { x };
        if !(magnitude <= self.radius) {
            return F::ZERO;
        }
        F::from_f64((1.0 - magnitude / self.radius) / self.radius)
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Tent<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for Tent<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        let r = self.radius;
        let x = clamp(x, -r, r);
        let p = if x <= 0.0 {
            let s = (r + x) / r;
            0.5 * s * s
        } else {
            let s = (r - x) / r;
            1.0 - 0.5 * s * s
        };
        F::from_f64(p)
    }

    #[inline]
    fn support(&self) -> (F, F) {
        (-self.radius_f, self.radius_f)
    }
}
