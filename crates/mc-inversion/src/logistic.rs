//! The logistic distribution, [`Logistic`], and its restriction to an interval,
//! [`TrimmedLogistic`] (pbrt-v4's hair BSDF samples azimuthal scattering with it on `[−π, π]`).
//!
//! Everything is evaluated in f64 and rounded once to `F`. With `σ(t) = 1/(1 + e^(−t))` the
//! standard logistic CDF and `σ(−t) = 1 − σ(t)` its complement, both are formed from
//! `e^(−|t|)`, so neither tail ever subtracts from 1.

use mc_core::{Float, Sampler, kernels};

use crate::math::{self, clamp};
use crate::{ContinuousSampler, InversionError};

/// σ(t) = 1/(1 + e^(−t)), with relative accuracy in both tails' small values: for `t < 0`
/// it is `e^t/(1 + e^t)`. NaN for NaN.
#[inline]
fn sigmoid(t: f64) -> f64 {
    let e = math::exp(-t.abs());
    if t < 0.0 {
        e / (1.0 + e)
    } else {
        1.0 / (1.0 + e)
    }
}

/// The standard logistic density `e^(−|t|)/(1 + e^(−|t|))²` (even in t); 0 for NaN.
#[inline]
fn standard_pdf(t: f64) -> f64 {
    let e = math::exp(-t.abs());
    let density = e / ((1.0 + e) * (1.0 + e));
    if density.is_nan() { 0.0 } else { density }
}

/// σ(β) − σ(α) for `α ≤ β`, accurate wherever it is representable: for `β − α < 1` as the
/// product `σ(α)·σ(−β)·expm1(β − α)` (no cancellation, however close α and β), otherwise as
/// a difference of two values at least a factor e apart, taken on the side of 0 where both
/// are small.
#[inline]
fn mass_between(alpha: f64, beta: f64, width: f64) -> f64 {
    if width < 1.0 {
        sigmoid(alpha) * sigmoid(-beta) * math::exp_m1(width)
    } else if alpha >= 0.0 {
        sigmoid(-alpha) - sigmoid(-beta)
    } else if beta <= 0.0 {
        sigmoid(beta) - sigmoid(alpha)
    } else {
        // Both below ½, so 1 − (…) loses nothing.
        1.0 - (sigmoid(alpha) + sigmoid(-beta))
    }
}

/// ln(w/(1 − w)) for `w ∈ (0, ½]` in the form `−ln_1p((1 − 2w)/w)`, accurate to a few ulps
/// relative everywhere, ½ included (where the naive `ln w − ln(1 − w)` cancels): `1 − 2w` is
/// exact for `w ≥ ¼` and never smaller than ½ below. Where `1/w` would overflow (subnormal
/// `w`), `ln w` is the same value to f64 precision. Non-decreasing in `w`.
#[inline]
fn lower_logit(w: f64) -> f64 {
    if w < f64::MIN_POSITIVE {
        return kernels::ln_f64(w);
    }
    -math::ln_1p((1.0 - 2.0 * w) / w)
}

/// The smallest positive value of `F` as f64: what `u = 0` is read as.
#[inline(always)]
fn smallest_uniform<F: Float>() -> f64 {
    if F::MANTISSA_DIGITS <= 24 {
        f64::from_bits(0x36a0_0000_0000_0000)
    } else {
        f64::from_bits(1)
    }
}

// ---------------------------------------------------------------------------------------------

/// The logistic distribution of mean μ and scale s on ℝ (variance π²s²/3).
///
/// - pdf `p(x) = e^(−|z|)/(s(1 + e^(−|z|))²)` with `z = (x − μ)/s` (length measure);
/// - cdf `P(x) = 1/(1 + e^(−z))`, as `e^z/(1 + e^z)` for `z < 0`;
/// - sample `x = μ + s·ln(u/(1 − u))`, with `w = min(u, 1 − u)` (exact) and the sign of
///   `u − ½`, evaluated in f64 as `μ ∓ s·ln_1p((1 − 2w)/w)` (no cancellation at `u = ½`,
///   where `ln u − ln(1 − u)` loses every digit) and for f32 as `μ ∓ s·ln(w/(1 − w))` in f64,
///   whose absolute error of a few 2⁻⁵³ is far below an f32 ulp of the smallest logit an f32
///   `u` reaches; either way the tails mirror each other bit for bit where `1 − u` is exact;
/// - invert `u = P(x)`, clamped below 1.
///
/// `u = 0` is read as the smallest positive `F`, so the lowest sample is `μ − 103.28·s` in f32
/// and `μ − 744.44·s` in f64; the largest, at `F::ONE_MINUS_EPSILON`, is `μ + 16.64·s` in f32
/// and `μ + 36.74·s` in f64.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, Logistic};
/// let logistic = Logistic::<f64>::new(1.0, 0.5)?;
/// assert_eq!(logistic.sample(0.5), 1.0);
/// let x = logistic.sample(0.75); // μ + s·ln 3
/// assert!((x - (1.0 + 0.5 * 3f64.ln())).abs() <= 4e-16);
/// assert!((logistic.cdf(x) - 0.75).abs() <= 2e-16);
/// assert_eq!(logistic.pdf(1.0), 0.5); // 1/(4s)
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Logistic<F: Float> {
    mean: f64,
    scale: f64,
    mean_f: F,
    scale_f: F,
}

