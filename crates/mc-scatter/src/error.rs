//! The crate's one error type.

use core::fmt;

use crate::{MAX_ALPHA, MAX_KAPPA, MIN_ALPHA, UNIT_LENGTH_TOLERANCE};

/// What a caller can get wrong when building a lobe. Offending values are reported widened to
/// f64 (exact for both precisions).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ScatterError {
    /// A microfacet roughness α was NaN or outside [`MIN_ALPHA`, `MAX_ALPHA`] = `[1e-8, 1e4]`.
    RoughnessOutOfRange {
        /// Which parameter: `"alpha_x"` or `"alpha_y"`.
        axis: &'static str,
        /// The value given.
        alpha: f64,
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
            Self::RoughnessOutOfRange { axis, alpha } => write!(
                f,
                "microfacet roughness {axis} = {alpha} is not in [{MIN_ALPHA:e}, {MAX_ALPHA:e}]"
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
