//! Bilinear densities: on the unit square from four corner values ([`Bilinear`]), tabulated
//! on a grid of nodes over a rectangle ([`PiecewiseBilinear2D`], in `table.rs`), and a family
//! of such tables interpolated over conditional parameters ([`ConditionalBilinear2D`], in
//! `conditional.rs`).
//!
//! All are sampled the same way: the marginal density of the second coordinate is linear
//! (between node rows), so it is inverted exactly by `math::invert_linear`; given
//! that coordinate, the conditional density of the first is linear again (between node
//! columns), inverted the same way. The inverse map runs the two CDFs forwards.

use mc_core::{Float, Sampler, Vector2};

use crate::InversionError;
use crate::math::{below_one, bisect, clamp, invert_linear, linear_cdf};

#[cfg(feature = "alloc")]
mod conditional;
#[cfg(feature = "alloc")]
mod table;

#[cfg(feature = "alloc")]
pub use conditional::{BilinearSlice, ConditionalBilinear2D};
#[cfg(feature = "alloc")]
pub use table::PiecewiseBilinear2D;

/// `(1 − t)·a + t·b`.
#[inline(always)]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    (1.0 - t) * a + t * b
}

/// The weights `(1 − t, t)` of a conditional density interpolated at `t ∈ [0, 1]`, scaled by
/// 2⁶⁰⁰ (exactly) when `t < 2⁻⁵⁰⁰`: only the ratios of the interpolated values matter, and an
/// f64 `t` that small would otherwise make `t·v` subnormal and lose its digits (a sample
/// moved off a zero edge to `t = 5·10⁻³²⁴` must still see the exact shape of the next row).
#[inline]
fn conditional_weights(t: f64) -> (f64, f64) {
    // 2⁻⁵⁰⁰ and 2⁶⁰⁰, exact powers of two.
    if t > 0.0 && t < f64::from_bits(0x20b0_0000_0000_0000) {
        let scale = f64::from_bits(0x6570_0000_0000_0000);
        ((1.0 - t) * scale, t * scale)
    } else {
        (1.0 - t, t)
    }
}

/// The root of a linear segment's CDF, or the segment's middle when the segment has no mass
/// (reached only by out-of-contract input; never NaN).
#[inline]
fn invert_segment(r: f64, a: f64, b: f64) -> f64 {
    if a + b > 0.0 {
        invert_linear(r, a, b)
    } else {
        0.5
    }
}

/// A computed uniform, rounded to `F` and kept in `[0, 1)`; NaN propagates.
#[inline]
fn to_uniform<F: Float>(u: f64) -> F {
    F::from_f64(below_one(clamp(u, 0.0, 1.0))).clamp_below_one()
}

// ---------------------------------------------------------------------------------------------

/// The bilinear density on the unit square `[0, 1]²` through four non-negative corner values
/// `[v₀₀, v₁₀, v₀₁, v₁₁]` (`v_{ab}` at `(x, y) = (a, b)`).
///
/// - pdf `p(x, y) = 4·f(x, y)/(v₀₀ + v₁₀ + v₀₁ + v₁₁)` with
///   `f = (1 − x)(1 − y)v₀₀ + x(1 − y)v₁₀ + (1 − x)y·v₀₁ + xy·v₁₁` (area measure), 0 outside
///   the square;
/// - sample `[u₀, u₁]`: `y` from the linear marginal `∝ (1 − y)(v₀₀ + v₁₀) + y(v₀₁ + v₁₁)` with
///   `u₁`, then `x` from the linear conditional `∝ (1 − x)·a(y) + x·b(y)`,
///   `a(y) = (1 − y)v₀₀ + y·v₀₁`, `b(y) = (1 − y)v₁₀ + y·v₁₁`, with `u₀`, both by the exact
///   cancellation-free root of [`crate::PiecewiseLinear1D`]. Computed in f64 and rounded to
///   `F`; a sample that rounds onto a zero edge or corner of the density is moved off it, so
///   `pdf(sample(u)) > 0` always;
/// - invert `(x, y) → [P(x | y), P(y)]`, the two linear CDFs, exact up to rounding.
///
/// Equal corners give the uniform density exactly: `sample(u) = u` and `pdf = 1`, bit for bit.
/// Unlike pbrt-v4 (whose all-zero corners give pdf 1 and NaN samples), all-zero corners are a
/// typed error.
///
/// ```
/// use mc_core::{Float, Sampler, Vector2};
/// use mc_inversion::Bilinear;
/// // Zero along x = 0, growing to the right: p(x, y) = 2x.
/// let ramp = Bilinear::<f64>::new([0.0, 1.0, 0.0, 1.0])?;
/// let p = ramp.sample([0.25, 0.5]);
/// assert_eq!((p.x(), p.y()), (0.5, 0.5));
/// assert_eq!(ramp.pdf(p), 1.0);
/// assert_eq!(ramp.invert(p), [0.25, 0.5]);
/// assert!(ramp.pdf(ramp.sample([0.0, 0.0])) > 0.0);
/// // Equal corners: the uniform square, exactly.
/// let flat = Bilinear::<f32>::new([2.0; 4])?;
/// let q = flat.sample([0.3, 0.7]);
/// assert_eq!((q.x(), q.y(), flat.pdf(q)), (0.3, 0.7, 1.0));
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bilinear<F: Float> {
    corners: [F; 4],
    /// The normalized density at the corners, `4vᵢ/Σv`, in f64 (their mean is 1).
    density: [f64; 4],
}

