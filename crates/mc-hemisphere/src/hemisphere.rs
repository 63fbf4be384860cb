//! Warps from the unit square to the hemisphere z ≥ 0.

use mc_core::{Float, Sampler, Vector3, kernels, safe_sqrt};

use crate::clamp_uniform;
use crate::disk::{concentric_invert, concentric_sample};
use crate::error::WarpError;
use crate::spherical::{one_minus_cos_theta, phi_xy};

/// The direction with 1 − cos θ = `w` (in `[0, 2]`) and azimuth 2πu₁, with
/// sin θ = √(w(2 − w)): no √(1 − cos²θ) cancellation; (sin, cos) of 2πu₁ by
/// [`kernels::sin_cos_turns`], whose reduction in turns is exact.
#[inline]
pub(crate) fn direction_from_one_minus_cos<F: Float>(w: F, u1: F) -> F::Vec3 {
    let sin_theta = safe_sqrt(w * (F::TWO - w));
    let (sin_phi, cos_phi) = kernels::sin_cos_turns(u1);
    F::Vec3::new(sin_theta * cos_phi, sin_theta * sin_phi, F::ONE - w)
}

/// u₁ of a direction: φ/(2π), in `[0, 1)`.
#[inline]
pub(crate) fn azimuth_uniform<F: Float>(w: F::Vec3) -> F {
    clamp_uniform(phi_xy(w.x(), w.y()) * F::INV_TWO_PI)
}

/// Uniform directions on the hemisphere z ≥ 0.
///
/// cos θ = 1 − u₀, φ = 2πu₁, sin θ = √(u₀(2 − u₀)); so u = (0, ·) is the pole and z ≥ 2⁻ᵖ > 0
/// for every u in `[0,1)²` (p = 24 or 53).
///
/// **Density** 1/(2π) with respect to **solid angle** for z ≥ 0, 0 below. **Inverse**:
/// u₀ = 1 − cos θ (from x² + y² near the pole), u₁ = φ/(2π); within 4·ε of the input away from
/// the seam u₁ ≈ 0 and the pole u₀ = 0 (where φ is undefined).
///
/// ```
/// use mc_hemisphere::{Sampler, UniformHemisphere};
/// use mc_core::glam::DVec3;
///
/// let w = UniformHemisphere.sample([0.0f64, 0.4]);
/// assert_eq!(w, DVec3::Z);
/// let (w, pdf) = UniformHemisphere.sample_with_pdf([0.5f64, 0.25]);
/// assert!((w.z - 0.5).abs() <= 1e-16 && w.x.abs() <= 1e-16);
/// assert_eq!(pdf, 0.5 * core::f64::consts::FRAC_1_PI);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UniformHemisphere;

impl<F: Float> Sampler<F> for UniformHemisphere {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        direction_from_one_minus_cos(u[0], u[1])
    }

    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        if w.z() >= F::ZERO {
            F::INV_TWO_PI
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        [clamp_uniform(one_minus_cos_theta(w)), azimuth_uniform(w)]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), F::INV_TWO_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for UniformHemisphere {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}

/// Cosine-weighted directions on the hemisphere z ≥ 0, by Malley's method: a point (x, y) of
/// the [`ConcentricDisk`](crate::ConcentricDisk) lifted to z = √(1 − x² − y²).
///
/// z is computed as √((1 − r)(1 + r)) with the exact 1 − r = 2·min(uᵢ, 1 − uᵢ) of the
/// dominant coordinate, so it keeps full relative precision near the horizon.
///
/// **Density** cos θ/π with respect to **solid angle** for z ≥ 0, 0 below.
///
/// **Where z = 0.** Exactly on the edges u₀ = 0 or u₁ = 0 of the square (r = 1 there), and
/// nowhere else: every u with both coordinates > 0 gives z > 0, even u = (2⁻¹⁴⁹, 0.5) (the
/// concentric map picks its branch on the exact min(uᵢ, 1 − uᵢ), not on the rounded 2uᵢ − 1). On those edges the density is 0
/// too, so `sample_with_pdf` returns pdf 0 and callers must skip the sample (f/pdf is 0/0).
/// With a random source that draws 0 with probability 2⁻²⁴ (f32) this does happen.
///
/// **Inverse**: through the concentric inverse with 1 − r = z²/(1 + r); within 8·ε of the input
/// away from the square's edges (the map's seam).
///
/// ```
/// use mc_hemisphere::{CosineHemisphere, Sampler};
/// use mc_core::glam::DVec3;
///
/// assert_eq!(CosineHemisphere.sample([0.5f64, 0.5]), DVec3::Z);
/// let (w, pdf) = CosineHemisphere.sample_with_pdf([0.2f64, 0.9]);
/// assert!(w.z > 0.0);
/// assert!((pdf - w.z / core::f64::consts::PI).abs() <= 1e-16);
/// // The edge u₀ = 0 is the horizon, with density 0.
/// let (w, pdf) = CosineHemisphere.sample_with_pdf([0.0f64, 0.3]);
/// assert_eq!((w.z, pdf), (0.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CosineHemisphere;

