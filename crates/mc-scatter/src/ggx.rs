//! The GGX (Trowbridge–Reitz) microfacet distribution and its visible normals.

use mc_core::{Float, Sampler, Vector3, kernels, safe_sqrt};
use mc_hemisphere::one_minus_cos_theta;

use crate::ScatterError;
use crate::direction::{azimuth_uniform, check_alpha, check_incident, clamp_uniform};
use crate::microfacet::{MicrofacetReflection, VisibleNormals};

/// The smallest ωo·m, in units of `F`'s ε, that [`GgxVisibleNormals::sample`] returns: a
/// normal rounded closer to the visibility boundary is pushed along ωo to 2× this (see the
/// sampler's **Map**).
const VISIBILITY_FLOOR: f64 = 8.0;

/// The GGX / Trowbridge–Reitz distribution of microfacet normals, isotropic or anisotropic,
/// in the local shading frame (+z the macro normal, roughness αx along x and αy along y).
///
/// For a unit normal m with m.z > 0,
/// D(m) = 1/(π αx αy (m.x²/αx² + m.y²/αy² + m.z²)²),
/// which is the textbook 1/(π αx αy cos⁴θ (1 + tan²θ (cos²φ/αx² + sin²φ/αy²))²) without the
/// tangent (finite at the horizon); D(m) = 0 for m.z ≤ 0. It is a density per unit **solid
/// angle** of m normalized in projected area: ∫ D(m) cos θm dω = 1.
///
/// Smith's masking for a direction ω, with s = αx² ω.x² + αy² ω.y²:
/// Λ(ω) = (√(1 + α(ω)² tan²θ) − 1)/2 = s/(2|z|(|z| + √(z² + s))) and
/// G1(ω) = 1/(1 + Λ(ω)) = 2|z|/(|z| + √(z² + s)), both cancellation-free (no tangent, no
/// 1 − cos), G1 → 0 and Λ → ∞ at the horizon.
///
/// Valid roughness: αx, αy ∈ [[`MIN_ALPHA`](crate::MIN_ALPHA),
/// [`MAX_ALPHA`](crate::MAX_ALPHA)] = `[1e-8, 1e4]` in both precisions; mirror-like
/// 10⁻⁴ and rough 1 are well inside.
///
/// ```
/// use mc_scatter::Ggx;
/// use mc_core::glam::DVec3;
/// use core::f64::consts::PI;
///
/// let ggx = Ggx::<f64>::new(0.5, 0.25)?;
/// assert!((ggx.d(DVec3::Z) - 1.0 / (PI * 0.125)).abs() <= 1e-15);
/// assert_eq!(ggx.g1(DVec3::Z), 1.0);
/// let grazing = DVec3::new(1.0, 0.0, 1e-8);
/// assert!(ggx.g1(grazing) > 0.0 && ggx.g1(grazing) < 1e-7);
/// assert!(Ggx::<f64>::new(0.0, 0.5).is_err());
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ggx<F> {
    alpha_x: F,
    alpha_y: F,
    /// 1/(π αx αy).
    peak: F,
}

impl<F: Float> Ggx<F> {
    /// The anisotropic distribution with roughness `alpha_x` along x and `alpha_y` along y.
    ///
    /// # Errors
    /// [`ScatterError::RoughnessOutOfRange`] for NaN or a value outside `[1e-8, 1e4]`.
    pub fn new(alpha_x: F, alpha_y: F) -> Result<Self, ScatterError> {
        check_alpha("alpha_x", alpha_x, crate::MAX_ALPHA)?;
        check_alpha("alpha_y", alpha_y, crate::MAX_ALPHA)?;
        Ok(Self {
            alpha_x,
            alpha_y,
            peak: F::INV_PI / alpha_x / alpha_y,
        })
    }

    /// The isotropic distribution αx = αy = `alpha`.
    ///
    /// # Errors
    /// As [`Ggx::new`].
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

    /// D(m) = 1/(π αx αy (m.x²/αx² + m.y²/αy² + m.z²)²) per unit solid angle, for a unit m;
    /// 0 for m.z ≤ 0.
    #[inline]
    pub fn d(&self, m: F::Vec3) -> F {
        if !(m.z() > F::ZERO) {
            return F::ZERO;
        }
        let x = m.x() / self.alpha_x;
        let y = m.y() / self.alpha_y;
        let t = x * x + y * y + m.z() * m.z();
        // Divided twice rather than by t² so that t² cannot overflow for tiny α.
        self.peak / t / t
    }

    /// s = αx² ω.x² + αy² ω.y² (the squared "projected roughness" times sin²θ).
    #[inline]
    fn stretch(&self, w: F::Vec3) -> F {
        let x = self.alpha_x * w.x();
        let y = self.alpha_y * w.y();
        x * x + y * y
    }

