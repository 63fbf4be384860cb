//! The crate's one error type.

use core::fmt;

use crate::{MAX_KAPPA, UNIT_LENGTH_TOLERANCE};

/// What a caller can get wrong when building a lobe. Offending values are reported widened to
/// f64 (exact for both precisions).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ScatterError {
    /// A microfacet roughness α was NaN or outside the distribution's range in its precision:
    /// [[`MIN_ALPHA`](crate::MIN_ALPHA), [`MAX_ALPHA`](crate::MAX_ALPHA)] = `[1e-8, 1e4]` for
    /// GGX; for Beckmann up to [`BECKMANN_MAX_ALPHA_F64`](crate::BECKMANN_MAX_ALPHA_F64) = `1e3`
    /// in f64 and [`BECKMANN_MAX_ALPHA_F32`](crate::BECKMANN_MAX_ALPHA_F32) = `10` in f32.
    RoughnessOutOfRange {
        /// Which parameter: `"alpha_x"` or `"alpha_y"`.
        axis: &'static str,
        /// The value given.
        alpha: f64,
        /// The smallest value accepted.
        min: f64,
        /// The largest value accepted.
        max: f64,
    },
    /// The incident direction of a visible-normal sampler was not a finite unit vector
    /// (|‖ω‖² − 1| ≤ [`UNIT_LENGTH_TOLERANCE`]) in the upper hemisphere z ≥ 0.
    InvalidIncidentDirection {
        /// Its x component.
        x: f64,
        /// Its y component.
        y: f64,
        /// Its z component.
        z: f64,
    },
    /// The Henyey–Greenstein asymmetry g was NaN or outside the open interval (−1, 1).
    AsymmetryOutOfRange {
        /// The value given.
        g: f64,
    },
    /// The von Mises–Fisher concentration κ was NaN or outside [0, [`MAX_KAPPA`]] = `[0, 1e10]`.
    ConcentrationOutOfRange {
        /// The value given.
        kappa: f64,
    },
}

impl fmt::Display for ScatterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::RoughnessOutOfRange {
                axis,
                alpha,
                min,
                max,
            } => write!(
                f,
                "microfacet roughness {axis} = {alpha} is not in [{min:e}, {max:e}]"
            ),
            Self::InvalidIncidentDirection { x, y, z } => write!(
                f,
                "incident direction ({x}, {y}, {z}) is not a finite unit vector \
                 (|length^2 - 1| <= {UNIT_LENGTH_TOLERANCE:e}) with z >= 0"
            ),
            Self::AsymmetryOutOfRange { g } => write!(
                f,
                "Henyey-Greenstein asymmetry g = {g} is not in the open interval (-1, 1)"
            ),
            Self::ConcentrationOutOfRange { kappa } => write!(
                f,
                "von Mises-Fisher concentration kappa = {kappa} is not in [0, {MAX_KAPPA:e}]"
            ),
        }
    }
}

impl core::error::Error for ScatterError {}
