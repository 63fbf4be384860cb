//! Direct lighting at a surface point: E(p) = ∫_H L(p, ω) cos θ dω, in the shading frame
//! (normal = +z).

use mc_core::{Float, Sampler, UniformSource, Vector3};
use mc_hemisphere::{CosineHemisphere, Frame, UniformCone, UniformHemisphere};

use crate::{Accumulator, EstimateError, Estimator};

/// g/f for f = n_f p_f > 0 and g = n_g p_g, even where a product overflows: then the ratio
/// is taken factor by factor, (n_g/n_f)·(p_g/p_f), and two infinite densities count as equal.
#[inline]
fn density_ratio<F: Float>(count_f: F, pdf_f: F, count_g: F, pdf_g: F) -> F {
    let f = count_f * pdf_f;
    let g = count_g * pdf_g;
    if f.is_finite() && g.is_finite() {
        return g / f;
    }
    let ratio = (count_g / count_f) * (pdf_g / pdf_f);
    if ratio.is_nan() { F::ONE } else { ratio }
}

/// The balance heuristic w = n_f p_f / (n_f p_f + n_g p_g) (Veach 1997).
///
/// Defined as 0 when p_f is 0 (this strategy could not have drawn the sample), and never NaN
/// for non-negative inputs, infinite or overflowing products included.
///
/// ```
/// use mc_estimate::balance_heuristic;
/// assert_eq!(balance_heuristic(1.0f32, 3.0, 1.0, 1.0), 0.75);
/// assert_eq!(balance_heuristic(1.0f64, 0.0, 1.0, 0.0), 0.0);
/// assert_eq!(balance_heuristic(2.0f32, f32::MAX, 2.0, f32::MAX), 0.5);
/// ```
#[inline]
pub fn balance_heuristic<F: Float>(count_f: F, pdf_f: F, count_g: F, pdf_g: F) -> F {
    if !(count_f * pdf_f > F::ZERO) {
        return F::ZERO;
    }
    // f/(f + g) as 1/(1 + g/f): no overflow when f + g would overflow.
    F::ONE / (F::ONE + density_ratio(count_f, pdf_f, count_g, pdf_g))
}

/// The power heuristic with β = 2: w = f² / (f² + g²), f = n_f p_f, g = n_g p_g.
///
/// Written in ratios, so that f² overflowing is harmless: w = 1/(1 + (g/f)²) when f ≥ g and
/// (f/g)²/(1 + (f/g)²) otherwise. 0 when p_f is 0; 1 when f is infinite and g finite; ½ when
/// both overflow equally.
///
/// ```
/// use mc_estimate::power_heuristic;
/// assert!((power_heuristic(1.0f64, 3.0, 1.0, 1.0) - 0.9).abs() <= 1e-15);
/// assert_eq!(power_heuristic(1.0f32, 1e30, 1.0, 1.0), 1.0); // f² overflows f32
/// assert_eq!(power_heuristic(1.0f32, 0.0, 1.0, 0.0), 0.0);
/// assert_eq!(power_heuristic(f64::MAX, 2.0, f64::MAX, 2.0), 0.5);
/// ```
#[inline]
pub fn power_heuristic<F: Float>(count_f: F, pdf_f: F, count_g: F, pdf_g: F) -> F {
    if !(count_f * pdf_f > F::ZERO) {
        return F::ZERO;
    }
    let ratio = density_ratio(count_f, pdf_f, count_g, pdf_g);
    if ratio <= F::ONE {
        F::ONE / (F::ONE + ratio * ratio)
    } else {
        let inverse = F::ONE / ratio;
        let squared = inverse * inverse;
        squared / (F::ONE + squared)
    }
}

/// Which multiple-importance-sampling weight to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MisHeuristic {
    /// [`balance_heuristic`].
    Balance,
    /// [`power_heuristic`] (β = 2).
    Power,
}

impl MisHeuristic {
    #[inline]
    fn weight<F: Float>(self, pdf_f: F, pdf_g: F) -> F {
        match self {
            Self::Balance => balance_heuristic(F::ONE, pdf_f, F::ONE, pdf_g),
            Self::Power => power_heuristic(F::ONE, pdf_f, F::ONE, pdf_g),
        }
    }
}

/// A spherical light seen from the shading point: the unit direction to its centre (shading
/// frame) and sin² of its angular radius, (r/d)² for a sphere of radius r at distance d.
#[derive(Clone, Copy, Debug)]
pub struct SphereLight<F: Float> {
    frame: Frame<F>,
    cone: UniformCone<F>,
}

impl<F: Float> SphereLight<F> {
    /// Errors unless `direction` is unit length (to 10⁻³) and 0 < sin² α ≤ 1.
    pub fn new(direction: F::Vec3, sin_squared_angular_radius: F) -> Result<Self, EstimateError> {
        let length = direction.length();
        let unit = (length - F::ONE).abs() <= F::from_f64(1e-3);
        let radius_valid =
            sin_squared_angular_radius > F::ZERO && sin_squared_angular_radius <= F::ONE;
        if !(unit && radius_valid) {
            return Err(EstimateError::InvalidLight);
        }
        let cone = UniformCone::from_sin_squared_theta_max(sin_squared_angular_radius)
            .map_err(|_| EstimateError::InvalidLight)?;
        Ok(Self {
            frame: Frame::from_normal(direction),
            cone,
        })
    }

    /// The solid angle the light subtends, 2π(1 − cos α).
    pub fn solid_angle(&self) -> F {
        self.cone.solid_angle()
    }