impl<F: Float> Logistic<F> {
    /// The logistic of mean `mean` (μ) and scale `scale` (s).
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] with `"mean"` if μ is NaN or infinite; with
    /// `"scale"` if s is NaN, ≤ 0 or infinite, so large that the lowest sample
    /// (`μ − 744.44·s` in f64, `μ − 103.28·s` in f32) overflows `F`, or so small that the peak
    /// density `1/(4s)` overflows `F`.
    pub fn new(mean: F, scale: F) -> Result<Self, InversionError> {
        let mean64 = mean.into_f64();
        if !mean64.is_finite() {
            return Err(InversionError::InvalidParameter {
                name: "mean",
                value: mean64,
                requirement: "must be finite",
            });
        }
        let scale64 = scale.into_f64();
        let invalid = InversionError::InvalidParameter {
            name: "scale",
            value: scale64,
            requirement: "must be finite and > 0",
        };
        if !(scale64.is_finite() && scale64 > 0.0) {
            return Err(invalid);
        }
        let logistic = Self {
            mean: mean64,
            scale: scale64,
            mean_f: mean,
            scale_f: scale,
        };
        let lowest = logistic.sample(F::ZERO);
        let highest = logistic.sample(F::ONE_MINUS_EPSILON);
        if !(lowest.is_finite() && highest.is_finite() && F::from_f64(0.25 / scale64).is_finite()) {
            return Err(invalid);
        }
        Ok(logistic)
    }

    /// μ.
    #[inline]
    pub fn mean(&self) -> F {
        self.mean_f
    }

    /// s.
    #[inline]
    pub fn scale(&self) -> F {
        self.scale_f
    }
}

impl<F: Float> Sampler<F> for Logistic<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let u = u.into_f64();
        let q = u - 0.5;
        // Exact: 1 − u for u ≥ ½; for u < ½, u is the smaller.
        let w = if q < 0.0 { u } else { 1.0 - u };
        let w = if w < smallest_uniform::<F>() {
            smallest_uniform::<F>()
        } else {
            w
        };
        let magnitude = if F::MANTISSA_DIGITS <= 24 {
            // f32: ln(w/(1 − w)) in f64 has an absolute error of a few 2⁻⁵³, which is below
            // 2⁻²⁹ of the smallest logit an f32 u can give (about 2⁻²², at u = ½ + 2⁻²⁴), and
            // one ln is cheaper than the ln_1p of the general form.
            -kernels::ln_f64(w / (1.0 - w))
        } else {
            -lower_logit(w)
        };
        let logit = if q < 0.0 { -magnitude } else { magnitude };
        F::from_f64(self.mean + self.scale * logit)
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let z = (x.into_f64() - self.mean) / self.scale;
        F::from_f64(standard_pdf(z) / self.scale)
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Logistic<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for Logistic<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        F::from_f64(sigmoid((x.into_f64() - self.mean) / self.scale))
    }

    /// `(−∞, ∞)`; samples lie in `[sample(0), sample(F::ONE_MINUS_EPSILON)]`.
    #[inline]
    fn support(&self) -> (F, F) {
        (F::neg_infinity(), F::infinity())
    }
}

// ---------------------------------------------------------------------------------------------

