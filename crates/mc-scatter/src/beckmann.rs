//! The Beckmann microfacet distribution and its visible normals.

use mc_core::{Float, Sampler, Vector3, kernels};

use crate::ScatterError;
use crate::direction::{check_alpha, check_incident, clamp_uniform};
use crate::microfacet::{MicrofacetReflection, VisibleNormals};
use crate::special::{
    FRAC_1_SQRT_PI, continued_fraction_tail, erfc, gaussian, normal_quantile_guess,
    solve_increasing,
};

/// The smallest probability the slope inversions solve for, ε/4 of `F` (2⁻²⁵ in f32, 2⁻⁵⁴ in
/// f64: half the smallest positive canonical uniform). u = 0 is read as this, so that the slope
/// stays finite and its density positive in `F` (|slope| ≤ 4.0 in f32, 6.1 in f64, in the
/// α = 1 configuration); smaller u map to the same normal.
fn smallest_probability<F: Float>() -> f64 {
    0.25 * F::epsilon().into_f64()
}
/// The slope bracket's half-width in the α = 1 configuration: erfc(27) underflows.
const SLOPE_LIMIT: f64 = 27.0;

/// The Beckmann distribution of microfacet normals, isotropic or anisotropic, in the local
/// shading frame (+z the macro normal, roughness αx along x and αy along y).
///
/// For a unit normal m with m.z > 0,
/// D(m) = exp(−(m.x²/αx² + m.y²/αy²)/m.z²)/(π αx αy m.z⁴)
/// (the textbook e^{−tan²θ(cos²φ/αx² + sin²φ/αy²)}/(π αx αy cos⁴θ)); 0 for m.z ≤ 0 and where
/// the exponential underflows. Per unit **solid angle** of m, with ∫ D(m) cos θm dω = 1.
///
/// Smith's masking, with a = |z|/√s, s = αx² ω.x² + αy² ω.y² (a = cot θ in the α = 1
/// configuration): Λ(ω) = (e^{−a²}/(a√π) − erfc a)/2 and
/// G1(ω) = 1/(1 + Λ) = 2|z|/(|z|·erfc(−a) + √s·e^{−a²}/√π), finite at the horizon (G1 = 0).
/// Λ is computed without cancellation for a ≥ 1.5 from the tail of erfc's continued
/// fraction. All of it is evaluated in f64 (erf and erfc to ~10⁻¹⁵ relative) and rounded once
/// for f32.
///
/// Valid roughness: αx, αy ∈ [[`MIN_ALPHA`](crate::MIN_ALPHA), [`Beckmann::max_alpha`]] =
/// `[1e-8, 1e3]` in f64 and `[1e-8, 10]` in f32, narrower than GGX's `[1e-8, 1e4]`. The reason
/// is the reflection's density: very rough Beckmann normals lie close to the horizon, and
/// near backscatter (ωi ≈ −ωo) the half vector ωo + ωi recomputed from the rounded ωi loses
/// its height above the horizon, where Beckmann's D vanishes like e^{−1/(α² m.z²)} (GGX's stays
/// positive), so the density of [`MicrofacetReflection`] would give 0 for a sampled direction. Measured on
/// the stress grid (`cargo xtask stress --only extreme`): f32 fails from α ≈ 100 and passes at
/// 30, f64 fails at (10⁻⁸, 10⁴) and passes at 3·10³; the limits leave a factor 3 of margin.
///
/// ```
/// use mc_scatter::Beckmann;
/// use mc_core::glam::DVec3;
/// use core::f64::consts::PI;
///
/// let beckmann = Beckmann::<f64>::isotropic(0.5)?;
/// assert!((beckmann.d(DVec3::Z) - 4.0 / PI).abs() <= 1e-15);
/// let w = DVec3::new(0.6, 0.0, 0.8); // a = 0.8/(0.5·0.6) = 8/3
/// assert!((beckmann.g1(w) - 1.0 / (1.0 + beckmann.lambda(w))).abs() <= 1e-15);
/// assert!(beckmann.lambda(w) > 0.0 && beckmann.lambda(w) < 1e-3);
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Beckmann<F> {
    alpha_x: F,
    alpha_y: F,
}

