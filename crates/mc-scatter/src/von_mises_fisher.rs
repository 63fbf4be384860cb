//! The von Mises–Fisher distribution on the sphere.

use mc_core::{Float, Sampler, kernels};
use mc_hemisphere::one_minus_cos_theta;

use crate::direction::{azimuth_uniform, clamp_uniform, direction_from_one_minus_cos};
use crate::{MAX_KAPPA, ScatterError};

/// The von Mises–Fisher distribution around +z with concentration κ ∈ [0, 10¹⁰].
///
/// **Density** p(ω) = κ/(2π(1 − e^{−2κ}))·e^{κ(cos θ − 1)} per unit **solid angle** on the
/// sphere, evaluated as e^{−κ(1 − cos θ)} with 1 − cos θ from x² + y² near the pole and the
/// constant as (κ/(−expm1(−2κ)))/(2π): no overflow at any κ (the textbook
/// κe^{κ cos θ}/(4π sinh κ) overflows near κ = 710) and a smooth limit 1/(4π) as κ → 0.
/// κ = 0 is the uniform sphere exactly (density 1/(4π), the map of
/// [`UniformSphere`](mc_hemisphere::UniformSphere) bit for bit).
///
/// **Map**: 1 − cos θ = −ln_1p(u₀·expm1(−2κ))/κ, φ = 2πu₁ (u₀ = 0 is the pole), by
/// [`kernels::ln_1p`] and [`kernels::exp_m1`]; this is the stable
/// cos θ = 1 + ln(u + (1 − u)e^{−2κ})/κ with u = 1 − u₀. The density at a sample is free:
/// κ/(2π(1 − e^{−2κ}))·(1 + u₀·expm1(−2κ)). **Inverse** u₀ = expm1(−κ(1 − cos θ))/expm1(−2κ).
///
/// ```
/// use mc_scatter::{Sampler, VonMisesFisher};
/// use mc_core::glam::DVec3;
///
/// let sharp = VonMisesFisher::<f64>::new(1e6)?;
/// assert!((sharp.pdf(DVec3::Z) - 159154.94309189534).abs() <= 1e-10 * 159154.94309189534);
/// let (w, pdf) = sharp.sample_with_pdf([0.5, 0.1]);
/// assert!(w.z > 0.99999 && (pdf - sharp.pdf(w)).abs() <= 1e-9 * pdf);
/// let u = sharp.invert(w);
/// assert!((u[0] - 0.5).abs() <= 1e-9);
/// let uniform = VonMisesFisher::<f64>::new(0.0)?;
/// assert_eq!(uniform.pdf(w), 0.25 * core::f64::consts::FRAC_1_PI);
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VonMisesFisher<F> {
    kappa: F,
    /// expm1(−2κ) ∈ [−1, 0].
    expm1_minus_two_kappa: F,
    /// κ/(2π(1 − e^{−2κ})); 1/(4π) at κ = 0.
    normalization: F,
}

impl<F: Float> VonMisesFisher<F> {
    /// The distribution of concentration `kappa` around +z.
    ///
    /// # Errors
    /// [`ScatterError::ConcentrationOutOfRange`] for NaN or κ outside `[0, 1e10]`.
    pub fn new(kappa: F) -> Result<Self, ScatterError> {
        if !(kappa >= F::ZERO && kappa <= F::from_f64(MAX_KAPPA)) {
            return Err(ScatterError::ConcentrationOutOfRange {
                kappa: kappa.into_f64(),
            });
        }
        let expm1_minus_two_kappa = kernels::exp_m1(-F::TWO * kappa);
        let normalization = if kappa == F::ZERO {
            F::INV_FOUR_PI
        } else {
            // κ/(−expm1(−2κ)) first: exact 1/2 for subnormal κ, where 2π·2κ would round.
            kappa / -expm1_minus_two_kappa * F::INV_TWO_PI
        };
        Ok(Self {
            kappa,
            expm1_minus_two_kappa,
            normalization,
        })
    }

    /// The concentration κ.
    #[inline]
    pub fn kappa(&self) -> F {
        self.kappa
    }

    /// The density at the pole, κ/(2π(1 − e^{−2κ})) per steradian.
    #[inline]
    pub fn normalization(&self) -> F {
        self.normalization
    }

    /// 1 − cos θ of the sample for u₀.
    #[inline]
    fn one_minus_cos(&self, u0: F) -> F {
        if self.kappa == F::ZERO {
            F::TWO * u0
        } else {
            -kernels::ln_1p(u0 * self.expm1_minus_two_kappa) / self.kappa
        }
    }

    /// P(cos Θ ≤ c) = e^{−κ(1 − c)}(1 − e^{−κ(1 + c)})/(1 − e^{−2κ}) (a product, nothing
    /// cancels); (1 + c)/2 at κ = 0; 0 below −1, 1 above 1.
    pub fn cdf_cos_theta(&self, c: F) -> F {
        if c <= -F::ONE {
            return F::ZERO;
        }
        if c >= F::ONE {
            return F::ONE;
        }
        if self.kappa == F::ZERO {
            return F::HALF * (F::ONE + c);
        }
        let k = self.kappa;
        let p = kernels::exp(-k * (F::ONE - c)) * kernels::exp_m1(-k * (F::ONE + c))
            / self.expm1_minus_two_kappa;
        if p > F::ONE { F::ONE } else { p }
    }
}

impl<F: Float> Sampler<F> for VonMisesFisher<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        direction_from_one_minus_cos(self.one_minus_cos(u[0]), u[1])
    }

    /// κ/(2π(1 − e^{−2κ}))·e^{−κ(1 − cos θ)} per steradian.
    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        self.normalization * kernels::exp(-self.kappa * one_minus_cos_theta(w))
    }

    fn invert(&self, w: F::Vec3) -> [F; 2] {
        let d = one_minus_cos_theta(w);
        let u0 = if self.kappa == F::ZERO {
            F::HALF * d
        } else {
            kernels::exp_m1(-self.kappa * d) / self.expm1_minus_two_kappa
        };
        [clamp_uniform(u0), azimuth_uniform::<F>(w)]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        let w = self.sample(u);
        let density = if self.kappa == F::ZERO {
            F::INV_FOUR_PI
        } else {
            self.normalization * (F::ONE + u[0] * self.expm1_minus_two_kappa)
        };
        (w, density)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for VonMisesFisher<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
