//! Spherical coordinates of unit directions in the local frame (+z is the pole) and conversions
//! of densities between measures.

use mc_core::{Float, Vector3};

/// cos θ of a unit direction: its z component.
///
/// ```
/// use mc_core::glam::Vec3;
/// assert_eq!(mc_hemisphere::cos_theta(Vec3::new(0.6, 0.0, 0.8)), 0.8);
/// ```
#[inline]
pub fn cos_theta<F: Float, V: Vector3<F>>(w: V) -> F {
    w.z()
}

/// sin θ of a unit direction, computed as √(x² + y²) (precise near the poles, where
/// √(1 − z²) cancels) and clamped to `[0, 1]`. NaN propagates.
///
/// ```
/// use mc_core::glam::DVec3;
/// let w = DVec3::new(1e-10, 0.0, 1.0);
/// assert_eq!(mc_hemisphere::sin_theta(w), 1e-10);
/// ```
#[inline]
pub fn sin_theta<F: Float, V: Vector3<F>>(w: V) -> F {
    let s = mc_core::kernels::sqrt(w.x() * w.x() + w.y() * w.y());
    if s > F::ONE { F::ONE } else { s }
}

/// 1 − cos θ of a unit direction, without cancellation near the pole: (x² + y²)/(1 + z) for
/// z > 1/2, 1 − z (exact there) otherwise. In `[0, 2]` for unit directions.
///
/// ```
/// use mc_core::glam::Vec3;
/// let w = Vec3::new(1e-4, 0.0, 1.0); // z rounds to 1 in f32
/// let d = mc_hemisphere::one_minus_cos_theta(w);
/// assert!((d - 5e-9).abs() <= 1e-15);
/// ```
#[inline]
pub fn one_minus_cos_theta<F: Float, V: Vector3<F>>(w: V) -> F {
    let z = w.z();
    if z > F::HALF {
        (w.x() * w.x() + w.y() * w.y()) / (F::ONE + z)
    } else {
        F::ONE - z
    }
}

/// The azimuth atan2(y, x) mapped to `[0, 2π)`: negative angles get 2π added and a result that
/// would round up to `F::TWO_PI` becomes the value just below it. `+0` at (±0, ±0). NaN propagates.
#[inline]
pub(crate) fn phi_xy<F: Float>(x: F, y: F) -> F {
    if x == F::ZERO && y == F::ZERO {
        // atan2(−0, −0) = −π: the pole gets φ = 0 whatever the zeros' signs.
        return F::ZERO;
    }
    let p = y.atan2(x);
    if p < F::ZERO {
        let wrapped = p + F::TWO_PI;
        let below = F::TWO_PI.next_down();
        if wrapped > below { below } else { wrapped }
    } else {
        // Turns −0 into +0.
        p + F::ZERO
    }
}

/// The azimuth φ = atan2(y, x) of a direction, in `[0, 2π)`: an angle just below 0 maps to the
/// largest value below `F::TWO_PI`, never to 2π, and the poles (x = y = ±0) get φ = +0.
///
/// ```
/// use mc_core::glam::DVec3;
/// use core::f64::consts::PI;
/// assert_eq!(mc_hemisphere::phi(DVec3::new(0.0, 1.0, 0.0)), PI / 2.0);
/// assert_eq!(mc_hemisphere::phi(DVec3::new(0.0, -1.0, 0.0)), 1.5 * PI);
/// assert!(mc_hemisphere::phi(DVec3::new(1.0, -1e-300, 0.0)) < 2.0 * PI);
/// ```
#[inline]
pub fn phi<F: Float, V: Vector3<F>>(w: V) -> F {
    phi_xy(w.x(), w.y())
}

#[inline]
fn clamp_signed_unit<F: Float>(x: F) -> F {
    if x < -F::ONE {
        -F::ONE
    } else if x > F::ONE {
        F::ONE
    } else {
        x
    }
}