impl<F: Float> Bilinear<F> {
    /// The density through `corners = [v₀₀, v₁₀, v₀₁, v₁₁]`, the values at `(0, 0)`, `(1, 0)`,
    /// `(0, 1)` and `(1, 1)`.
    ///
    /// # Errors
    /// [`InversionError::InvalidEntry`] (a negative, NaN or infinite corner, with its index in
    /// `0..4`) and [`InversionError::AllZero`] (every corner zero).
    pub fn new(corners: [F; 4]) -> Result<Self, InversionError> {
        let mut largest = 0.0f64;
        for (index, corner) in corners.iter().enumerate() {
            let value = corner.into_f64();
            if !(value.is_finite() && value >= 0.0) {
                return Err(InversionError::InvalidEntry { index, value });
            }
            largest = largest.max(value);
        }
        if largest == 0.0 {
            return Err(InversionError::AllZero { entries: 4 });
        }
        // Scaled by the largest corner first, so the sum (at most 4) cannot overflow.
        let scaled = corners.map(|c| c.into_f64() / largest + 0.0);
        let sum = (scaled[0] + scaled[1]) + (scaled[2] + scaled[3]);
        Ok(Self {
            corners,
            density: scaled.map(|v| 4.0 * v / sum),
        })
    }

    /// The corner values as given, `[v₀₀, v₁₀, v₀₁, v₁₁]`.
    #[inline]
    pub fn corners(&self) -> [F; 4] {
        self.corners
    }

    /// The end values of the (unnormalized) linear marginal of `y`.
    #[inline]
    fn marginal_ends(&self) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        (d00 + d10, d01 + d11)
    }

    /// The end values (`x = 0` and `x = 1`) of the density along the line at `y`.
    #[inline]
    fn row(&self, y: f64) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        (lerp(y, d00, d01), lerp(y, d10, d11))
    }

    /// [`Bilinear::row`] up to a constant factor, without underflow: the conditional's shape.
    #[inline]
    fn conditional(&self, y: f64) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        let (w0, w1) = conditional_weights(y);
        (w0 * d00 + w1 * d01, w0 * d10 + w1 * d11)
    }

    #[inline]
    fn density64(&self, x: f64, y: f64) -> f64 {
        let (a, b) = self.row(y);
        lerp(x, a, b)
    }

    #[inline]
    fn pdf_at(&self, x: F, y: F) -> F {
        F::from_f64(self.density64(x.into_f64(), y.into_f64()))
    }
}

impl<F: Float> Sampler<F> for Bilinear<F> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        let (a, b) = self.marginal_ends();
        let y = F::from_f64(invert_linear(u[1].into_f64(), a, b));
        // The density along y = const is positive somewhere iff it is at x = ½ (its mean):
        // move y off a zero edge of the density if rounding put it there.
        let y = if self.pdf_at(F::HALF, y) > F::ZERO {
            y
        } else {
            bisect(F::HALF, y, |y| self.pdf_at(F::HALF, y) > F::ZERO)
        };
        let (a, b) = self.conditional(y.into_f64());
        let x = F::from_f64(invert_segment(u[0].into_f64(), a, b));
        let x = if self.pdf_at(x, y) > F::ZERO {
            x
        } else {
            bisect(F::HALF, x, |x| self.pdf_at(x, y) > F::ZERO)
        };
        F::Vec2::new(x, y)
    }

    /// The density with respect to area on `[0, 1]²`; 0 outside (and for NaN).
    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        let (x, y) = (p.x().into_f64(), p.y().into_f64());
        if (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y) {
            F::from_f64(self.density64(x, y))
        } else {
            F::ZERO
        }
    }

    /// `[P(x | y), P(y)]`, with the point clamped into the square first. Where the density is
    /// zero along the whole line `y = const` (a zero edge), `P(x | y)` is taken as `x`.
    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        let x = clamp(p.x().into_f64(), 0.0, 1.0);
        let y = clamp(p.y().into_f64(), 0.0, 1.0);
        let (a, b) = self.marginal_ends();
        let u1 = linear_cdf(y, a, b);
        let (a, b) = self.conditional(y);
        let u0 = if a + b > 0.0 { linear_cdf(x, a, b) } else { x };
        [to_uniform(u0), to_uniform(u1)]
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Bilinear<F> {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}
