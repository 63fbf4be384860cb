//! Warps from the unit square to the unit disk.

use mc_core::{Float, Sampler, Vector2, kernels};

use crate::clamp_uniform;
use crate::spherical::phi_xy;

/// A concentric-map point: (x, y) on the disk and 1 − r computed without cancellation.
#[derive(Clone, Copy)]
pub(crate) struct ConcentricPoint<F> {
    pub x: F,
    pub y: F,
    pub one_minus_r: F,
}

/// min(u, 1 − u), exact for every u in [0, 1]; 1 − |2u − 1| is twice it.
#[inline]
fn distance_to_edge<F: Float>(u: F) -> F {
    if u < F::HALF { u } else { F::ONE - u }
}

/// Shirley–Chiu: a = 2u₀ − 1, b = 2u₁ − 1; for |a| ≥ |b| the point is a·(cos φ, sin φ) with
/// φ = (π/4)(b/a), otherwise b·(cos φ, sin φ) with φ = π/2 − (π/4)(a/b); (0, 0) ↦ origin.
///
/// (π/4)·t is 2π·(t/8) and t/8 is exact, so the angle is never rounded: (sin, cos) come from
/// [`kernels::sin_cos_turns`]`(t/8)`, swapped for π/2 − (π/4)t. Branch-free, so a loop over
/// it vectorizes.
#[inline]
pub(crate) fn concentric_sample<F: Float>(u: [F; 2]) -> ConcentricPoint<F> {
    let a = F::TWO * u[0] - F::ONE;
    let b = F::TWO * u[1] - F::ONE;
    // |a| ≥ |b| decided exactly, on the distances to the square's edge (the rounded a and b can
    // tie when they should not, e.g. u = (tiny, 0)).
    let (m0, m1) = (distance_to_edge(u[0]), distance_to_edge(u[1]));
    // Which case holds is as random as u, so the choices are arithmetic (kernels::blend of
    // finite values), never branches the CPU would mispredict: b_dominates is 1 when m1 < m0.
    let b_dominates = kernels::sign_bit_as_unit(m1 - m0);
    let pick = |a_case: F, b_case: F| kernels::blend(b_dominates, b_case, a_case);
    let (radius, numerator, one_minus_r) = (pick(a, b), pick(b, a), F::TWO * pick(m0, m1));
    // The radius is 0 only at the centre u = (½, ½), where the ratio is taken as 0.
    let ratio = numerator / radius;
    let ratio = if radius == F::ZERO { F::ZERO } else { ratio };
    let (sin_t, cos_t) = kernels::sin_cos_turns(ratio * F::from_f64(0.125));
    let (sin_phi, cos_phi) = (pick(sin_t, cos_t), pick(cos_t, sin_t));
    // |radius| recomputed from the exact 1 − r, so that x, y and 1 − r agree, with the sign of
    // the radius (never −0): r − 2r = −r exactly.
    let r = F::ONE - one_minus_r;
    let signed_r = r - F::TWO * kernels::sign_bit_as_unit(radius) * r;
    ConcentricPoint {
        x: signed_r * cos_phi,
        y: signed_r * sin_phi,
        one_minus_r,
    }
}

/// The inverse of [`concentric_sample`], given the point and its 1 − r (passed separately so that
/// callers who know it precisely, like the cosine hemisphere, keep that precision near the rim).
#[inline]
pub(crate) fn concentric_invert<F: Float>(x: F, y: F, one_minus_r: F) -> [F; 2] {
    let one_minus_r = if one_minus_r < F::ZERO {
        F::ZERO
    } else {
        one_minus_r
    };
    if x == F::ZERO && y == F::ZERO {
        return [F::HALF, F::HALF];
    }
    let r = F::ONE - one_minus_r;
    let four_over_pi = F::ONE / F::FRAC_PI_4;
    // (1 + s)/2 for s = ±r, from 1 − r where it matters.
    let from_signed = |positive: bool| {
        if positive {
            F::ONE - F::HALF * one_minus_r
        } else {
            F::HALF * one_minus_r
        }
    };
    let (u0, u1) = if x.abs() >= y.abs() {
        let a = r.copysign(x);
        let b = a * (y / x).atan() * four_over_pi;
        (from_signed(x > F::ZERO), F::HALF * (b + F::ONE))
    } else {
        let b = r.copysign(y);
        let a = b * (x / y).atan() * four_over_pi;
        (F::HALF * (a + F::ONE), from_signed(y > F::ZERO))
    };
    [clamp_uniform(u0), clamp_uniform(u1)]
}

