use core::fmt;

/// Everything a caller can get wrong when setting up an estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// A light or direction parameter is invalid (not unit length, angular radius outside
    /// (0, π/2], or NaN).
    InvalidLight,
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
                "light direction must be unit length and its angular radius in (0, π/2]"
            ),
        }
    }
}

impl core::error::Error for EstimateError {}
