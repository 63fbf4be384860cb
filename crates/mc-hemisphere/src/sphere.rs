//! Warps from the unit square to the sphere and to spherical caps.

use mc_core::{Float, Sampler};

use crate::clamp_uniform;
use crate::error::WarpError;
use crate::hemisphere::{azimuth_uniform, direction_from_one_minus_cos};
use crate::spherical::one_minus_cos_theta;

/// Uniform directions on the whole sphere.
///
/// cos θ = 1 − 2u₀, φ = 2πu₁ and sin θ = 2√(u₀(1 − u₀)), which is precise at both poles (the
/// factors u₀ and 1 − u₀ are exact where they are small); no √(1 − z²) cancellation.
///
/// **Density** 1/(4π) with respect to **solid angle** everywhere. **Inverse**:
/// u₀ = (1 − cos θ)/2 (from x² + y² near the north pole), u₁ = φ/(2π); within 4·ε away from the
/// seam u₁ ≈ 0 and the poles.
///
/// ```
/// use mc_hemisphere::{Sampler, UniformSphere};
/// use mc_core::glam::DVec3;
///
/// assert_eq!(UniformSphere.sample([0.0f64, 0.7]), DVec3::Z);
/// let w = UniformSphere.sample([0.75f64, 0.0]);
/// assert!((w - DVec3::new(0.75f64.sqrt(), 0.0, -0.5)).length() <= 1e-16);
/// let pdf: f64 = UniformSphere.pdf(w);
/// assert_eq!(pdf, 0.25 * core::f64::consts::FRAC_1_PI);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UniformSphere;

impl<F: Float> Sampler<F> for UniformSphere {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        direction_from_one_minus_cos(F::TWO * u[0], u[1])
    }

    #[inline]
    fn pdf(&self, _w: F::Vec3) -> F {
        F::INV_FOUR_PI
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        [
            clamp_uniform(F::HALF * one_minus_cos_theta(w)),
            azimuth_uniform(w),
        ]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), F::INV_FOUR_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for UniformSphere {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}

/// Uniform directions in the spherical cap (cone) θ ≤ θmax around +z.
///
/// The cone is stored as d = 1 − cos θmax ∈ (0, 2], never as cos θmax, so tiny cones keep their
/// precision: a sun of 0.27° half-angle has d ≈ 1.1·10⁻⁵, which 1 − cos(θmax) evaluated in f32
/// gets wrong by 0.15% (the stable 2 sin²(θmax/2) is within 6·10⁻⁸). Sampling: 1 − cos θ = u₀·d, φ = 2πu₁, sin θ = √((1 − cos θ)(1 + cos θ)) from the
/// product, so x and y carry full relative precision even where z rounds to 1. d = 2 is the
/// whole sphere (the map of [`UniformSphere`](crate::UniformSphere)).
///
/// **Density** 1/(2π d) with respect to **solid angle** inside the cap, 0 outside. Membership is
/// decided on 1 − cos θ computed from x² + y² (see [`one_minus_cos_theta`]) with a tolerance of
/// 8ε·d, so every sample is inside. The density is finite for every cone the constructors
/// accept; a cone whose d is 0 in `F` (or so small that 1/(2πd) overflows) is the delta
/// direction +z and is refused with [`WarpError::EmptyCone`].
///
/// **Inverse**: u₀ = (1 − cos θ)/d, u₁ = φ/(2π); within 8·ε away from the seam u₁ ≈ 0 and the
/// pole.
///
/// Toward a sphere light of radius R whose centre is at distance D > R, build the cone with
/// [`UniformCone::from_sin_squared_theta_max`]`(R²/D²)` in a frame whose +z points at the centre.
///
/// ```
/// use mc_hemisphere::{Sampler, UniformCone};
/// use core::f64::consts::PI;
///
/// let sun = UniformCone::<f32>::from_half_angle(0.27f32.to_radians())?;
/// let d = 2.0 * (0.27f64.to_radians() / 2.0).sin().powi(2);
/// assert!((sun.one_minus_cos_theta_max() as f64 - d).abs() <= 1e-6 * d);
/// let (w, pdf) = sun.sample_with_pdf([0.999, 0.3]);
/// assert!(w.z > 0.99998);
/// assert_eq!(pdf, sun.pdf(w));
///
/// let cap = UniformCone::<f64>::new(0.5)?; // θmax = 60°
/// assert!((cap.pdf(cap.sample([0.3, 0.6])) - 1.0 / PI).abs() <= 1e-15);
/// assert!(UniformCone::<f64>::new(1.5).is_err());
/// # Ok::<(), mc_hemisphere::WarpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformCone<F> {
    one_minus_cos_theta_max: F,
    density: F,
}

