//! Direct lighting at a surface point: E(p) = ∫_H L(p, ω) cos θ dω, in the shading frame
//! (normal = +z).
//!
//! (Over 600 lines: direct lighting and the MIS weights only it uses, each strategy's sample and
//! density side by side.)

use core::marker::PhantomData;

use mc_core::{Float, UniformSource, Vector3};
use mc_hemisphere::{CosineHemisphere, UniformHemisphere};

use crate::lights::{Light, SphereLight};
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

    /// The weight of a strategy with effective count `count` and density `pdf` at x, against
    /// the others' (count, density) pairs (itself excluded): 1/(1 + Σⱼ rⱼ^β), rⱼ = nⱼpⱼ/(nᵢpᵢ).
    #[inline]
    fn weight_n<F: Float>(self, count: F, pdf: F, others: impl Iterator<Item = (F, F)>) -> F {
        if !(count * pdf > F::ZERO) {
            return F::ZERO;
        }
        let mut sum = F::ONE;
        for (count_j, pdf_j) in others {
            if !(count_j * pdf_j > F::ZERO) {
                continue;
            }
            let ratio = density_ratio(count, pdf, count_j, pdf_j);
            sum += match self {
                Self::Balance => ratio,
                Self::Power => ratio * ratio,
            };
        }
        // sum ≥ 1 for non-negative inputs; an infinite sum gives 0, a NaN one (a NaN density)
        // gives 0 too.
        if sum >= F::ONE { F::ONE / sum } else { F::ZERO }
    }
}

/// The balance heuristic over any number of strategies (Veach 1997, §9.2):
/// wᵢ = nᵢpᵢ / Σⱼ nⱼpⱼ, with `strategies[j] = (nⱼ, pⱼ(x))` (sample counts, or selection
/// probabilities for one-sample MIS).
///
/// 0 when nᵢpᵢ = 0 or `index` is out of range; never NaN for non-negative inputs (products that
/// overflow are taken as ratios, as in [`balance_heuristic`]); strategies with nⱼpⱼ = 0 do not
/// count. The weights of the strategies with nᵢpᵢ > 0 sum to 1 (to rounding).
///
/// ```
/// use mc_estimate::balance_heuristic_n;
/// let strategies = [(1.0f64, 2.0), (2.0, 0.5), (1.0, 0.0)];
/// assert_eq!(balance_heuristic_n(0, &strategies), 2.0 / 3.0);
/// assert_eq!(balance_heuristic_n(2, &strategies), 0.0);
/// assert_eq!(balance_heuristic_n(7, &strategies), 0.0);
/// ```
pub fn balance_heuristic_n<F: Float>(index: usize, strategies: &[(F, F)]) -> F {
    weight_n_of(MisHeuristic::Balance, index, strategies)
}

/// The power heuristic (β = 2) over any number of strategies: wᵢ = (nᵢpᵢ)² / Σⱼ (nⱼpⱼ)², with
/// `strategies[j] = (nⱼ, pⱼ(x))`.
///
/// Computed as 1/Σⱼ (nⱼpⱼ/nᵢpᵢ)², so squares that overflow are harmless (a ratio whose
/// square overflows gives 0). 0 when nᵢpᵢ = 0 or `index` is out of range; never NaN for
/// non-negative inputs.
///
/// ```
/// use mc_estimate::power_heuristic_n;
/// let strategies = [(1.0f64, 3.0), (1.0, 1.0), (1.0, 0.0)];
/// assert!((power_heuristic_n(0, &strategies) - 0.9).abs() <= 1e-15);
/// assert_eq!(power_heuristic_n(0, &[(1.0f32, 1.0), (1.0, 1e30)]), 0.0); // (10³⁰)² overflows f32
/// assert_eq!(power_heuristic_n(0, &[(1.0f32, f32::INFINITY), (1.0, 1.0)]), 1.0);
/// ```
pub fn power_heuristic_n<F: Float>(index: usize, strategies: &[(F, F)]) -> F {
    weight_n_of(MisHeuristic::Power, index, strategies)
}