impl<F: Float> Beckmann<F> {
    /// The anisotropic distribution with roughness `alpha_x` along x and `alpha_y` along y.
    ///
    /// # Errors
    /// [`ScatterError::RoughnessOutOfRange`] for NaN or a value outside
    /// `[1e-8, Beckmann::<F>::max_alpha()]` (`[1e-8, 1e3]` in f64, `[1e-8, 10]` in f32).
    pub fn new(alpha_x: F, alpha_y: F) -> Result<Self, ScatterError> {
        check_alpha("alpha_x", alpha_x, Self::max_alpha())?;
        check_alpha("alpha_y", alpha_y, Self::max_alpha())?;
        Ok(Self { alpha_x, alpha_y })
    }

    /// The largest roughness accepted in `F`:
    /// [`BECKMANN_MAX_ALPHA_F64`](crate::BECKMANN_MAX_ALPHA_F64) = 10³ in f64,
    /// [`BECKMANN_MAX_ALPHA_F32`](crate::BECKMANN_MAX_ALPHA_F32) = 10 in f32.
    ///
    /// ```
    /// use mc_scatter::Beckmann;
    /// assert_eq!(Beckmann::<f64>::max_alpha(), 1e3);
    /// assert_eq!(Beckmann::<f32>::max_alpha(), 10.0);
    /// assert!(Beckmann::<f32>::isotropic(20.0).is_err() && Beckmann::<f64>::isotropic(20.0).is_ok());
    /// ```
    #[inline]
    pub fn max_alpha() -> f64 {
        if F::MANTISSA_DIGITS > 24 {
            crate::BECKMANN_MAX_ALPHA_F64
        } else {
            crate::BECKMANN_MAX_ALPHA_F32
        }
    }

    /// The isotropic distribution αx = αy = `alpha`.
    ///
    /// # Errors
    /// As [`Beckmann::new`].
    pub fn isotropic(alpha: F) -> Result<Self, ScatterError> {
        Self::new(alpha, alpha)
    }

    /// αx.
    #[inline]
    pub fn alpha_x(&self) -> F {
        self.alpha_x
    }

    /// αy.
    #[inline]
    pub fn alpha_y(&self) -> F {
        self.alpha_y
    }

    fn alphas(&self) -> (f64, f64) {
        (self.alpha_x.into_f64(), self.alpha_y.into_f64())
    }

    fn d_wide(&self, m: F::Vec3) -> f64 {
        let z = m.z().into_f64();
        if !(z > 0.0) {
            return 0.0;
        }
        let (ax, ay) = self.alphas();
        let x = m.x().into_f64() / ax;
        let y = m.y().into_f64() / ay;
        let z2 = z * z;
        let exponential = kernels::exp(-(x * x + y * y) / z2);
        if exponential == 0.0 {
            return 0.0;
        }
        core::f64::consts::FRAC_1_PI / (ax * ay) * exponential / z2 / z2
    }

    /// D(m) = exp(−(m.x²/αx² + m.y²/αy²)/m.z²)/(π αx αy m.z⁴) per unit solid angle, for a
    /// unit m; 0 for m.z ≤ 0.
    #[inline]
    pub fn d(&self, m: F::Vec3) -> F {
        F::from_f64(self.d_wide(m))
    }

    /// (|z|, √s) of a direction, s = αx² ω.x² + αy² ω.y².
    fn cot_parts(&self, w: F::Vec3) -> (f64, f64) {
        let (ax, ay) = self.alphas();
        let x = ax * w.x().into_f64();
        let y = ay * w.y().into_f64();
        (w.z().into_f64().abs(), kernels::sqrt(x * x + y * y))
    }

    /// Smith's Λ(ω) = (e^{−a²}/(a√π) − erfc a)/2 with a = |z|/√(αx² ω.x² + αy² ω.y²);
    /// +∞ at the horizon, symmetric in z.
    pub fn lambda(&self, w: F::Vec3) -> F {
        let (z, r) = self.cot_parts(w);
        if r == 0.0 {
            return F::ZERO;
        }
        if z == 0.0 {
            return F::infinity();
        }
        let a = z / r;
        let lambda = if a >= 1.5 {
            let t = continued_fraction_tail(a);
            0.5 * FRAC_1_SQRT_PI * gaussian(a) * t / (a * (a + t))
        } else {
            0.5 * (FRAC_1_SQRT_PI * gaussian(a) / a - erfc(a))
        };
        F::from_f64(lambda)
    }