    /// A direction uniformly inside the light's cone and its solid-angle density.
    #[inline]
    fn sample(&self, u: [F; 2]) -> (F::Vec3, F) {
        let (local, pdf) = self.cone.sample_with_pdf(u);
        (self.frame.to_world(local), pdf)
    }

    /// The cone-sampling density of `direction`: 1/solid angle inside the cone, 0 outside.
    #[inline]
    pub fn pdf(&self, direction: F::Vec3) -> F {
        self.cone.pdf(self.frame.to_local(direction))
    }
}

/// How [`DirectLighting`] draws its directions.
#[derive(Clone, Copy, Debug)]
pub enum LightingStrategy<F: Float> {
    /// ω uniform on the hemisphere, p = 1/(2π): the seed notes' 2π/N Σ L cos θ.
    UniformHemisphere,
    /// ω ∝ cos θ, p = cos θ/π: each term is π·L(ω), so a constant environment has
    /// zero variance.
    CosineHemisphere,
    /// ω uniform in the light's cone, p = 1/Ω. Estimates the light's contribution
    /// ∫_cone L cos θ dω only: radiance from outside the cone is not seen.
    LightCone(SphereLight<F>),
    /// One light-cone and one cosine sample per term, combined by `heuristic`. Unbiased for
    /// any L: environment light outside the cone is reached by the cosine samples.
    MultipleImportance(SphereLight<F>, MisHeuristic),
}

/// The direct-lighting estimator of E = ∫_H L(ω) cos θ dω, with `radiance` the incident
/// radiance L(ω) for a unit ω in the shading frame.
///
/// Directions at or below the horizon (cos θ ≤ 0), and cone directions under it, are never
/// passed to `radiance`: their terms are 0 at no cost.
///
/// ```
/// use mc_estimate::{DirectLighting, Estimator, LightingStrategy, MisHeuristic, SphereLight};
/// use mc_rng::Pcg32;
/// use glam::DVec3;
/// // A sphere light of radiance 1 and angular radius 30° on the normal: E = π sin²30° = π/4.
/// let light = SphereLight::new(DVec3::Z, 0.25).unwrap();
/// let radiance = |w: DVec3| if w.z >= 30f64.to_radians().cos() { 1.0 } else { 0.0 };
/// let mut estimator = DirectLighting::new(
///     LightingStrategy::MultipleImportance(light, MisHeuristic::Power), radiance);
/// let estimate = estimator.estimate(&mut Pcg32::new(7, 8), 20_000);
/// assert!((estimate.value - core::f64::consts::FRAC_PI_4).abs() <= 5.0 * estimate.standard_error());
/// ```
pub struct DirectLighting<F: Float, L> {
    strategy: LightingStrategy<F>,
    radiance: L,
}

impl<F: Float, L: FnMut(F::Vec3) -> F> DirectLighting<F, L> {
    /// The estimator with the given strategy and radiance function.
    pub fn new(strategy: LightingStrategy<F>, radiance: L) -> Self {
        Self { strategy, radiance }
    }

    /// One term of the estimator, in f64.
    #[inline]
    fn term<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S) -> f64 {
        match self.strategy {
            LightingStrategy::UniformHemisphere => {
                let (direction, pdf) = UniformHemisphere.sample_with_pdf(source.next_2d());
                let cos_theta = direction.z();
                if cos_theta <= F::ZERO {
                    return 0.0;
                }
                (self.radiance)(direction).into_f64() * cos_theta.into_f64() / pdf.into_f64()
            }
            LightingStrategy::CosineHemisphere => {
                let (direction, pdf) = CosineHemisphere.sample_with_pdf(source.next_2d());
                if pdf <= F::ZERO || direction.z() <= F::ZERO {
                    return 0.0;
                }
                // L cos θ / (cos θ/π) = π L exactly.
                core::f64::consts::PI * (self.radiance)(direction).into_f64()
            }
            LightingStrategy::LightCone(light) => {
                let (direction, pdf) = light.sample(source.next_2d());
                let cos_theta = direction.z();
                if cos_theta <= F::ZERO || pdf <= F::ZERO {
                    return 0.0;
                }
                (self.radiance)(direction).into_f64() * cos_theta.into_f64() / pdf.into_f64()
            }
            LightingStrategy::MultipleImportance(light, heuristic) => {
                let light_u = source.next_2d();
                let cosine_u = source.next_2d();
                let mut total = 0.0;
                let (direction, light_pdf) = light.sample(light_u);
                let cos_theta = direction.z();
                if cos_theta > F::ZERO && light_pdf > F::ZERO {
                    let cosine_pdf = cos_theta * F::INV_PI;
                    let weight = heuristic.weight(light_pdf, cosine_pdf);
                    if weight > F::ZERO {
                        total += weight.into_f64()
                            * (self.radiance)(direction).into_f64()
                            * cos_theta.into_f64()
                            / light_pdf.into_f64();
                    }
                }
                let (direction, cosine_pdf) = CosineHemisphere.sample_with_pdf(cosine_u);
                if cosine_pdf > F::ZERO && direction.z() > F::ZERO {
                    let weight = heuristic.weight(cosine_pdf, light.pdf(direction));
                    if weight > F::ZERO {
                        total += weight.into_f64()
                            * core::f64::consts::PI
                            * (self.radiance)(direction).into_f64();
                    }
                }
                total
            }
        }
    }
}

impl<F: Float, L: FnMut(F::Vec3) -> F> Estimator<F> for DirectLighting<F, L> {
    fn accumulate<S: UniformSource<F> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        for index in first_index..first_index + count {
            source.start_sample(index);
            let term = self.term(source);
            into.push(term);
        }
    }
}