fn weight_n_of<F: Float>(heuristic: MisHeuristic, index: usize, strategies: &[(F, F)]) -> F {
    let Some(&(count, pdf)) = strategies.get(index) else {
        return F::ZERO;
    };
    let others = strategies
        .iter()
        .enumerate()
        .filter(|&(j, _)| j != index)
        .map(|(_, &pair)| pair);
    heuristic.weight_n(count, pdf, others)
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
/// Built by [`DirectLighting::new`] from a [`LightingStrategy`] (hemisphere sampling, or a
/// [`SphereLight`]'s cone), or from any [`Light`] by [`DirectLighting::light_sampling`] and
/// [`DirectLighting::light_and_cosine`]. The light only guides the sampling: the integrand is
/// always `radiance` (which may be the light's own, `|w| light.radiance(w)`, or a whole scene's
/// with shadows). For more strategies, see [`MultiSampleMis`] and [`OneSampleMis`].
///
/// Directions at or below the horizon (cos θ ≤ 0), and light samples under it, are never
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
pub struct DirectLighting<F: Float, L, Li = SphereLight<F>> {
    plan: Plan<Li>,
    radiance: L,
    precision: PhantomData<fn() -> F>,
}

/// What [`DirectLighting`] draws per term.
#[derive(Clone, Copy)]
enum Plan<Li> {
    Uniform,
    Cosine,
    Light(Li),
    LightAndCosine(Li, MisHeuristic),
}

impl<F: Float, L: FnMut(F::Vec3) -> F> DirectLighting<F, L, SphereLight<F>> {
    /// The estimator with the given strategy and radiance function.
    pub fn new(strategy: LightingStrategy<F>, radiance: L) -> Self {
        let plan = match strategy {
            LightingStrategy::UniformHemisphere => Plan::Uniform,
            LightingStrategy::CosineHemisphere => Plan::Cosine,
            LightingStrategy::LightCone(light) => Plan::Light(light),
            LightingStrategy::MultipleImportance(light, heuristic) => {
                Plan::LightAndCosine(light, heuristic)
            }
        };
        Self {
            plan,
            radiance,
            precision: PhantomData,
        }
    }
}

impl<F: Float, L: FnMut(F::Vec3) -> F, Li: Light<F>> DirectLighting<F, L, Li> {
    /// Light sampling only: ω from `light.sample`, term L(ω) cos θ / p_ω. Estimates the light's
    /// contribution; radiance from directions the light does not cover is not seen.
    ///
    /// ```
    /// use mc_estimate::{DirectLighting, Estimator, Light, PolygonSampling, RectangleLight};
    /// use mc_rng::Pcg32;
    /// use glam::DVec3;
    /// // The unit square centred 1 above the point (Lambert): E = 0.75227468845410748.
    /// let light = RectangleLight::new(
    ///     DVec3::new(-0.5, -0.5, 1.0), DVec3::X, DVec3::Y, 1.0f64, PolygonSampling::SolidAngle)?;
    /// let estimate = DirectLighting::light_sampling(&light, |w| light.radiance(w))
    ///     .estimate(&mut Pcg32::new(1, 2), 20_000);
    /// assert!((estimate.value - 0.75227468845410748).abs() <= 5.0 * estimate.standard_error());
    /// # Ok::<(), mc_estimate::EstimateError>(())
    /// ```
    pub fn light_sampling(light: Li, radiance: L) -> Self {
        Self {
            plan: Plan::Light(light),
            radiance,
            precision: PhantomData,
        }
    }

    /// One light sample and one cosine sample per term, combined by `heuristic` (the two-
    /// strategy case of [`MultiSampleMis`]). Unbiased for any L: radiance the light does not
    /// cover is reached by the cosine samples.
    pub fn light_and_cosine(light: Li, heuristic: MisHeuristic, radiance: L) -> Self {
        Self {
            plan: Plan::LightAndCosine(light, heuristic),
            radiance,
            precision: PhantomData,
        }
    }

    /// One term of the estimator, in f64.
    #[inline]
    fn term<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S) -> f64 {
        match &self.plan {
            Plan::Uniform => {
                let (direction, pdf) = UniformHemisphere.sample_with_pdf(source.next_2d());
                let cos_theta = direction.z();
                if cos_theta <= F::ZERO {
                    return 0.0;
                }
                (self.radiance)(direction).into_f64() * cos_theta.into_f64() / pdf.into_f64()
            }
            Plan::Cosine => {
                let (direction, pdf) = CosineHemisphere.sample_with_pdf(source.next_2d());
                if pdf <= F::ZERO || direction.z() <= F::ZERO {
                    return 0.0;
                }
                // L cos θ / (cos θ/π) = π L exactly.
                core::f64::consts::PI * (self.radiance)(direction).into_f64()
            }
            Plan::Light(light) => {
                let Some(sample) = light.sample(source.next_2d()) else {
                    return 0.0;
                };
                let cos_theta = sample.direction.z();
                if cos_theta <= F::ZERO || sample.pdf <= F::ZERO {
                    return 0.0;
                }
                (self.radiance)(sample.direction).into_f64() * cos_theta.into_f64()
                    / sample.pdf.into_f64()
            }
            Plan::LightAndCosine(light, heuristic) => {
                let heuristic = *heuristic;
                let light_u = source.next_2d();
                let cosine_u = source.next_2d();
                let mut total = 0.0;
                if let Some(sample) = light.sample(light_u) {
                    let (direction, light_pdf) = (sample.direction, sample.pdf);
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

impl<F: Float, L: FnMut(F::Vec3) -> F, Li: Light<F>> Estimator<F> for DirectLighting<F, L, Li> {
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

/// One way of drawing directions for [`MultiSampleMis`] and [`OneSampleMis`]: a hemisphere
/// warp or any [`Light`] (borrowed, so that a list can mix kinds of light).
#[derive(Clone, Copy)]
pub enum SamplingStrategy<'a, F: Float> {
    /// Uniform on the hemisphere, p = 1/(2π).
    UniformHemisphere,
    /// ∝ cos θ on the hemisphere, p = cos θ/π (the Lambertian BSDF's own strategy).
    CosineHemisphere,
    /// The light's [`Light::sample`], p = [`Light::pdf`].
    Light(&'a dyn Light<F>),
}

impl<F: Float> SamplingStrategy<'_, F> {
    /// A direction and its solid-angle density, or `None` (a zero-density draw, or a light's
    /// measure-zero `None`).
    #[inline]
    pub fn sample(&self, u: [F; 2]) -> Option<(F::Vec3, F)> {
        mc_core::debug_assert_canonical!(u, "SamplingStrategy::sample");
        let (direction, pdf) = match self {
            Self::UniformHemisphere => UniformHemisphere.sample_with_pdf(u),
            Self::CosineHemisphere => CosineHemisphere.sample_with_pdf(u),
            Self::Light(light) => {
                let sample = light.sample(u)?;
                (sample.direction, sample.pdf)
            }
        };
        (pdf > F::ZERO).then_some((direction, pdf))
    }

    /// The density of a unit direction per unit solid angle.
    #[inline]
    pub fn pdf(&self, direction: F::Vec3) -> F {
        match self {
            Self::UniformHemisphere => UniformHemisphere.pdf(direction),
            Self::CosineHemisphere => CosineHemisphere.pdf(direction),
            Self::Light(light) => light.pdf(direction),
        }
    }
}

/// The term f(x)·w/p of one sampled direction, 0 below the horizon.
#[inline]
fn weighted_term<F: Float, L: FnMut(F::Vec3) -> F>(
    radiance: &mut L,
    direction: F::Vec3,
    weight: F,
    pdf: F,
) -> f64 {
    let cos_theta = direction.z();
    if !(cos_theta > F::ZERO && weight > F::ZERO) {
        return 0.0;
    }
    weight.into_f64() * radiance(direction).into_f64() * cos_theta.into_f64() / pdf.into_f64()
}

/// Veach's multi-sample MIS estimator (1997, §9.2.1) of E = ∫_H L(ω) cos θ dω over any number
/// of strategies: each term draws nᵢ directions from every strategy i and sums
///
/// Σᵢ 1/nᵢ Σₖ wᵢ(ωᵢₖ) L(ωᵢₖ) cos θ / pᵢ(ωᵢₖ), with wᵢ the balance or power heuristic over
/// (nⱼ, pⱼ) of all strategies ([`balance_heuristic_n`], [`power_heuristic_n`]).
///
/// Unbiased whenever, for every ω with L(ω) cos θ > 0, some strategy with nᵢ > 0 has
/// pᵢ(ω) > 0. A term uses Σ nᵢ two-dimensional uniforms, in the strategies' order.
///
/// ```
/// use mc_estimate::{Estimator, Light, MisHeuristic, MultiSampleMis, SamplingStrategy, SphereLight, TriangleLight, PolygonSampling};
/// use mc_rng::Pcg32;
/// use glam::DVec3;
/// let sun = SphereLight::from_sphere(DVec3::new(0.3, 0.0, 2.0), 0.5, 4.0f64)?;
/// let tri = TriangleLight::new(DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 1.0),
///     DVec3::new(0.0, 1.0, 1.0), 1.0f64, PolygonSampling::SolidAngle)?;
/// let strategies = [
///     (SamplingStrategy::CosineHemisphere, 1),
///     (SamplingStrategy::Light(&sun), 1),
///     (SamplingStrategy::Light(&tri), 2),
/// ];
/// // Sky of radiance 0.1 plus the two lights (where they overlap, the sphere is in front).
/// let radiance = |w: DVec3| {
///     let s = sun.radiance(w);
///     if s > 0.0 { s } else { tri.radiance(w).max(0.1) }
/// };
/// let mut mis = MultiSampleMis::new(&strategies, MisHeuristic::Balance, radiance)?;
/// let estimate = mis.estimate(&mut Pcg32::new(3, 4), 5_000);
/// assert!(estimate.value > 0.0 && estimate.standard_error() < 0.05);
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
pub struct MultiSampleMis<'a, F: Float, L> {
    strategies: &'a [(SamplingStrategy<'a, F>, u32)],
    heuristic: MisHeuristic,
    radiance: L,
}

impl<'a, F: Float, L: FnMut(F::Vec3) -> F> MultiSampleMis<'a, F, L> {
    /// The estimator over `strategies`, each with its number of samples per term.
    ///
    /// # Errors
    /// [`EstimateError::ZeroCount`] when there are no strategies or every count is 0.
    pub fn new(
        strategies: &'a [(SamplingStrategy<'a, F>, u32)],
        heuristic: MisHeuristic,
        radiance: L,
    ) -> Result<Self, EstimateError> {
        if strategies.iter().all(|&(_, count)| count == 0) {
            return Err(EstimateError::ZeroCount {
                what: "MIS samples",
            });
        }
        Ok(Self {
            strategies,
            heuristic,
            radiance,
        })
    }

    fn term<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S) -> f64 {
        let strategies = self.strategies;
        let mut total = 0.0;
        for (i, (strategy, count)) in strategies.iter().enumerate() {
            if *count == 0 {
                continue;
            }
            let n = F::from_u64(u64::from(*count));
            let mut sum = 0.0;
            for _ in 0..*count {
                let Some((direction, pdf)) = strategy.sample(source.next_2d()) else {
                    continue;
                };
                if !(direction.z() > F::ZERO) {
                    continue;
                }
                let others = strategies
                    .iter()
                    .enumerate()
                    .filter(|&(j, (_, c))| j != i && *c > 0)
                    .map(|(_, (s, c))| (F::from_u64(u64::from(*c)), s.pdf(direction)));
                let weight = self.heuristic.weight_n(n, pdf, others);
                sum += weighted_term(&mut self.radiance, direction, weight, pdf);
            }
            total += sum / f64::from(*count);
        }
        total
    }
}

