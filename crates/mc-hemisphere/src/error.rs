//! The crate's one error type.

use core::fmt;

/// What a caller can get wrong when building a warp. Offending values are reported widened to
/// f64 (exact for both precisions).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WarpError {
    /// `cos θmax` was NaN or outside `[−1, 1]`.
    CosThetaMaxOutOfRange {
        /// The value given.
        cos_theta_max: f64,
    },
    /// The half-angle `θmax` was NaN or outside `[0, π]`.
    HalfAngleOutOfRange {
        /// The value given, in radians.
        theta_max: f64,
    },
    /// `sin²θmax` was NaN or outside `[0, 1]`.
    SinSquaredThetaMaxOutOfRange {
        /// The value given.
        sin_squared_theta_max: f64,
    },
    /// The cone has zero solid angle in this precision (1 − cos θmax is 0, or so small that
    /// the density 1/(2π(1 − cos θmax)) overflows): its distribution is a single direction,
    /// which should be handled as a delta, not sampled.
    EmptyCone {
        /// 1 − cos θmax as computed.
        one_minus_cos_theta_max: f64,
    },
    /// The cosine-power exponent was negative, NaN or infinite.
    InvalidExponent {
        /// The value given.
        exponent: f64,
    },
}

impl fmt::Display for WarpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::CosThetaMaxOutOfRange { cos_theta_max } => {
                write!(f, "cos theta_max = {cos_theta_max} is not in [-1, 1]")
            }
            Self::HalfAngleOutOfRange { theta_max } => {
                write!(
                    f,
                    "cone half-angle theta_max = {theta_max} rad is not in [0, pi]"
                )
            }
            Self::SinSquaredThetaMaxOutOfRange {
                sin_squared_theta_max,
            } => write!(
                f,
                "sin^2 theta_max = {sin_squared_theta_max} is not in [0, 1]"
            ),
            Self::EmptyCone {
                one_minus_cos_theta_max,
            } => write!(
                f,
                "the cone is empty (1 - cos theta_max = {one_minus_cos_theta_max:e}): its density \
                 is a delta and cannot be sampled as a solid-angle density"
            ),
            Self::InvalidExponent { exponent } => write!(
                f,
                "cosine-power exponent {exponent} is not a finite number >= 0"
            ),
        }
    }
}

impl core::error::Error for WarpError {}