impl<F: Float> Sampler<F> for CosineHemisphere {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let p = concentric_sample(u);
        let d = p.one_minus_r;
        let z = safe_sqrt(d * (F::TWO - d));
        F::Vec3::new(p.x, p.y, z)
    }

    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        if w.z() > F::ZERO {
            w.z() * F::INV_PI
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let (x, y) = (w.x(), w.y());
        let r = kernels::sqrt(x * x + y * y);
        let z = if w.z() > F::ZERO { w.z() } else { F::ZERO };
        concentric_invert(x, y, z * z / (F::ONE + r))
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        let w = self.sample(u);
        (w, w.z() * F::INV_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for CosineHemisphere {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}

/// Directions on the hemisphere with density proportional to cosⁿθ (the Phong lobe around +z).
///
/// cos θ = (1 − u₀)^(1/(n+1)), φ = 2πu₁, computed as t = ln(1 − u₀)/(n+1) (with `ln_1p`),
/// cos θ = eᵗ, 1 − cos θ = −expm1(t), sin θ = √((1 − cos θ)(1 + cos θ)). That keeps full
/// relative precision of 1 − cos θ for exponents up to 10⁶ and beyond (where cos θ itself rounds
/// to 1). For n = 0 it is the map of [`UniformHemisphere`] up to rounding. z > 0 for every u in
/// `[0,1)²`, so the density is never 0 at a sample.
///
/// **Density** (n+1)/(2π)·cosⁿθ with respect to **solid angle** for z ≥ 0 (with cos⁰θ = 1 at
/// the horizon), 0 below; evaluated as exp(n·ln_1p(−(1 − cos θ))) near the pole.
/// `sample_with_pdf` returns (n+1)/(2π)·e^(n·t) from the same t. **Inverse**:
/// u₀ = −expm1((n+1)·ln cos θ), u₁ = φ/(2π); within 8·ε away from the seam u₁ ≈ 0 and the
/// pole (the relative error of ln cos θ is scaled by (1 − u₀)·|ln(1 − u₀)| ≤ 1/e).
///
/// ```
/// use mc_hemisphere::{CosinePowerLobe, Sampler};
/// use core::f64::consts::PI;
///
/// let lobe = CosinePowerLobe::<f64>::new(20.0)?;
/// let (w, pdf) = lobe.sample_with_pdf([0.5, 0.25]);
/// // cos θ = 0.5^(1/21).
/// assert!((w.z - 0.5f64.powf(1.0 / 21.0)).abs() <= 1e-15);
/// assert!((pdf - 21.0 / (2.0 * PI) * w.z.powi(20)).abs() <= 1e-13 * pdf);
/// assert!(CosinePowerLobe::<f64>::new(-1.0).is_err());
/// # Ok::<(), mc_hemisphere::WarpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CosinePowerLobe<F> {
    exponent: F,
    normalization: F,
}

impl<F: Float> CosinePowerLobe<F> {
    /// The lobe cosⁿθ for a finite exponent n ≥ 0.
    ///
    /// # Errors
    /// [`WarpError::InvalidExponent`] if n is negative, NaN or infinite.
    pub fn new(exponent: F) -> Result<Self, WarpError> {
        if !(exponent >= F::ZERO && exponent.is_finite()) {
            return Err(WarpError::InvalidExponent {
                exponent: exponent.into_f64(),
            });
        }
        let normalization = (exponent + F::ONE) * F::INV_TWO_PI;
        if !normalization.is_finite() {
            return Err(WarpError::InvalidExponent {
                exponent: exponent.into_f64(),
            });
        }
        Ok(Self {
            exponent,
            normalization,
        })
    }

    /// The exponent n.
    #[inline]
    pub fn exponent(&self) -> F {
        self.exponent
    }

    /// ln cos θ of a unit direction with z > 0, precise near the pole.
    #[inline]
    fn ln_cos_theta(w: F::Vec3) -> F {
        let z = w.z();
        if z > F::HALF {
            kernels::ln_1p(-one_minus_cos_theta(w))
        } else {
            kernels::ln(z)
        }
    }
}

impl<F: Float> Sampler<F> for CosinePowerLobe<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        self.sample_with_pdf(u).0
    }

    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        let z = w.z();
        if z.is_nan() || z < F::ZERO {
            return F::ZERO;
        }
        if self.exponent == F::ZERO {
            return self.normalization;
        }
        if z == F::ZERO {
            return F::ZERO;
        }
        self.normalization * kernels::exp(self.exponent * Self::ln_cos_theta(w))
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let u0 = if w.z() > F::ZERO {
            -kernels::exp_m1((self.exponent + F::ONE) * Self::ln_cos_theta(w))
        } else {
            F::ONE
        };
        [clamp_uniform(u0), azimuth_uniform(w)]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        let t = kernels::ln_1p(-u[0]) / (self.exponent + F::ONE);
        let one_minus_cos = -kernels::exp_m1(t);
        let w = direction_from_one_minus_cos(one_minus_cos, u[1]);
        // cos θ from eᵗ rather than 1 − (1 − cos θ): the same within an ulp, and exact in ratio.
        let w = F::Vec3::new(w.x(), w.y(), kernels::exp(t));
        (w, self.normalization * kernels::exp(self.exponent * t))
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for CosinePowerLobe<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
