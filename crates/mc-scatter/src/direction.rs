//! Small shared pieces: directions from 1 − cos θ, azimuth uniforms, clamps, input checks.

use mc_core::{Float, Vector3, kernels, safe_sqrt};

use crate::{ScatterError, UNIT_LENGTH_TOLERANCE};

/// Clamps a computed uniform into `[0, ONE_MINUS_EPSILON]`; NaN propagates.
#[inline]
pub(crate) fn clamp_uniform<F: Float>(x: F) -> F {
    if x < F::ZERO {
        F::ZERO
    } else {
        x.clamp_below_one()
    }
}

/// The direction around +z with 1 − cos θ = `d` (clamped to `[0, 2]`) and azimuth 2πt:
/// sin θ = √(d(2 − d)), so no √(1 − cos²θ) cancellation near either pole; (sin, cos) of 2πt by
/// [`kernels::sin_cos_turns`].
#[inline]
pub(crate) fn direction_from_one_minus_cos<F: Float>(d: F, t: F) -> F::Vec3 {
    let d = if d < F::ZERO {
        F::ZERO
    } else if d > F::TWO {
        F::TWO
    } else {
        d
    };
    let sin_theta = safe_sqrt(d * (F::TWO - d));
    let (sin_phi, cos_phi) = kernels::sin_cos_turns(t);
    F::Vec3::new(sin_theta * cos_phi, sin_theta * sin_phi, F::ONE - d)
}

/// 1 + cos θ of a unit direction without cancellation near −z: (x² + y²)/(1 − z) for
/// z < −1/2, 1 + z (exact there) otherwise.
#[inline]
pub(crate) fn one_plus_cos_theta<F: Float>(w: F::Vec3) -> F {
    let z = w.z();
    if z < -F::HALF {
        (w.x() * w.x() + w.y() * w.y()) / (F::ONE - z)
    } else {
        F::ONE + z
    }
}

/// u₁ of a direction: φ/(2π), in `[0, 1)`.
#[inline]
pub(crate) fn azimuth_uniform<F: Float>(w: F::Vec3) -> F {
    clamp_uniform(mc_hemisphere::phi(w) * F::INV_TWO_PI)
}

/// Checks an incident direction: finite, unit within the tolerance, z ≥ 0.
pub(crate) fn check_incident<F: Float>(wo: F::Vec3) -> Result<(), ScatterError> {
    let (x, y, z) = (wo.x().into_f64(), wo.y().into_f64(), wo.z().into_f64());
    let length_squared = x * x + y * y + z * z;
    if x.is_finite()
        && y.is_finite()
        && z >= 0.0
        && (length_squared - 1.0).abs() <= UNIT_LENGTH_TOLERANCE
    {
        Ok(())
    } else {
        Err(ScatterError::InvalidIncidentDirection { x, y, z })
    }
}

/// Checks one roughness against [`crate::MIN_ALPHA`] and `max` (compared in `F`, so the bounds
/// rounded to `F` are accepted).
pub(crate) fn check_alpha<F: Float>(
    axis: &'static str,
    alpha: F,
    max: f64,
) -> Result<(), ScatterError> {
    if alpha >= F::from_f64(crate::MIN_ALPHA) && alpha <= F::from_f64(max) {
        Ok(())
    } else {
        Err(ScatterError::RoughnessOutOfRange {
            axis,
            alpha: alpha.into_f64(),
            min: crate::MIN_ALPHA,
            max,
        })
    }
}