impl<F: Float> UniformCone<F> {
    fn from_one_minus_cos(d: F) -> Result<Self, WarpError> {
        let density = F::INV_TWO_PI / d;
        if !(d > F::ZERO && density.is_finite()) {
            return Err(WarpError::EmptyCone {
                one_minus_cos_theta_max: d.into_f64(),
            });
        }
        Ok(Self {
            one_minus_cos_theta_max: d,
            density,
        })
    }

    /// The cap θ ≤ θmax for cos θmax ∈ `[−1, 1)`; −1 is the whole sphere. 1 − cos θmax is
    /// computed directly (exact for cos θmax ≥ 1/2); for a small cap prefer
    /// [`UniformCone::from_half_angle`] or [`UniformCone::from_sin_squared_theta_max`], which do
    /// not round the cap through cos θmax.
    ///
    /// # Errors
    /// [`WarpError::CosThetaMaxOutOfRange`] for NaN or a value outside `[−1, 1]`;
    /// [`WarpError::EmptyCone`] for cos θmax = 1.
    pub fn new(cos_theta_max: F) -> Result<Self, WarpError> {
        if !(cos_theta_max >= -F::ONE && cos_theta_max <= F::ONE) {
            return Err(WarpError::CosThetaMaxOutOfRange {
                cos_theta_max: cos_theta_max.into_f64(),
            });
        }
        Self::from_one_minus_cos(F::ONE - cos_theta_max)
    }

    /// The cap of half-angle θmax ∈ (0, π] radians, with 1 − cos θmax = 2 sin²(θmax/2) (no
    /// cancellation for small angles).
    ///
    /// # Errors
    /// [`WarpError::HalfAngleOutOfRange`] for NaN or θmax outside `[0, π]` (`F::PI` is
    /// accepted); [`WarpError::EmptyCone`] when the cap has no solid angle in `F` (θmax = 0, or
    /// so small that 1 − cos θmax underflows).
    pub fn from_half_angle(theta_max: F) -> Result<Self, WarpError> {
        if !(theta_max >= F::ZERO && theta_max <= F::PI) {
            return Err(WarpError::HalfAngleOutOfRange {
                theta_max: theta_max.into_f64(),
            });
        }
        let s = (F::HALF * theta_max).sin();
        Self::from_one_minus_cos(F::TWO * s * s)
    }

    /// The cap with sin²θmax ∈ (0, 1], θmax ≤ π/2: the cone subtended by a sphere of radius R
    /// seen from distance D > R has sin²θmax = R²/D². 1 − cos θmax = sin²θmax/(1 + cos θmax),
    /// precise for tiny and distant lights.
    ///
    /// # Errors
    /// [`WarpError::SinSquaredThetaMaxOutOfRange`] for NaN or a value outside `[0, 1]`;
    /// [`WarpError::EmptyCone`] for 0 (or a value so small that the density overflows).
    pub fn from_sin_squared_theta_max(sin_squared_theta_max: F) -> Result<Self, WarpError> {
        let s2 = sin_squared_theta_max;
        if !(s2 >= F::ZERO && s2 <= F::ONE) {
            return Err(WarpError::SinSquaredThetaMaxOutOfRange {
                sin_squared_theta_max: s2.into_f64(),
            });
        }
        let cos = (F::ONE - s2).sqrt();
        Self::from_one_minus_cos(s2 / (F::ONE + cos))
    }

    /// 1 − cos θmax, in (0, 2].
    #[inline]
    pub fn one_minus_cos_theta_max(&self) -> F {
        self.one_minus_cos_theta_max
    }

    /// cos θmax (rounded; prefer [`UniformCone::one_minus_cos_theta_max`] for small caps).
    #[inline]
    pub fn cos_theta_max(&self) -> F {
        F::ONE - self.one_minus_cos_theta_max
    }

    /// The cap's solid angle 2π(1 − cos θmax), in steradians.
    #[inline]
    pub fn solid_angle(&self) -> F {
        F::TWO_PI * self.one_minus_cos_theta_max
    }

    /// The density inside the cap, 1/(2π(1 − cos θmax)), per steradian.
    #[inline]
    pub fn density(&self) -> F {
        self.density
    }

    /// Whether a unit direction lies in the cap (with the 8ε·d rounding tolerance of `pdf`).
    #[inline]
    pub fn contains(&self, w: F::Vec3) -> bool {
        let d = self.one_minus_cos_theta_max;
        one_minus_cos_theta(w) <= d + F::from_f64(8.0) * F::epsilon() * d
    }
}

impl<F: Float> Sampler<F> for UniformCone<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        direction_from_one_minus_cos(u[0] * self.one_minus_cos_theta_max, u[1])
    }

    #[inline]
    fn pdf(&self, w: F::Vec3) -> F {
        if self.contains(w) {
            self.density
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        [
            clamp_uniform(one_minus_cos_theta(w) / self.one_minus_cos_theta_max),
            azimuth_uniform(w),
        ]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), self.density)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for UniformCone<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
