use core::fmt;

/// Everything a caller can get wrong when setting up an estimator or a light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum EstimateError {
    /// A domain bound is NaN or infinite, or their difference overflows, in dimension
    /// `dimension`. Valid: both bounds finite, `upper − lower` finite.
    NonFiniteDomain {
        /// The offending dimension (0 for an interval).
        dimension: usize,
        /// The lower bound given.
        lower: f64,
        /// The upper bound given.
        upper: f64,
    },
    /// `lower > upper` in dimension `dimension`. Valid: `lower ≤ upper`.
    InvertedDomain {
        /// The offending dimension (0 for an interval).
        dimension: usize,
        /// The lower bound given.
        lower: f64,
        /// The upper bound given.
        upper: f64,
    },
    /// A box's volume Π (upperᵢ − lowerᵢ) overflows f64. Valid: a finite volume.
    VolumeOverflow {
        /// The volume as computed (+∞).
        volume: f64,
    },
    /// An estimate of zero samples, strata, replicates or batch size was asked for.
    ZeroCount {
        /// What was zero.
        what: &'static str,
    },
    /// Stratified variance needs at least two samples per stratum. Valid: ≥ 2.
    TooFewSamplesPerStratum {
        /// The samples per stratum given.
        samples_per_stratum: u64,
    },
    /// A confidence level outside (0, 1), or NaN. Valid: 0 < level < 1.
    InvalidConfidenceLevel {
        /// The level given.
        level: f64,
    },
    /// A tolerance that is negative or NaN, or both tolerances zero. Valid: both ≥ 0, not both 0.
    InvalidTolerance {
        /// The absolute tolerance given.
        absolute: f64,
        /// The relative tolerance given.
        relative: f64,
    },
    /// A control variate's known mean is not finite. Valid: finite.
    NonFiniteControlMean {
        /// The mean given.
        mean: f64,
    },
    /// A light's radiance is negative, NaN or infinite. Valid: finite and ≥ 0.
    InvalidRadiance {
        /// The value given (for an environment map, the first offending pixel's).
        radiance: f64,
    },
    /// A light's parameter is out of range: `name` says which, `value` what was given and
    /// `requirement` what a valid value is.
    InvalidLightParameter {
        /// Which parameter ("radius", "centre", "normal", "direction",
        /// "sin_squared_angular_radius", "area").
        name: &'static str,
        /// The value given (for a vector, its first non-finite coordinate or its length).
        value: f64,
        /// What a valid value is, e.g. "finite and > 0".
        requirement: &'static str,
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
    /// An interval over replicate means was asked of fewer than `minimum` of them.
    /// Valid: at least `minimum` (2 for a bootstrap-t interval).
    TooFewReplicates {
        /// The number of replicate means given.
        replicates: usize,
        /// The fewest that will do.
        minimum: usize,
    },
    /// Too few bootstrap resamples for the level: the (1 − level)/2 tail would hold no
    /// resample. Valid: resamples ≥ `minimum` = ⌈2/(1 − level)⌉ − 1 (39 at 95%).
    TooFewResamples {
        /// The resamples asked for.
        resamples: usize,
        /// The fewest that will do at this level.
        minimum: usize,
    },
    /// Replicate mean `index` is NaN or infinite. Valid: every mean finite.
    NonFiniteReplicateMean {
        /// Which replicate.
        index: usize,
        /// Its mean.
        mean: f64,
    },
}

impl fmt::Display for EstimateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteDomain {
                dimension,
                lower,
                upper,
            } => write!(
                f,
                "domain [{lower}, {upper}] in dimension {dimension}: both bounds and their difference must be finite"
            ),
            Self::InvertedDomain {
                dimension,
                lower,
                upper,
            } => write!(
                f,
                "domain [{lower}, {upper}] in dimension {dimension} is inverted: lower must be <= upper"
            ),
            Self::VolumeOverflow { volume } => {
                write!(f, "the box's volume is {volume}: it must be finite")
            }
            Self::ZeroCount { what } => write!(f, "the number of {what} must be at least 1"),
            Self::TooFewSamplesPerStratum {
                samples_per_stratum,
            } => write!(
                f,
                "`samples_per_stratum` = {samples_per_stratum}: stratified error estimates need at least 2"
            ),
            Self::InvalidConfidenceLevel { level } => {
                write!(f, "confidence level {level}: must lie in (0, 1)")
            }
            Self::InvalidTolerance { absolute, relative } => write!(
                f,
                "tolerances absolute = {absolute}, relative = {relative}: both must be >= 0 (not NaN) and not both 0"
            ),
            Self::NonFiniteControlMean { mean } => {
                write!(f, "the control variate's mean {mean}: must be finite")
            }
            Self::InvalidRadiance { radiance } => {
                write!(f, "radiance {radiance} must be finite and >= 0")
            }
            Self::InvalidLightParameter {
                name,
                value,
                requirement,
            } => write!(
                f,
                "light parameter `{name}` = {value}: must be {requirement}"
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
            Self::TooFewReplicates {
                replicates,
                minimum,
            } => write!(
                f,
                "{replicates} replicate means: the interval needs at least {minimum}"
            ),
            Self::TooFewResamples { resamples, minimum } => write!(
                f,
                "{resamples} bootstrap resamples: this level needs at least {minimum}"
            ),
            Self::NonFiniteReplicateMean { index, mean } => {
                write!(
                    f,
                    "replicate mean {index} is {mean}: every mean must be finite"
                )
            }
        }
    }
}

impl core::error::Error for EstimateError {}
