//! The Henyey–Greenstein phase function.

use mc_core::{Float, Sampler, Vector3, kernels};
use mc_hemisphere::one_minus_cos_theta;

use crate::ScatterError;
use crate::direction::{
    azimuth_uniform, clamp_uniform, direction_from_one_minus_cos, one_plus_cos_theta,
};

/// The Henyey–Greenstein phase function with asymmetry g ∈ (−1, 1), around +z.
///
/// **Convention**: +z is the direction the light travels before scattering and θ the angle
/// from it to the scattered direction, so g > 0 is forward scattering (mass near +z), g < 0
/// backward (near −z), g = 0 the uniform sphere. (pbrt's `HGPhaseFunction` takes ωo pointing
/// back along the ray, so its argument is −cos θ.)
///
/// **Density** p(ω) = (1 − g²)/(4π (1 + g² − 2g cos θ)^{3/2}) per unit **solid angle** on the
/// sphere, evaluated with a = |g| and q = (1 − a)² + 2a·(1 ∓ cos θ) (1 − cos θ for g ≥ 0,
/// 1 + cos θ for g < 0, each from x² + y² near its pole): a sum of non-negative terms, so
/// nothing cancels and the density is exact and finite for every g in (−1, 1), including
/// |g| = 1 − 10⁻⁶ and the largest f32 below 1 (pbrt-v4 clamps g to ±0.99, its issue #333).
///
/// **Map**: with v = u₀ and d = 1 ∓ cos θ (measured from the lobe's own pole),
/// d = 2v(1 − a)²(1 + a(1 − v))/((1 − a) + 2a(1 − v))², φ = 2πu₁: again only sums of
/// non-negative terms (g = 0 gives d = 2v, the map of
/// [`UniformSphere`](mc_hemisphere::UniformSphere)). **Inverse** v = (1 + a)d/(√q(√q + 1 − a)).
/// [`HenyeyGreenstein::cdf_cos_theta`] is the cdf of cos θ in the same cancellation-free form.
///
/// ```
/// use mc_scatter::{HenyeyGreenstein, Sampler};
/// use mc_core::glam::DVec3;
///
/// let forward = HenyeyGreenstein::<f64>::new(0.999999)?;
/// let peak = forward.pdf(DVec3::Z);
/// assert!((peak - 159154863514.42379).abs() <= 1e-9 * peak);
/// let (w, pdf) = forward.sample_with_pdf([0.5, 0.25]);
/// assert!(w.z > 0.999 && (pdf - forward.pdf(w)).abs() <= 1e-9 * pdf);
/// let u = forward.invert(w);
/// assert!((u[0] - 0.5).abs() <= 1e-9 && (u[1] - 0.25).abs() <= 1e-12);
/// assert!(HenyeyGreenstein::<f64>::new(1.0).is_err());
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HenyeyGreenstein<F> {
    g: F,
    /// |g|.
    a: F,
    /// 1 − a (exact for a ≥ 1/2).
    one_minus_a: F,
    /// (1 − a)(1 + a)/(4π): the density's numerator.
    numerator: F,
    /// 1/(4π (1 − a²)²): the density from the map's denominator.
    map_scale: F,
}

impl<F: Float> HenyeyGreenstein<F> {
    /// The phase function of asymmetry `g` (the mean cosine).
    ///
    /// # Errors
    /// [`ScatterError::AsymmetryOutOfRange`] for NaN or |g| ≥ 1.
    pub fn new(g: F) -> Result<Self, ScatterError> {
        if !(g > -F::ONE && g < F::ONE) {
            return Err(ScatterError::AsymmetryOutOfRange { g: g.into_f64() });
        }
        let a = g.abs();
        let one_minus_a = F::ONE - a;
        let one_minus_a_squared = one_minus_a * (F::ONE + a);
        Ok(Self {
            g,
            a,
            one_minus_a,
            numerator: one_minus_a_squared * F::INV_FOUR_PI,
            map_scale: F::INV_FOUR_PI / (one_minus_a_squared * one_minus_a_squared),
        })
    }