/// The direction (sin θ cos φ, sin θ sin φ, cos θ); sin θ and cos θ are clamped to `[−1, 1]`.
///
/// ```
/// use mc_core::glam::DVec3;
/// let w: DVec3 = mc_hemisphere::spherical_direction(1.0, 0.0, 0.0);
/// assert_eq!(w, DVec3::new(1.0, 0.0, 0.0));
/// ```
#[inline]
pub fn spherical_direction<F: Float>(sin_theta: F, cos_theta: F, phi: F) -> F::Vec3 {
    let s = clamp_signed_unit(sin_theta);
    let (sin_phi, cos_phi) = phi.sin_cos();
    F::Vec3::new(s * cos_phi, s * sin_phi, clamp_signed_unit(cos_theta))
}

/// A density with respect to solid angle at the receiver, converted to area measure on the
/// emitter: p_A = p_ω · |cos θ'| / r², where θ' is the angle between the emitter's normal and
/// the connecting direction and r² the squared distance.
///
/// ```
/// let p_area = mc_hemisphere::solid_angle_to_area_pdf(2.0f64, -0.5, 4.0);
/// assert_eq!(p_area, 0.25);
/// ```
#[inline]
pub fn solid_angle_to_area_pdf<F: Float>(
    pdf_solid_angle: F,
    cos_theta_emitter: F,
    distance_squared: F,
) -> F {
    pdf_solid_angle * cos_theta_emitter.abs() / distance_squared
}

/// A density with respect to area on the emitter, converted to solid angle at the receiver:
/// p_ω = p_A · r² / |cos θ'|. A zero density stays 0; a positive density seen exactly edge-on
/// (cos θ' = 0) is +∞, the true limit.
///
/// ```
/// assert_eq!(mc_hemisphere::area_to_solid_angle_pdf(0.25f32, 0.5, 4.0), 2.0);
/// assert_eq!(mc_hemisphere::area_to_solid_angle_pdf(0.0f32, 0.0, 4.0), 0.0);
/// ```
#[inline]
pub fn area_to_solid_angle_pdf<F: Float>(
    pdf_area: F,
    cos_theta_emitter: F,
    distance_squared: F,
) -> F {
    if pdf_area == F::ZERO {
        F::ZERO
    } else {
        pdf_area * distance_squared / cos_theta_emitter.abs()
    }
}

/// A density over the unit disk (area) lifted to the hemisphere by z = √(1 − x² − y²)
/// (Malley's projection): p_ω = p_A · cos θ, since dA = cos θ dω. 0 for cos θ < 0.
///
/// ```
/// use core::f64::consts::FRAC_1_PI;
/// // The uniform disk becomes the cosine-weighted hemisphere.
/// assert_eq!(mc_hemisphere::disk_to_hemisphere_pdf(FRAC_1_PI, 0.5), 0.5 * FRAC_1_PI);
/// ```
#[inline]
pub fn disk_to_hemisphere_pdf<F: Float>(pdf_area: F, cos_theta: F) -> F {
    if cos_theta < F::ZERO {
        F::ZERO
    } else {
        pdf_area * cos_theta
    }
}

/// The inverse of [`disk_to_hemisphere_pdf`]: p_A = p_ω / cos θ. A zero density stays 0; a
/// positive one at cos θ ≤ 0 is +∞ (the projection's Jacobian is singular at the horizon).
///
/// ```
/// use core::f64::consts::FRAC_1_PI;
/// assert_eq!(mc_hemisphere::hemisphere_to_disk_pdf(0.5 * FRAC_1_PI, 0.5), FRAC_1_PI);
/// ```
#[inline]
pub fn hemisphere_to_disk_pdf<F: Float>(pdf_solid_angle: F, cos_theta: F) -> F {
    if pdf_solid_angle == F::ZERO {
        F::ZERO
    } else if cos_theta <= F::ZERO {
        F::infinity()
    } else {
        pdf_solid_angle / cos_theta
    }
}
