//! Clarberg's equal-area map between the square and the sphere.

use mc_core::{Float, Sampler, Vector3, kernels, safe_sqrt};

use crate::clamp_uniform;

/// Clarberg's square → sphere map (the octahedral equal-area map of "Fast Equal-Area Mapping of
/// the (Hemi)Sphere using SIMD", 2008; pbrt-v4's `EqualAreaSquareToSphere`).
///
/// With (a, b) = (2u₀ − 1, 2u₁ − 1) and the signed distance to the diamond |a| + |b| = 1,
/// t = 1 − (|a| + |b|), d = |t|, r = 1 − d:
/// z = sign(t)·(1 − r²), φ = (π/4)·((|b| − |a|)/r + 1) in the quadrant of (a, b),
/// (x, y) = r√(2 − r²)·(cos φ, sin φ).
///
/// The inner diamond goes to the northern hemisphere and the four corner triangles to the
/// southern one; the map is area-preserving (Jacobian 4π) and continuous on the sphere, with
/// the square's edges glued in the octahedral way. Precision: near the equator 1 − r² is
/// computed as d(2 − d) (d is exact there), and φ/(2π) = ((|b| − |a|)/r + 1)/8 goes to
/// [`kernels::sin_cos_turns`], so the angle is never rounded as a multiple of π.
///
/// **Density** 1/(4π) with respect to **solid angle** everywhere. **Inverse** (pbrt's
/// `EqualAreaSphereToSquare`): r = √(1 − |z|) (1 − |z| from x² + y² near the poles),
/// φ' = (2/π)·atan(min(|x|,|y|)/max(|x|,|y|)), mirrored for |x| < |y|, then the southern
/// fold; within about 8ε of the input away from the poles and the square's fold lines.
///
/// ```
/// use mc_hemisphere::{EqualAreaSphere, Sampler};
/// use mc_core::glam::DVec3;
///
/// assert_eq!(EqualAreaSphere.sample([0.5f64, 0.5]), DVec3::Z);
/// assert_eq!(EqualAreaSphere.sample([0.0f64, 0.0]), -DVec3::Z);
/// let w = EqualAreaSphere.sample([0.75f64, 0.5]);
/// assert!((w - DVec3::new(0.4375f64.sqrt(), 0.0, 0.75)).length() <= 1e-15);
/// let pdf: f64 = EqualAreaSphere.pdf(w);
/// assert_eq!(pdf, 0.25 * core::f64::consts::FRAC_1_PI);
/// let u = EqualAreaSphere.invert(w);
/// assert!((u[0] - 0.75).abs() <= 1e-15 && (u[1] - 0.5).abs() <= 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EqualAreaSphere;

#[inline]
fn equal_area_sample<F: Float>(u: [F; 2]) -> F::Vec3 {
    let a = F::TWO * u[0] - F::ONE;
    let b = F::TWO * u[1] - F::ONE;
    let (abs_a, abs_b) = (a.abs(), b.abs());
    let signed_distance = F::ONE - (abs_a + abs_b);
    let d = signed_distance.abs();
    let r = F::ONE - d;
    // 1 − r² = d(2 − d): exact-ish near the equator (small d), and equal to 1 − r² elsewhere.
    let one_minus_r2 = d * (F::TWO - d);
    let z = one_minus_r2.copysign(signed_distance);
    // r = 0 only at the poles (centre and corners of the square), where φ is irrelevant.
    let ratio = if r == F::ZERO {
        F::ZERO
    } else {
        (abs_b - abs_a) / r
    };
    let (sin_phi, cos_phi) = kernels::sin_cos_turns((ratio + F::ONE) * F::from_f64(0.125));
    // r√(2 − r²) = √(r²(2 − r²)) = √((1 − z²)) written without cancellation.
    let sin_theta = r * safe_sqrt(F::TWO - r * r);
    F::Vec3::new(
        (sin_theta * cos_phi).copysign(a),
        (sin_theta * sin_phi).copysign(b),
        z,
    )
}

#[inline]
fn equal_area_invert<F: Float>(w: F::Vec3) -> [F; 2] {
    let (x, y, z) = (w.x().abs(), w.y().abs(), w.z().abs());
    // r² = 1 − |z|, from x² + y² near the poles where 1 − |z| cancels.
    let one_minus_abs_z = if z > F::HALF {
        (x * x + y * y) / (F::ONE + z)
    } else {
        F::ONE - z
    };
    let r = safe_sqrt(one_minus_abs_z);
    let (large, small) = if x >= y { (x, y) } else { (y, x) };
    let t = if large == F::ZERO {
        F::ZERO
    } else {
        small / large
    };
    let mut phi = t.atan() * (F::TWO * F::INV_PI);
    if x < y {
        phi = F::ONE - phi;
    }
    let mut v = phi * r;
    let mut u = r - v;
    if w.z() < F::ZERO {
        // Southern hemisphere: the corner triangles, reached by the diamond's reflection.
        core::mem::swap(&mut u, &mut v);
        u = F::ONE - u;
        v = F::ONE - v;
    }
    let u = u.copysign(w.x());
    let v = v.copysign(w.y());
    [
        clamp_uniform(F::HALF * (u + F::ONE)),
        clamp_uniform(F::HALF * (v + F::ONE)),
    ]
}

impl<F: Float> Sampler<F> for EqualAreaSphere {
    type Uniform = [F; 2];
    type Point = F::Vec3;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        mc_core::debug_assert_canonical!(u);
        equal_area_sample(u)
    }

    #[inline]
    fn pdf(&self, _w: F::Vec3) -> F {
        F::INV_FOUR_PI
    }

    #[inline]
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        equal_area_invert::<F>(w)
    }

    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec3, F) {
        mc_core::debug_assert_canonical!(u);
        (equal_area_sample(u), F::INV_FOUR_PI)
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for EqualAreaSphere {
        uniform: [F; 2],
        point: F::Vec3,
        measure: "solid angle",
    }
}
