//! What the two microfacet distributions share: the visible-normal interface, the mirror
//! reflection and the sampler of reflected directions built on any visible-normal sampler.

use mc_core::{Float, Sampler, Vector3};

use crate::direction::clamp_uniform;

/// How far below the horizon, in units of `F`'s ε, the half vector ωo + ωi of a reflected
/// direction may fall and still be read as just above it: the rounding of ωi = 2(ωo·m)m − ωo
/// moves ωi.z by at most about 5ε.
const HORIZON_TOLERANCE: f64 = 8.0;

/// A sampler of the normals visible from one incident direction ωo, with
/// density D_ωo(m) = G1(ωo)·max(0, ωo·m)·D(m)/cos θo per unit solid angle of m.
///
/// Implemented by [`GgxVisibleNormals`](crate::GgxVisibleNormals) and
/// [`BeckmannVisibleNormals`](crate::BeckmannVisibleNormals); [`MicrofacetReflection`] turns any
/// of them into a sampler of reflected directions.
pub trait VisibleNormals<F: Float>: Sampler<F, Uniform = [F; 2], Point = F::Vec3> {
    /// The incident direction ωo (local frame, z ≥ 0) the sampler was built for.
    fn incident(&self) -> F::Vec3;
    /// The distribution of normals D(m), per unit solid angle of m (0 for m.z ≤ 0).
    fn distribution(&self, m: F::Vec3) -> F;
    /// G1(ωo)/cos θo, finite even at grazing incidence (cos θo = 0, where it is the limit).
    fn visible_scale(&self) -> F;
}

/// The mirror reflection of `wo` about the normal `m`: ωi = s·m − ωo with s = 2(ωo·m)/(m·m),
/// which is 2(ωo·m)m − ωo for a unit m and keeps |ωi| = |ωo| for an m a few ε off unit length.
///
/// The rounding of s moves ωi along m and changes |ωi|² by 2(ωo·m)·δs (up to 7ε in f32 with a
/// sampled m): one Newton step on |s·m − ωo|² = |ωo|² takes it back to about 4ε, leaving ωi's
/// half vector ωo + ωi = s·m along m. Near grazing (ωo·m → 0) the step would be large and is
/// not taken: there ωi ≈ −ωo, whose length is already within rounding.
///
/// ```
/// use mc_core::glam::DVec3;
/// let wo = DVec3::new(0.6, 0.0, 0.8);
/// assert_eq!(mc_scatter::reflect(wo, DVec3::Z), DVec3::new(-0.6, 0.0, 0.8));
/// ```
#[inline]
pub fn reflect<F: Float, V: Vector3<F>>(wo: V, m: V) -> V {
    let cosine = wo.dot(m);
    let s = F::TWO * cosine / m.dot(m);
    let wi = m * s - wo;
    // d|ωi|²/ds = 2(ωo·m) at the exact s: the step −e/(2ωo·m), taken when it is a rounding-size
    // correction of s (at most 8ε of it).
    let excess = wi.dot(wi) - wo.dot(wo);
    let step = excess / (F::TWO * cosine);
    if step.abs() <= F::from_f64(8.0) * F::epsilon() * s.abs() {
        m * (s - step) - wo
    } else {
        wi
    }
}