    /// Smith's Λ(ω) = s/(2|z|(|z| + √(z² + s))), s = αx² ω.x² + αy² ω.y²; +∞ at the horizon
    /// (z = 0), symmetric in z.
    #[inline]
    pub fn lambda(&self, w: F::Vec3) -> F {
        let z = w.z().abs();
        let s = self.stretch(w);
        if s == F::ZERO {
            return F::ZERO;
        }
        s / (F::TWO * z * (z + kernels::sqrt(z * z + s)))
    }

    /// Smith's masking G1(ω) = 1/(1 + Λ(ω)) = 2|z|/(|z| + √(z² + s)), in `[0, 1]`; 0 at the
    /// horizon, symmetric in z.
    #[inline]
    pub fn g1(&self, w: F::Vec3) -> F {
        let z = w.z().abs();
        let root = kernels::sqrt(z * z + self.stretch(w));
        if !(root > F::ZERO) {
            return F::ZERO;
        }
        F::TWO * z / (z + root)
    }

    /// The sampler of normals visible from `wo` (a unit direction with z ≥ 0).
    ///
    /// # Errors
    /// [`ScatterError::InvalidIncidentDirection`] if `wo` is not finite, not unit within
    /// [`UNIT_LENGTH_TOLERANCE`](crate::UNIT_LENGTH_TOLERANCE), or below the horizon.
    pub fn visible_normals(&self, wo: F::Vec3) -> Result<GgxVisibleNormals<F>, ScatterError> {
        check_incident::<F>(wo)?;
        let x = self.alpha_x * wo.x();
        let y = self.alpha_y * wo.y();
        let z = wo.z();
        let root = kernels::sqrt(x * x + y * y + z * z);
        let stretched = F::Vec3::new(x / root, y / root, z / root);
        Ok(GgxVisibleNormals {
            ggx: *self,
            wo,
            stretched,
            cap_height: F::ONE + stretched.z(),
            visible_scale: F::TWO / (z + root),
        })
    }

    /// The sampler of directions reflected from `wo` through its visible normals:
    /// [`MicrofacetReflection`] over [`Ggx::visible_normals`].
    ///
    /// # Errors
    /// As [`Ggx::visible_normals`].
    pub fn reflection(
        &self,
        wo: F::Vec3,
    ) -> Result<MicrofacetReflection<GgxVisibleNormals<F>>, ScatterError> {
        Ok(MicrofacetReflection::new(self.visible_normals(wo)?))
    }
}

/// The GGX normals visible from one incident direction ωo, sampled by the spherical-cap method
/// of Dupuy and Benyoub, "Sampling Visible GGX Normals with Spherical Caps" (HPG 2023).
///
/// **Map**: stretch ωo to the α = 1 configuration, ωs = (αx ωo.x, αy ωo.y, ωo.z)/|·|; draw c
/// uniformly on the spherical cap c.z ∈ (−ωs.z, 1] with 1 − c.z = u₀(1 + ωs.z) and φ = 2πu₁;
/// the half vector h = c + ωs (with h.z = (1 − u₀)(1 + ωs.z), exact in sign, so h.z > 0 for
/// every u₀ < 1); unstretch m = (αx h.x, αy h.y, h.z)/|·|. sin θc = √(d(2 − d)) from d = 1 − c.z,
/// never √(1 − z²). **Visibility clamp**: as u₀ → 1 opposite ωs, h is short and its rounding can
/// put m on or past the visibility boundary ωo·m = 0 (density 0); an m with ωo·m < 8ε is pushed
/// along ωo to ωo·m ≈ 16ε, so every sample is strictly visible after rounding (this touches
/// only u₀ within a few ε of 1, and moves m by no more than its rounding error there).
///
/// **Density** D_ωo(m) = G1(ωo)·max(0, ωo·m)·D(m)/cos θo per unit **solid angle** of m,
/// evaluated as 2·max(0, ωo·m)·D(m)/(z + √(z² + s)) (z = ωo.z, s = αx² ωo.x² + αy² ωo.y²), which
/// is finite down to cos θo = 0, the grazing limit. Every sample has m.z > 0.
///
/// **Inverse**: m → n = (m.x/αx, m.y/αy, m.z)/|·|, the cap point c = 2(n·ωs)n − ωs (the
/// mirror of ωs about n), u₀ = (1 − c.z)/(1 + ωs.z) and u₁ = φc/(2π). Defined for visible m
/// (ωo·m > 0).
///
/// ```
/// use mc_scatter::{Ggx, Sampler};
/// use mc_core::glam::DVec3;
///
/// let ggx = Ggx::<f64>::new(0.3, 0.6)?;
/// let wo = DVec3::new(0.48, 0.6, 0.64);
/// let normals = ggx.visible_normals(wo)?;
/// let (m, pdf) = normals.sample_with_pdf([0.25, 0.7]);
/// let expected = ggx.g1(wo) * wo.dot(m) * ggx.d(m) / wo.z;
/// assert!((pdf - expected).abs() <= 1e-13 * expected);
/// let u = normals.invert(m);
/// assert!((u[0] - 0.25).abs() <= 1e-13 && (u[1] - 0.7).abs() <= 1e-13);
/// // Grazing incidence stays finite.
/// let grazing = ggx.visible_normals(DVec3::new(1.0, 0.0, 1e-8))?;
/// let (m, pdf) = grazing.sample_with_pdf([0.999, 0.5]);
/// assert!(m.is_finite() && pdf.is_finite());
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GgxVisibleNormals<F: Float> {
    ggx: Ggx<F>,
    wo: F::Vec3,
    /// ωo in the α = 1 configuration, unit.
    stretched: F::Vec3,
    /// 1 + ωs.z: the cap's extent in 1 − c.z.
    cap_height: F,
    /// G1(ωo)/cos θo = 2/(z + √(z² + s)).
    visible_scale: F,
}