impl<F: Float, L: FnMut(F::Vec3) -> F> Estimator<F> for MultiSampleMis<'_, F, L> {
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

/// Veach's one-sample MIS estimator (1997, §9.2.4): each term picks one strategy i with
/// probability cᵢ (from one uniform), draws one direction ω from it and returns
///
/// wᵢ(ω) L(ω) cos θ / (cᵢ pᵢ(ω)), with wᵢ the heuristic over (cⱼ, pⱼ(ω)) of all strategies.
///
/// With the balance heuristic the term is L cos θ / Σⱼ cⱼpⱼ(ω): sampling the mixture, the
/// optimal one-sample weighting (Veach's Theorem 9.5). A term uses one uniform for the choice,
/// then one two-dimensional uniform.
///
/// ```
/// use mc_estimate::{Estimator, Light, MisHeuristic, OneSampleMis, SamplingStrategy, DiskLight};
/// use mc_rng::Pcg32;
/// use glam::DVec3;
/// // A disk of radius 1 at height 1 on the axis: E = π r²/(h² + r²) = π/2.
/// let disk = DiskLight::new(DVec3::Z, DVec3::Z, 1.0, 1.0f64)?;
/// let strategies = [(SamplingStrategy::Light(&disk), 0.7), (SamplingStrategy::CosineHemisphere, 0.3)];
/// let mut mis = OneSampleMis::new(&strategies, MisHeuristic::Balance, |w| disk.radiance(w))?;
/// let estimate = mis.estimate(&mut Pcg32::new(5, 6), 20_000);
/// assert!((estimate.value - core::f64::consts::FRAC_PI_2).abs() <= 5.0 * estimate.standard_error());
/// # Ok::<(), mc_estimate::EstimateError>(())
/// ```
pub struct OneSampleMis<'a, F: Float, L> {
    strategies: &'a [(SamplingStrategy<'a, F>, F)],
    heuristic: MisHeuristic,
    radiance: L,
}