    /// The asymmetry g.
    #[inline]
    pub fn g(&self) -> F {
        self.g
    }

    /// 1 ∓ cos θ measured from the lobe's pole (+z for g ≥ 0, −z for g < 0).
    #[inline]
    fn distance_from_pole(&self, w: F::Vec3) -> F {
        if self.g < F::ZERO {
            one_plus_cos_theta::<F>(w)
        } else {
            one_minus_cos_theta(w)
        }
    }

    /// q = (1 − a)² + 2a·d = 1 + g² − 2g cos θ for d the distance from the pole.
    #[inline]
    fn q(&self, d: F) -> F {
        self.one_minus_a * self.one_minus_a + F::TWO * self.a * d
    }

    /// The density as a function of cos θ alone (per steradian):
    /// (1 − g²)/(4π (1 + g² − 2g cos θ)^{3/2}); 0 outside `[−1, 1]`.
    pub fn pdf_cos_theta(&self, cos_theta: F) -> F {
        if !(cos_theta >= -F::ONE && cos_theta <= F::ONE) {
            return F::ZERO;
        }
        let d = if self.g < F::ZERO {
            F::ONE + cos_theta
        } else {
            F::ONE - cos_theta
        };
        let q = self.q(d);
        self.numerator / (q * kernels::sqrt(q))
    }

    /// P(cos Θ ≤ c) for the sampled direction's cos Θ, in the cancellation-free form
    /// (1 − a)(1 + c)/(√q(√q + 1 + a)) for g ≥ 0 (q = (1 − a)² + 2a(1 − c)) and
    /// (1 + a)(1 + c)/(√q(√q + 1 − a)) for g < 0 (q = (1 − a)² + 2a(1 + c)); 0 below −1, 1 above 1.
    pub fn cdf_cos_theta(&self, c: F) -> F {
        if c <= -F::ONE {
            return F::ZERO;
        }
        if c >= F::ONE {
            return F::ONE;
        }
        let a = self.a;
        let p = if self.g < F::ZERO {
            let root = kernels::sqrt(self.q(F::ONE + c));
            (F::ONE + a) * (F::ONE + c) / (root * (root + self.one_minus_a))
        } else {
            let root = kernels::sqrt(self.q(F::ONE - c));
            self.one_minus_a * (F::ONE + c) / (root * (root + F::ONE + a))
        };
        if p > F::ONE { F::ONE } else { p }
    }

    /// d (from the pole) and the map's denominator (1 − a) + 2a(1 − v).
    #[inline]
    fn map(&self, v: F) -> (F, F) {
        let a = self.a;
        let rest = F::ONE - v;
        let denominator = self.one_minus_a + F::TWO * a * rest;
        let d = F::TWO * v * self.one_minus_a * self.one_minus_a * (F::ONE + a * rest)
            / (denominator * denominator);
        (d, denominator)
    }

    #[inline]
    fn direction(&self, d: F, t: F) -> F::Vec3 {
        let w = direction_from_one_minus_cos(d, t);
        if self.g < F::ZERO {
            F::Vec3::new(w.x(), w.y(), -w.z())
        } else {
            w
        }
    }
}

impl<F: Float> Sampler<F> for HenyeyGreenstein<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let (d, _) = self.map(u[0]);
        self.direction(d, u[1])
    }

    /// (1 − g²)/(4π (1 + g² − 2g cos θ)^{3/2}) per steradian.
    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        let q = self.q(self.distance_from_pole(w));
        self.numerator / (q * kernels::sqrt(q))
    }

    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let d = self.distance_from_pole(w);
        let root = kernels::sqrt(self.q(d));
        let v = (F::ONE + self.a) * d / (root * (root + self.one_minus_a));
        [clamp_uniform(v), azimuth_uniform::<F>(w)]
    }

    /// The density from the map's own denominator: den³/(4π(1 − g²)²).
    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        let (d, denominator) = self.map(u[0]);
        (
            self.direction(d, u[1]),
            self.map_scale * denominator * denominator * denominator,
        )
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for HenyeyGreenstein<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
