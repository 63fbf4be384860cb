//! The one error type of this crate.

use core::fmt;

/// Everything a caller can get wrong when building or querying a point set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum QmcError {
    /// The dimension is beyond what the point set has (for example beyond the 1024 dimensions
    /// of the Joe–Kuo table).
    DimensionOutOfRange {
        /// The dimension asked for.
        dimension: u32,
        /// The number of dimensions available (valid dimensions are `0..limit`).
        limit: u32,
    },
    /// The sample index is beyond the length of the point set.
    IndexOutOfRange {
        /// The index asked for.
        index: u64,
        /// The number of points (valid indices are `0..limit`).
        limit: u64,
    },
    /// A stratified or Latin hypercube set with zero strata along some axis.
    ZeroStrata,
    /// The product of the strata counts does not fit in `u32`.
    TooManyStrata {
        /// Strata along x.
        x: u32,
        /// Strata along y.
        y: u32,
    },
    /// A radical-inverse base below 2.
    InvalidBase {
        /// The base given.
        base: u32,
    },
    /// A Kronecker sequence asked for 0 dimensions or more than it can store.
    InvalidDimensionCount {
        /// The count given.
        dimensions: u32,
        /// The largest count supported.
        max: u32,
    },
}

impl fmt::Display for QmcError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::DimensionOutOfRange { dimension, limit } => write!(
                f,
                "dimension {dimension} is out of range: this point set has dimensions 0..{limit}"
            ),
            Self::IndexOutOfRange { index, limit } => write!(
                f,
                "sample index {index} is out of range: this point set has indices 0..{limit}"
            ),
            Self::ZeroStrata => {
                f.write_str("a stratified point set needs at least one stratum per axis")
            }
            Self::TooManyStrata { x, y } => {
                write!(f, "{x} × {y} strata do not fit in a u32 sample index")
            }
            Self::InvalidBase { base } => {
                write!(
                    f,
                    "radical-inverse base {base} is invalid: it must be at least 2"
                )
            }
            Self::InvalidDimensionCount { dimensions, max } => write!(
                f,
                "{dimensions} dimensions requested: a Kronecker sequence has 1..={max}"
            ),
        }
    }
}

impl core::error::Error for QmcError {}