    /// Smith's masking G1(ω) = 2|z|/(|z|·erfc(−a) + √s·e^{−a²}/√π) = 1/(1 + Λ(ω)), in
    /// `[0, 1]`; 0 at the horizon, symmetric in z.
    pub fn g1(&self, w: F::Vec3) -> F {
        let (z, r) = self.cot_parts(w);
        F::from_f64(2.0 * z * g1_over_cos(z, r))
    }

    /// The sampler of normals visible from `wo` (a unit direction with z ≥ 0).
    ///
    /// # Errors
    /// [`ScatterError::InvalidIncidentDirection`] if `wo` is not finite, not unit within
    /// [`UNIT_LENGTH_TOLERANCE`](crate::UNIT_LENGTH_TOLERANCE), or below the horizon.
    pub fn visible_normals(&self, wo: F::Vec3) -> Result<BeckmannVisibleNormals<F>, ScatterError> {
        check_incident::<F>(wo)?;
        let (ax, ay) = self.alphas();
        let x = ax * wo.x().into_f64();
        let y = ay * wo.y().into_f64();
        let z = wo.z().into_f64();
        let length = kernels::sqrt(x * x + y * y + z * z);
        let r = kernels::sqrt(x * x + y * y);
        let cos = z / length;
        let sin = r / length;
        let (cos_phi, sin_phi) = if r > 0.0 { (x / r, y / r) } else { (1.0, 0.0) };
        let cot = if r > 0.0 { z / r } else { f64::INFINITY };
        let normalization = cos * erfc(-cot) + sin * FRAC_1_SQRT_PI * gaussian(cot);
        Ok(BeckmannVisibleNormals {
            beckmann: *self,
            wo,
            cos,
            sin,
            cos_phi,
            sin_phi,
            upper_slope: cot.min(SLOPE_LIMIT),
            ln_normalization: kernels::ln(normalization),
            normalization,
            visible_scale: F::from_f64(2.0 * g1_over_cos(z, r)),
        })
    }

    /// The sampler of directions reflected from `wo` through its visible normals:
    /// [`MicrofacetReflection`] over [`Beckmann::visible_normals`].
    ///
    /// # Errors
    /// As [`Beckmann::visible_normals`].
    pub fn reflection(
        &self,
        wo: F::Vec3,
    ) -> Result<MicrofacetReflection<BeckmannVisibleNormals<F>>, ScatterError> {
        Ok(MicrofacetReflection::new(self.visible_normals(wo)?))
    }
}

/// G1(ω)/(2 cos θ) = 1/(z·erfc(−a) + r·e^{−a²}/√π), a = z/r; finite for z = 0 and for r = 0.
fn g1_over_cos(z: f64, r: f64) -> f64 {
    if r == 0.0 {
        return if z > 0.0 { 0.5 / z } else { 0.0 };
    }
    let a = z / r;
    1.0 / (z * erfc(-a) + r * FRAC_1_SQRT_PI * gaussian(a))
}