impl<'a, F: Float, L: FnMut(F::Vec3) -> F> OneSampleMis<'a, F, L> {
    /// The estimator over `strategies`, each with its selection probability.
    ///
    /// # Errors
    /// [`EstimateError::ZeroCount`] for no strategies;
    /// [`EstimateError::InvalidSelectionProbability`] for a negative, NaN or infinite one;
    /// [`EstimateError::SelectionProbabilitiesSum`] unless they sum to 1 within 10⁻⁵.
    pub fn new(
        strategies: &'a [(SamplingStrategy<'a, F>, F)],
        heuristic: MisHeuristic,
        radiance: L,
    ) -> Result<Self, EstimateError> {
        if strategies.is_empty() {
            return Err(EstimateError::ZeroCount { what: "strategies" });
        }
        let mut sum = 0.0f64;
        for (index, &(_, probability)) in strategies.iter().enumerate() {
            if !(probability >= F::ZERO && probability.is_finite()) {
                return Err(EstimateError::InvalidSelectionProbability {
                    index,
                    probability: probability.into_f64(),
                });
            }
            sum += probability.into_f64();
        }
        if !((sum - 1.0).abs() <= 1e-5) {
            return Err(EstimateError::SelectionProbabilitiesSum { sum });
        }
        Ok(Self {
            strategies,
            heuristic,
            radiance,
        })
    }

    /// The strategy for the choice uniform `u`: the first with u < c₀ + … + cᵢ and cᵢ > 0, or
    /// the last with cᵢ > 0 when rounding leaves u above the total.
    #[inline]
    fn select(&self, u: F) -> usize {
        let mut cumulative = F::ZERO;
        let mut last = 0;
        for (index, &(_, probability)) in self.strategies.iter().enumerate() {
            if probability > F::ZERO {
                cumulative += probability;
                last = index;
                if u < cumulative {
                    return index;
                }
            }
        }
        last
    }

    fn term<S: UniformSource<F> + ?Sized>(&mut self, source: &mut S) -> f64 {
        let i = self.select(source.next_1d());
        let (strategy, probability) = self.strategies[i];
        let Some((direction, pdf)) = strategy.sample(source.next_2d()) else {
            return 0.0;
        };
        if !(direction.z() > F::ZERO) {
            return 0.0;
        }
        let others = self
            .strategies
            .iter()
            .enumerate()
            .filter(|&(j, (_, c))| j != i && *c > F::ZERO)
            .map(|(_, (s, c))| (*c, s.pdf(direction)));
        let weight = self.heuristic.weight_n(probability, pdf, others);
        weighted_term(&mut self.radiance, direction, weight, pdf) / probability.into_f64()
    }
}

impl<F: Float, L: FnMut(F::Vec3) -> F> Estimator<F> for OneSampleMis<'_, F, L> {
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