impl<F: Float> GgxVisibleNormals<F> {
    /// The distribution the normals come from.
    #[inline]
    pub fn distribution(&self) -> &Ggx<F> {
        &self.ggx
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
}

impl<F: Float> Sampler<F> for GgxVisibleNormals<F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        let ws = self.stretched;
        let d = u[0] * self.cap_height;
        let sin_theta = safe_sqrt(d * (F::TWO - d));
        let (sin_phi, cos_phi) = kernels::sin_cos_turns(u[1]);
        let hx = sin_theta * cos_phi + ws.x();
        let hy = sin_theta * sin_phi + ws.y();
        let hz = (F::ONE - u[0]) * self.cap_height;
        let mx = self.ggx.alpha_x * hx;
        let my = self.ggx.alpha_y * hy;
        let scale = F::ONE / kernels::sqrt(mx * mx + my * my + hz * hz);
        let m = F::Vec3::new(mx * scale, my * scale, hz * scale);
        // The visibility clamp. In exact arithmetic ωo·m > 0 for every u₀ < 1, but as u₀ → 1
        // at the azimuth opposite ωs the cap point c approaches −ωs, h = c + ωs is a
        // difference of nearly equal vectors (|h| ~ √(1 − u₀)) and its rounding (absolute ε)
        // turns m by up to ε/|h|: m lands on the wrong side of the visibility boundary
        // ωo·m = 0 (pdf 0), or exactly on it (m = +z at cos θo = 0). Such an m is pushed
        // along ωo to ωo·m ≈ 2·VISIBILITY_FLOOR·ε, well inside the visible set after rounding;
        // the u it affects have 1 − u₀ of a few ε (probability of order ε), and the pushed m
        // is within the rounding error of the exact one.
        let floor = F::from_f64(VISIBILITY_FLOOR) * F::epsilon();
        let cosine = self.wo.dot(m);
        if cosine >= floor {
            return m;
        }
        let pushed = m + self.wo * (floor + floor - cosine);
        pushed * (F::ONE / kernels::sqrt(pushed.length_squared()))
    }

    #[inline]
    fn pdf(&self, m: F::Vec3) -> F {
        let cosine = self.wo.dot(m);
        if !(cosine > F::ZERO) {
            return F::ZERO;
        }
        self.visible_scale * cosine * self.ggx.d(m)
    }

    fn invert(&self, m: F::Vec3) -> [F; 2] {
        let ws = self.stretched;
        let nx = m.x() / self.ggx.alpha_x;
        let ny = m.y() / self.ggx.alpha_y;
        let nz = m.z();
        let inverse_length = F::ONE / kernels::sqrt(nx * nx + ny * ny + nz * nz);
        let n = F::Vec3::new(
            nx * inverse_length,
            ny * inverse_length,
            nz * inverse_length,
        );
        let t = F::TWO * n.dot(ws);
        let h = n * t;
        let c = h - ws;
        let u0 = if c.z() > F::ZERO {
            one_minus_cos_theta(c) / self.cap_height
        } else {
            F::ONE - h.z() / self.cap_height
        };
        [clamp_uniform(u0), azimuth_uniform::<F>(c)]
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for GgxVisibleNormals<F> {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle of the normal m",
    }
}

impl<F: Float> VisibleNormals<F> for GgxVisibleNormals<F> {
    #[inline]
    fn incident(&self) -> F::Vec3 {
        self.wo
    }
    #[inline]
    fn distribution(&self, m: F::Vec3) -> F {
        self.ggx.d(m)
    }
    #[inline]
    fn visible_scale(&self) -> F {
        self.visible_scale
    }
}