/// The Beckmann normals visible from one incident direction ωo, by the slope-space method of
/// Heitz and d'Eon, "Importance Sampling Microfacet-Based BSDFs using the Distribution of
/// Visible Normals" (EGSR 2014), with a numerical inversion in the manner of pbrt-v3.
///
/// **Map**, in the α = 1 configuration where ωo is stretched to ωs = (αx ωo.x, αy ωo.y, ωo.z)/|·|
/// at polar angle θs and azimuth φs: the visible slopes (x̃, ỹ) along and across φs are
/// independent, x̃ with density ∝ (cos θs − x̃ sin θs)e^{−x̃²} on x̃ < cot θs and ỹ with density
/// e^{−ỹ²}/√π. u₀ = C(x̃) with C(x) = (cos θs·erfc(−x) + sin θs·e^{−x²}/√π)/(same at cot θs),
/// u₁ = erfc(−ỹ)/2; each is solved by Newton's method on ln C (bracketed, bisection as the
/// safeguard), to 10⁻¹⁵. The slopes are rotated by φs, scaled by (αx, αy), and
/// m = (−slope_x, −slope_y, 1)/|·|. u below ε/4 (u = 0 included) is read as ε/4, half the
/// smallest positive canonical uniform, so every slope is finite and its density positive in
/// `F`. All in f64, rounded once for f32.
///
/// **Density** D_ωo(m) = G1(ωo)·max(0, ωo·m)·D(m)/cos θo per unit **solid angle** of m (with
/// G1(ωo)/cos θo finite down to cos θo = 0).
///
/// **Cost**: the two solves take about 3–4 Newton steps each, each an erfc, an exponential and
/// a logarithm in f64: roughly 1 µs per sample on a 2020s x86-64 core, some 100× the GGX
/// sampler (measured informally, not yet by a criterion bench). Prefer GGX where the choice is
/// free.
///
/// **Inverse**: the slopes of m rotated back, u₀ = C(x̃), u₁ = erfc(−ỹ)/2, exact up to erfc's
/// rounding. m.z ≤ 0 (outside the support) maps to (1 − ε, 1/2).
///
/// ```
/// use mc_scatter::{Beckmann, Sampler};
/// use mc_core::glam::DVec3;
///
/// let beckmann = Beckmann::<f64>::new(0.4, 0.2)?;
/// let wo = DVec3::new(0.0, 0.6, 0.8);
/// let normals = beckmann.visible_normals(wo)?;
/// let (m, pdf) = normals.sample_with_pdf([0.3, 0.6]);
/// let expected = beckmann.g1(wo) * wo.dot(m) * beckmann.d(m) / wo.z;
/// assert!((pdf - expected).abs() <= 1e-13 * expected);
/// let u = normals.invert(m);
/// assert!((u[0] - 0.3).abs() <= 1e-13 && (u[1] - 0.6).abs() <= 1e-13);
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeckmannVisibleNormals<F: Float> {
    beckmann: Beckmann<F>,
    wo: F::Vec3,
    /// cos θs, sin θs of the stretched incident direction.
    cos: f64,
    sin: f64,
    /// cos φs, sin φs of its azimuth (1, 0 at normal incidence).
    cos_phi: f64,
    sin_phi: f64,
    /// min(cot θs, 27): the top of the x̃ bracket.
    upper_slope: f64,
    /// cos θs·erfc(−cot θs) + sin θs·e^{−cot²θs}/√π, and its logarithm.
    normalization: f64,
    ln_normalization: f64,
    /// G1(ωo)/cos θo.
    visible_scale: F,
}

impl<F: Float> BeckmannVisibleNormals<F> {
    /// The distribution the normals come from.
    #[inline]
    pub fn distribution(&self) -> &Beckmann<F> {
        &self.beckmann
    }

    /// The incident direction ωo.
    #[inline]
    pub fn incident(&self) -> F::Vec3 {
        self.wo
    }

    /// G1(ωo)/cos θo, the factor that turns max(0, ωo·m)·D(m) into the visible density.
    #[inline]
    pub fn visible_scale(&self) -> F {
        self.visible_scale
    }

    /// The sampler of the directions reflected through these normals.
    #[inline]
    pub fn reflection(&self) -> MicrofacetReflection<Self> {
        MicrofacetReflection::new(*self)
    }

    /// The density of the reflected direction ωi = reflect(ωo, m), D_ωo(m)/(4|ωo·m|) per unit
    /// solid angle of ωi: [`MicrofacetReflection::pdf`].
    #[inline]
    pub fn reflected_pdf(&self, wi: F::Vec3) -> F {
        self.reflection().pdf(wi)
    }

    /// The unnormalized x̃ cdf cos θs·erfc(−x) + sin θs·e^{−x²}/√π.
    #[inline]
    fn slope_cdf(&self, x: f64) -> f64 {
        self.cos * erfc(-x) + self.sin * FRAC_1_SQRT_PI * gaussian(x)
    }

