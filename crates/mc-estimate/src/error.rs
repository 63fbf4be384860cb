use core::fmt;

/// Everything a caller can get wrong when setting up an estimator or a light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum EstimateError {
    /// A domain bound is NaN or infinite: dimension `dimension`, bounds `lower`, `upper`.
    NonFiniteDomain {
        /// The offending dimension (0 for an interval).
        dimension: usize,
    },
    /// `lower > upper` in dimension `dimension`.
    InvertedDomain {
        /// The offending dimension (0 for an interval).
        dimension: usize,
    },
    /// An estimate of zero samples, strata, replicates or batch size was asked for.
    ZeroCount {
        /// What was zero.
        what: &'static str,
    },
    /// Stratified variance needs at least two samples per stratum.
    TooFewSamplesPerStratum,
    /// A confidence level outside (0, 1), or NaN.
    InvalidConfidenceLevel,
    /// A tolerance that is negative or NaN, or both tolerances zero.
    InvalidTolerance,
    /// A control variate's known mean is not finite.
    NonFiniteControlMean,
    /// A sphere light's direction or size is invalid: the direction not unit length, or
    /// `sin_squared_angular_radius` (sin² of the angular radius) outside (0, 1], or NaN.
    InvalidLight,
    /// A light's radiance is negative, NaN or infinite. Valid: finite and ≥ 0.
    InvalidRadiance {
        /// The value given (for an environment map, the first offending pixel's).
        radiance: f64,
    },
    /// A light's scalar parameter is out of range: `name` says which, `value` what was given.
    /// Valid: a disk radius finite and > 0 with a finite area density 1/(πr²); a centre, normal
    /// or direction finite, and a normal nonzero.
    InvalidLightParameter {
        /// Which parameter ("radius", "centre", "normal").
        name: &'static str,
        /// The value given (a vector's first non-finite coordinate, or its length).
        value: f64,
    },
    /// A light's geometry was refused by its mc-hemisphere warp (degenerate triangle,
    /// non-orthogonal rectangle edges, shading point on the light's plane, …); the warp's error
    /// carries the offending value.
    LightGeometry {
        /// The warp's error.
        error: mc_hemisphere::WarpError,
    },
    /// The shading point is on the plane of a disk light (distance `distance`), where the
    /// light has no solid angle. Valid: a nonzero distance.
    PointOnLightPlane {
        /// The signed distance to the plane, as computed.
        distance: f64,
    },
    /// The shading point is inside or on a sphere light (distance to the centre `distance`,
    /// radius `radius`). Valid: distance > radius.
    InsideSphereLight {
        /// The distance from the shading point to the centre.
        distance: f64,
        /// The sphere's radius.
        radius: f64,
    },
    /// An environment map's table was refused (wrong length, all black, …).
    #[cfg(feature = "alloc")]
    EnvironmentTable {
        /// The table's error.
        error: mc_inversion::InversionError,
    },
    /// A one-sample MIS selection probability is negative, NaN or infinite. Valid: finite, ≥ 0.
    InvalidSelectionProbability {
        /// The strategy's index.
        index: usize,
        /// The value given.
        probability: f64,
    },
    /// Terms of an adaptive run were NaN or ±∞ under the default
    /// [`crate::NonFinitePolicy::Reject`]: the run stops at the first look that sees one
    /// rather than report convergence. Choose [`crate::NonFinitePolicy::CountAsZero`] or
    /// [`crate::NonFinitePolicy::Skip`] in [`crate::StoppingRule::non_finite`] to accept them.
    NonFiniteTerms {
        /// How many terms were non-finite when the run stopped.
        count: u64,
        /// How many terms had been evaluated by then.
        evaluated: u64,
    },
    /// One-sample MIS selection probabilities that do not sum to 1. Valid: within 10⁻⁵ of 1.
    SelectionProbabilitiesSum {
        /// Their sum.
        sum: f64,
    },
}

impl fmt::Display for EstimateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteDomain { dimension } => {
                write!(
                    f,
                    "domain bound in dimension {dimension} is NaN or infinite"
                )
            }
            Self::InvertedDomain { dimension } => {
                write!(
                    f,
                    "domain is inverted (lower > upper) in dimension {dimension}"
                )
            }
            Self::ZeroCount { what } => write!(f, "the number of {what} must be at least 1"),
            Self::TooFewSamplesPerStratum => {
                write!(
                    f,
                    "stratified error estimates need at least 2 samples per stratum"
                )
            }
            Self::InvalidConfidenceLevel => write!(f, "confidence level must lie in (0, 1)"),
            Self::InvalidTolerance => write!(
                f,
                "tolerances must be non-negative and not both zero (and not NaN)"
            ),
            Self::NonFiniteControlMean => write!(f, "the control variate's mean must be finite"),
            Self::InvalidLight => write!(
                f,
                "a sphere light's direction must be unit length (to 1e-3) and `sin_squared_angular_radius` in (0, 1] (sin² of an angular radius in (0°, 90°])"
            ),
            Self::InvalidRadiance { radiance } => {
                write!(f, "radiance {radiance} must be finite and >= 0")
            }
            Self::InvalidLightParameter { name, value } => write!(
                f,
                "light parameter {name} = {value} is out of range (finite; a radius > 0, a nonzero normal)"
            ),
            Self::LightGeometry { error } => write!(f, "invalid light geometry: {error}"),
            Self::PointOnLightPlane { distance } => write!(
                f,
                "the shading point is on the light's plane (distance {distance:e}); it must be off it"
            ),
            Self::InsideSphereLight { distance, radius } => write!(
                f,
                "the shading point is inside the sphere light (distance {distance} <= radius {radius})"
            ),
            #[cfg(feature = "alloc")]
            Self::EnvironmentTable { error } => write!(f, "invalid environment map: {error}"),
            Self::InvalidSelectionProbability { index, probability } => write!(
                f,
                "selection probability {index} = {probability} must be finite and >= 0"
            ),
            Self::NonFiniteTerms { count, evaluated } => write!(
                f,
                "{count} of {evaluated} terms were NaN or infinite; choose a non-finite policy (count as zero, or skip) to accept them"
            ),
            Self::SelectionProbabilitiesSum { sum } => write!(
                f,
                "selection probabilities sum to {sum}; they must sum to 1 (within 1e-5)"
            ),
        }
    }
}

impl core::error::Error for EstimateError {}