#[inline]
fn disk_pdf<F: Float>(x: F, y: F) -> F {
    // The closed unit disk, widened by a few ulps so that the rounding of sample() stays inside.
    let r2 = x * x + y * y;
    if r2 <= F::ONE + F::from_f64(4.0) * F::epsilon() {
        F::INV_PI
    } else {
        F::ZERO
    }
}

/// The concentric map of Shirley and Chiu (1997) from `[0,1)²` to the unit disk: uniform in
/// area, with low distortion and adjacent squares mapped to adjacent regions.
///
/// With a = 2u₀ − 1 and b = 2u₁ − 1:
/// - |a| ≥ |b|: p = a·(cos φ, sin φ), φ = (π/4)·(b/a);
/// - otherwise: p = b·(cos φ, sin φ), φ = π/2 − (π/4)·(a/b);
/// - (a, b) = (0, 0) ↦ the origin exactly.
///
/// **Density** 1/π with respect to **area** on the closed unit disk (accepting |p|² ≤ 1 + 4ε of
/// rounding), 0 outside. The radius is computed from 1 − r = 2·min(uᵢ, 1 − uᵢ), which is exact,
/// so the square's corners land on the circle (r = 1 at u = (0, 0)) and never outside it by more
/// than the rounding of cos φ, sin φ. **Inverse**: exact at the origin; elsewhere within about
/// 4 ulps of 1 in each coordinate.
///
/// ```
/// use mc_hemisphere::{ConcentricDisk, Sampler};
/// use mc_core::glam::DVec2;
///
/// assert_eq!(ConcentricDisk.sample([0.5f64, 0.5]), DVec2::ZERO);
/// let p = ConcentricDisk.sample([0.75f64, 0.5]);
/// assert_eq!(p, DVec2::new(0.5, 0.0));
/// let pdf: f64 = ConcentricDisk.pdf(p);
/// assert_eq!(pdf, core::f64::consts::FRAC_1_PI);
/// assert_eq!(ConcentricDisk.invert(p), [0.75, 0.5]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ConcentricDisk;

impl<F: Float> Sampler<F> for ConcentricDisk {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        let p = concentric_sample(u);
        F::Vec2::new(p.x, p.y)
    }

    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        disk_pdf(p.x(), p.y())
    }

    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        let r = kernels::sqrt(p.x() * p.x() + p.y() * p.y());
        concentric_invert(p.x(), p.y(), F::ONE - r)
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec2, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), F::INV_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for ConcentricDisk {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}

/// The polar map from `[0,1)²` to the unit disk: r = √u₀, φ = 2πu₁, p = r·(cos φ, sin φ).
///
/// **Density** 1/π with respect to **area** on the closed unit disk (accepting |p|² ≤ 1 + 4ε),
/// 0 outside. u₀ = 0 maps to the origin exactly. It distorts more than [`ConcentricDisk`] (the
/// square's edge u₁ = 0 is a seam), which matters for stratified samples. **Inverse**:
/// u₀ = |p|², u₁ = φ/(2π); within a few ulps away from the seam u₁ ≈ 0 and the origin.
///
/// ```
/// use mc_hemisphere::{PolarDisk, Sampler};
/// use mc_core::glam::DVec2;
///
/// let p = PolarDisk.sample([0.25f64, 0.0]);
/// assert_eq!(p, DVec2::new(0.5, 0.0));
/// assert_eq!(PolarDisk.sample([0.0f64, 0.3]), DVec2::ZERO);
/// assert_eq!(PolarDisk.invert(p), [0.25, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PolarDisk;

impl<F: Float> Sampler<F> for PolarDisk {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        let r = kernels::sqrt(u[0]);
        let (sin_phi, cos_phi) = kernels::sin_cos_turns(u[1]);
        F::Vec2::new(r * cos_phi, r * sin_phi)
    }

    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        disk_pdf(p.x(), p.y())
    }

    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        let r2 = p.x() * p.x() + p.y() * p.y();
        [
            clamp_uniform(r2),
            clamp_uniform(phi_xy(p.x(), p.y()) * F::INV_TWO_PI),
        ]
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec2, F) {
        mc_core::debug_assert_canonical!(u);
        (self.sample(u), F::INV_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for PolarDisk {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}