    fn sample_slope_along(&self, u0: f64) -> f64 {
        let p = u0.max(smallest_probability::<F>());
        let target = kernels::ln(p) + self.ln_normalization;
        let start = if self.cos >= self.sin {
            normal_quantile_guess(p) * core::f64::consts::FRAC_1_SQRT_2
        } else {
            -kernels::sqrt(-kernels::ln(p))
        };
        let (cos, sin) = (self.cos, self.sin);
        solve_increasing(
            |x| {
                let cdf = self.slope_cdf(x);
                let density = 2.0 * FRAC_1_SQRT_PI * gaussian(x) * (cos - x * sin);
                (kernels::ln(cdf) - target, density / cdf)
            },
            -SLOPE_LIMIT,
            self.upper_slope,
            start.min(self.upper_slope),
        )
    }
}

/// ỹ ≤ 0 with erfc(−ỹ)/2 = p for p ∈ [ε/4, 1/2] (smaller p are read as ε/4).
fn sample_slope_across(p: f64, smallest: f64) -> f64 {
    let p = p.max(smallest);
    let target = kernels::ln(p);
    solve_increasing(
        |y| {
            let cdf = 0.5 * erfc(-y);
            (
                kernels::ln(cdf) - target,
                FRAC_1_SQRT_PI * gaussian(y) / cdf,
            )
        },
        -SLOPE_LIMIT,
        0.0,
        normal_quantile_guess(p) * core::f64::consts::FRAC_1_SQRT_2,
    )
}

impl<F: Float> Sampler<F> for BeckmannVisibleNormals<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let u0 = u[0].into_f64();
        let u1 = u[1].into_f64();
        let along = self.sample_slope_along(u0);
        let smallest = smallest_probability::<F>();
        let across = if u1 < 0.5 {
            sample_slope_across(u1, smallest)
        } else {
            -sample_slope_across(1.0 - u1, smallest)
        };
        let (ax, ay) = self.beckmann.alphas();
        let slope_x = ax * (self.cos_phi * along - self.sin_phi * across);
        let slope_y = ay * (self.sin_phi * along + self.cos_phi * across);
        let inverse_length = 1.0 / kernels::sqrt(1.0 + slope_x * slope_x + slope_y * slope_y);
        F::Vec3::new(
            F::from_f64(-slope_x * inverse_length),
            F::from_f64(-slope_y * inverse_length),
            F::from_f64(inverse_length),
        )
    }

    /// Evaluated in f64 (ωo·m too, which cancels near the edge of visibility) and rounded once.
    fn pdf(&self, m: F::Vec3) -> F {
        let o = (
            self.wo.x().into_f64(),
            self.wo.y().into_f64(),
            self.wo.z().into_f64(),
        );
        let cosine = o.0 * m.x().into_f64() + o.1 * m.y().into_f64() + o.2 * m.z().into_f64();
        if !(cosine > 0.0) {
            return F::ZERO;
        }
        F::from_f64(self.visible_scale.into_f64() * cosine * self.beckmann.d_wide(m))
    }

    fn invert(&self, m: F::Vec3) -> [F; 2] {
        let z = m.z().into_f64();
        if !(z > 0.0) {
            return [F::ONE_MINUS_EPSILON, F::HALF];
        }
        let (ax, ay) = self.beckmann.alphas();
        let px = -m.x().into_f64() / z / ax;
        let py = -m.y().into_f64() / z / ay;
        let along = self.cos_phi * px + self.sin_phi * py;
        let across = -self.sin_phi * px + self.cos_phi * py;
        let u0 = self.slope_cdf(along) / self.normalization;
        let u1 = 0.5 * erfc(-across);
        [
            clamp_uniform(F::from_f64(u0)),
            clamp_uniform(F::from_f64(u1)),
        ]
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for BeckmannVisibleNormals<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle of the normal m",
    }
}

impl<F: Float> VisibleNormals<F> for BeckmannVisibleNormals<F> {
    #[inline]
    fn incident(&self) -> F::Vec3 {
        self.wo
    }
    #[inline]
    fn distribution(&self, m: F::Vec3) -> F {
        self.beckmann.d(m)
    }
    #[inline]
    fn visible_scale(&self) -> F {
        self.visible_scale
    }
}