/// Reflected directions ωi = reflect(ωo, m) through normals m drawn from a visible-normal
/// sampler `V` ([`GgxVisibleNormals`](crate::GgxVisibleNormals) or
/// [`BeckmannVisibleNormals`](crate::BeckmannVisibleNormals)).
///
/// **Density** p(ωi) = D_ωo(m)/(4|ωo·m|) with m = (ωo + ωi)/|ωo + ωi|, per unit **solid
/// angle** of ωi on the whole sphere; computed as (G1(ωo)/cos θo)·D(m)/4, which needs no
/// division by ωo·m and stays finite at grazing incidence. Directions below the surface
/// (ωi.z < 0) are part of the distribution: a BSDF is 0 there, so callers skip those samples,
/// but they count in the density, which integrates to 1 over the sphere. A half vector at or
/// below the horizon by at most 8ε (the rounding of a sampled ωi near backscatter or of a
/// nearly horizontal m) is read as just above it, where GGX's D is positive.
/// `sample_with_pdf` returns exactly `pdf(sample(u))`.
///
/// **Inverse**: the visible-normal inverse of the half vector (ωo + ωi)/|ωo + ωi|. The one
/// direction with no half vector, ωi = −ωo (the limit u₀ → 1 of the cap, never sampled), maps to
/// u = (1 − ε, 0).
///
/// ```
/// use mc_scatter::{Ggx, Sampler};
/// use mc_core::glam::DVec3;
///
/// let wo = DVec3::new(0.6, 0.0, 0.8);
/// let lobe = Ggx::<f64>::isotropic(0.3)?.reflection(wo)?;
/// let (wi, pdf) = lobe.sample_with_pdf([0.3, 0.8]);
/// let m = (wo + wi).normalize();
/// let normals = lobe.normals();
/// let expected = normals.pdf(m) / (4.0 * wo.dot(m));
/// assert!((pdf - expected).abs() <= 1e-12 * expected);
/// let u = lobe.invert(wi);
/// assert!((u[0] - 0.3).abs() <= 1e-12 && (u[1] - 0.8).abs() <= 1e-12);
/// # Ok::<(), mc_scatter::ScatterError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MicrofacetReflection<V> {
    normals: V,
}

impl<V> MicrofacetReflection<V> {
    /// The reflection sampler over the visible-normal sampler `normals`.
    #[inline]
    pub fn new(normals: V) -> Self {
        Self { normals }
    }

    /// The visible-normal sampler underneath.
    #[inline]
    pub fn normals(&self) -> &V {
        &self.normals
    }
}

impl<F: Float, V: VisibleNormals<F>> Sampler<F> for MicrofacetReflection<V> {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        reflect(self.normals.incident(), self.normals.sample(u))
    }

    fn pdf(&self, wi: F::Vec3) -> F {
        let h = self.normals.incident() + wi;
        let mut h = h;
        // A sampled ωi is rounded by a few ε, so a half vector that is truly just above the
        // horizon (a nearly horizontal m, or ωi ≈ −ωo) can come out at or slightly below it:
        // within HORIZON_TOLERANCE·ε it is read as just above it (D's horizon limit, positive
        // for GGX), not as outside the support.
        let tolerance = F::from_f64(HORIZON_TOLERANCE) * F::epsilon();
        if !(h.z() > F::ZERO) && h.z() >= -tolerance {
            h = F::Vec3::new(h.x(), h.y(), F::min_positive_value());
        }
        let length_squared = h.length_squared();
        if !(length_squared > F::ZERO) {
            return F::ZERO;
        }
        let m = h * (F::ONE / mc_core::kernels::sqrt(length_squared));
        F::from_f64(0.25) * self.normals.visible_scale() * self.normals.distribution(m)
    }

    fn invert(&self, wi: F::Vec3) -> [F; 2] {
        let h = self.normals.incident() + wi;
        let length_squared = h.length_squared();
        if !(length_squared > F::ZERO) {
            return [F::ONE_MINUS_EPSILON, F::ZERO];
        }
        let m = h * (F::ONE / mc_core::kernels::sqrt(length_squared));
        let u = self.normals.invert(m);
        [clamp_uniform(u[0]), clamp_uniform(u[1])]
    }

    /// `(sample(u), pdf(sample(u)))`: the density is recomputed from the rounded ωi through
    /// its half vector, exactly as [`Sampler::pdf`] does, so the two agree bit for bit
    /// (the density of the unrounded normal can differ from it by ε/|ωo + ωi| relative
    /// near backscatter, where the half vector is short).
    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        let wi = self.sample(u);
        (wi, self.pdf(wi))
    }
}

mc_core::sampler_methods! {
    impl[V] Sampler<any F> for MicrofacetReflection<V> where [V: VisibleNormals<F>] {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle of ωi",
    }
}
