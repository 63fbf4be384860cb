//! Samplers with closed-form inverse CDFs: [`Exponential`], [`TruncatedExponential`],
//! [`Linear`] and [`Tent`]. None allocates.
//!
//! (Over 600 lines: four closed-form samplers in one layout, sharing the math helpers; about 150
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