/// The logistic of mean 0 and scale s restricted to `[a, b]` and renormalized: pbrt-v4's
/// `TrimmedLogistic`, which its hair BSDF uses on `[−π, π]`.
///
/// With `σ(t) = 1/(1 + e^(−t))`, `Z = σ(b/s) − σ(a/s)` the mass kept:
/// - pdf `p(x) = e^(−|x|/s)/(s(1 + e^(−|x|/s))²·Z)` on `[a, b]` (length measure), 0 outside;
/// - cdf `P(x) = (σ(x/s) − σ(a/s))/Z`;
/// - sample `x = s·ln(L/U)`, clamped to `[a, b]`, with `L = σ(a/s) + u·Z` the mass below
///   and `U = σ(−b/s) + (1 − u)·Z` the mass above the sample (`L + U = 1`): both are sums of
///   positive terms, so each keeps its relative accuracy and neither tail loses digits to
///   `1 − L` (where `Z` is formed as a difference it is taken where no cancellation occurs,
///   and for intervals narrower than s as a product with `expm1`);
/// - invert `u = P(x)`, clamped below 1.
///
/// The f64 sample carries an absolute error of about `3·2⁻⁵³·s` (the roundings of `L`, `U` and
/// their ratio, each relative, become absolute through the logarithm): within a few ulps where
/// `|x| ≳ s`, but relative to `x` it grows like `s/|x|` near 0, and over the whole interval
/// when `s ≫ b − a` (a nearly flat density). The f32 sample (computed in f64, rounded once)
/// stays within an ulp while `s/(b − a)` is below about 10⁷; pbrt's hair lobes have
/// `s ≤ 4.3` on `[−π, π]`.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, TrimmedLogistic};
/// let pi = core::f64::consts::PI;
/// let azimuth = TrimmedLogistic::<f64>::new(0.3, -pi, pi)?;
/// assert_eq!(azimuth.sample(0.5), 0.0);
/// let x = azimuth.sample(0.99);
/// assert!(x > 0.0 && x <= pi);
/// assert!((azimuth.cdf(x) - 0.99).abs() <= 1e-15);
/// assert!(azimuth.sample(0.0) >= -pi && azimuth.sample(f64::ONE_MINUS_EPSILON) <= pi);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimmedLogistic<F: Float> {
    scale: f64,
    min: f64,
    max: f64,
    /// σ(a/s), the mass below the interval.
    below: f64,
    /// σ(−b/s), the mass above it.
    above: f64,
    /// The mass inside, σ(b/s) − σ(a/s).
    mass: f64,
    scale_f: F,
    min_f: F,
    max_f: F,
}

impl<F: Float> TrimmedLogistic<F> {
    /// The logistic of scale `scale` restricted to `[min, max]`.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"scale"`) if s is NaN, ≤ 0 or infinite, or if
    /// the density at an end of the interval underflows `F` or its peak overflows `F` (for
    /// an interval that far out in a tail, relative to s); [`InversionError::InvalidDomain`]
    /// if `min` or `max` is not finite or `min ≥ max`.
    pub fn new(scale: F, min: F, max: F) -> Result<Self, InversionError> {
        let scale64 = scale.into_f64();
        let invalid_scale = InversionError::InvalidParameter {
            name: "scale",
            value: scale64,
            requirement: "must be finite and > 0",
        };
        if !(scale64.is_finite() && scale64 > 0.0) {
            return Err(invalid_scale);
        }
        let (a, b) = (min.into_f64(), max.into_f64());
        if !(a.is_finite() && b.is_finite() && a < b) {
            return Err(InversionError::InvalidDomain { min: a, max: b });
        }
        let (alpha, beta) = (a / scale64, b / scale64);
        let width = (b - a) / scale64;
        let mass = mass_between(alpha, beta, width);
        let trimmed = Self {
            scale: scale64,
            min: a,
            max: b,
            below: sigmoid(alpha),
            above: sigmoid(-beta),
            mass,
            scale_f: scale,
            min_f: min,
            max_f: max,
        };
        // The density is unimodal, so its smallest values over [a, b] are at the ends and
        // its largest is at 0 or the nearer end.
        let peak_at = clamp(0.0, a, b);
        let ends_positive = trimmed.pdf(min) > F::ZERO && trimmed.pdf(max) > F::ZERO;
        let peak = F::from_f64(standard_pdf(peak_at / scale64) / (scale64 * mass));
        if !(mass > 0.0 && mass.is_finite() && ends_positive && peak.is_finite()) {
            return Err(invalid_scale);
        }
        Ok(trimmed)
    }

    /// s.
    #[inline]
    pub fn scale(&self) -> F {
        self.scale_f
    }

    /// The lower end a.
    #[inline]
    pub fn min(&self) -> F {
        self.min_f
    }

    /// The upper end b.
    #[inline]
    pub fn max(&self) -> F {
        self.max_f
    }
}

impl<F: Float> Sampler<F> for TrimmedLogistic<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let u = u.into_f64();
        let lower = self.below + u * self.mass;
        let upper = self.above + (1.0 - u) * self.mass;
        let x = self.scale * kernels::ln_f64(lower / upper);
        // ln 0 = −∞ (an interval far out in the lower tail) is clamped too.
        F::from_f64(clamp(x, self.min, self.max))
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if !(x >= self.min && x <= self.max) {
            return F::ZERO;
        }
        F::from_f64(standard_pdf(x / self.scale) / (self.scale * self.mass))
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for TrimmedLogistic<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for TrimmedLogistic<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        if x <= self.min {
            return F::ZERO;
        }
        if x >= self.max {
            return F::ONE;
        }
        let s = self.scale;
        let inside = mass_between(self.min / s, x / s, (x - self.min) / s);
        F::from_f64(clamp(inside / self.mass, 0.0, 1.0))
    }

    #[inline]
    fn support(&self) -> (F, F) {
        (self.min_f, self.max_f)
    }
}
