//! The one error type of the crate.

use core::fmt;

/// Everything a caller can get wrong when building a sampler. Every constructor returns
/// `Result<_, InversionError>`; no constructor panics or silently repairs its input.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum InversionError {
    /// The table has no entries: its length, or one of its dimensions, is 0. (An empty table
    /// has no value to carry.)
    EmptyTable,
    /// The table has fewer entries than the sampler needs (a piecewise-linear density needs
    /// two nodes).
    TooFewEntries {
        /// The smallest accepted length.
        minimum: usize,
        /// The length given.
        found: usize,
    },
    /// An entry is negative, NaN or infinite.
    InvalidEntry {
        /// Where it is (row-major for 2D tables).
        index: usize,
        /// What it is, widened to f64.
        value: f64,
    },
    /// Every entry is zero (or, for [`crate::Linear`], both end values are zero; for
    /// [`crate::Bilinear`], all four corners): there is nothing to normalize. At least one
    /// entry must be > 0.
    AllZero {
        /// How many entries there were, all zero (2 for [`crate::Linear`], 4 for
        /// [`crate::Bilinear`], the pixel count for an environment image).
        entries: usize,
    },
    /// The entries are finite but their sum overflows f64: the sum must be at most
    /// `f64::MAX`, so the entries need rescaling.
    SumOverflow {
        /// How many entries were summed: the table's length (one slice's for a conditional
        /// table); for a [`crate::WeightedReservoir`], the weights offered so far including
        /// the one that overflowed, or both reservoirs' counts for a merge.
        entries: u64,
    },
    /// The table's integral (bin size × Σ entries) underflows to 0 or overflows f64, so
    /// `integral()` could not report it, though the normalized density may be fine.
    IntegralNotRepresentable {
        /// The integral as computed in f64: 0 or +∞.
        integral: f64,
    },
    /// A size computation (`width × height`, table lengths) exceeds what the sampler can
    /// index: `usize::MAX`, or `u32::MAX` for the tables that store bin indices in 32 bits.
    SizeOverflow {
        /// The size asked for, exactly (u128 holds any product of two `usize`): the first
        /// product or sum that went over `limit` — `width × height`, `columns × rows`, the
        /// number of slices of a conditional table (the product of its parameter axes'
        /// lengths, as far as it got), or the length of a table indexed in 32 bits.
        requested: u128,
        /// The largest size accepted: `usize::MAX`, or `u32::MAX`.
        limit: usize,
    },
    /// A 2D table's length is not `width × height`.
    LengthMismatch {
        /// `width × height`.
        expected: usize,
        /// The slice's length.
        found: usize,
    },
    /// The domain `[min, max]` has a non-finite end, is inverted or empty (`min ≥ max`),
    /// its width overflows, or it is so narrow that the density overflows the float type.
    InvalidDomain {
        /// The lower end, widened to f64.
        min: f64,
        /// The upper end, widened to f64.
        max: f64,
    },
    /// A bin or segment with positive mass is narrower than the float type can resolve over
    /// this domain (no representable value falls inside it), so `pdf` could never see it.
    UnrepresentableBin {
        /// The bin (or segment, or row-major cell) index.
        index: usize,
    },
    /// A scalar parameter (a rate, a radius, an end value) is NaN, infinite or out of range,
    /// or makes the largest sample overflow.
    InvalidParameter {
        /// The parameter's name, as in the constructor's signature (`"rate"`, `"max"`, …).
        name: &'static str,
        /// Its value, widened to f64.
        value: f64,
        /// What a valid value is ("must be finite and > 0").
        requirement: &'static str,
    },
    /// An irregular table's positions and values differ in length (one value per position).
    NodeCountMismatch {
        /// The number of positions.
        positions: usize,
        /// The number of values.
        values: usize,
    },
    /// A node position is NaN or infinite.
    InvalidPosition {
        /// Which position.
        index: usize,
        /// What it is, widened to f64.
        value: f64,
    },
    /// A node position is not above the one before it: positions must strictly increase.
    PositionsNotIncreasing {
        /// Which position.
        index: usize,
        /// The position before it, widened to f64.
        previous: f64,
        /// This position, widened to f64.
        value: f64,
    },
    /// A conditional parameter's tabulated value is NaN or infinite, or not above the one
    /// before it: each axis's values must be finite and strictly increasing.
    InvalidConditionalParameter {
        /// Which parameter axis.
        axis: usize,
        /// Which value on it.
        index: usize,
        /// The value, widened to f64.
        value: f64,
    },
    /// Every entry of one slice of a conditional table is zero: that slice has no density.
    ZeroSlice {
        /// The slice (slice-major index).
        slice: usize,
    },
    /// A reservoir was offered a negative, NaN or infinite weight.
    InvalidWeight {
        /// The item's position in the stream (the number of items offered before it).
        index: u64,
        /// The weight, widened to f64.
        value: f64,
    },
}

impl fmt::Display for InversionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::EmptyTable => {
                f.write_str("the table is empty: each length and dimension must be ≥ 1")
            }
            Self::TooFewEntries { minimum, found } => write!(
                f,
                "the table has {}, at least {minimum} are needed",
                Count(found as u64, "entry", "entries")
            ),
            Self::InvalidEntry { index, value } => write!(
                f,
                "table entry {index} is {}: entries must be finite and ≥ 0",
                Readable(value)
            ),
            Self::AllZero { entries: 1 } => f.write_str("the only entry is zero: it must be > 0"),
            Self::AllZero { entries } => {
                write!(
                    f,
                    "all {entries} entries are zero: at least one must be > 0"
                )
            }
            Self::SumOverflow { entries } => write!(
                f,
                "the sum of {} overflows f64: it must be at most f64::MAX (rescale the entries)",
                Count(entries, "entry", "entries")
            ),
            Self::IntegralNotRepresentable { integral } => write!(
                f,
                "the table's integral (bin size × sum of entries) is {} in f64: rescale the entries or the domain",
                Readable(integral)
            ),
            Self::SizeOverflow { requested, limit } => write!(
                f,
                "a table size of {requested} is over the limit of {limit}"
            ),
            Self::LengthMismatch { expected, found } => write!(
                f,
                "the table has {} but its dimensions need {expected}",
                Count(found as u64, "entry", "entries")
            ),
            Self::InvalidDomain { min, max } => write!(
                f,
                "the domain [{}, {}] must be finite with min < max, and wide enough for the density to be finite",
                Readable(min),
                Readable(max)
            ),
            Self::UnrepresentableBin { index } => write!(
                f,
                "bin {index} has positive mass but no representable value inside it"
            ),
            Self::InvalidParameter {
                name,
                value,
                requirement,
            } => write!(f, "`{name}` = {}: {requirement}", Readable(value)),
            Self::NodeCountMismatch { positions, values } => write!(
                f,
                "{positions} positions but {values} values: there must be one value per position"
            ),
            Self::InvalidPosition { index, value } => {
                write!(
                    f,
                    "position {index} is {}: positions must be finite",
                    Readable(value)
                )
            }
            Self::PositionsNotIncreasing {
                index,
                previous,
                value,
            } => write!(
                f,
                "position {index} is {}, not above the previous {}: positions must strictly increase",
                Readable(value),
                Readable(previous)
            ),
            Self::InvalidConditionalParameter { axis, index, value } => write!(
                f,
                "value {index} of conditional parameter {axis} is {}: each axis's values must be finite and strictly increasing",
                Readable(value)
            ),
            Self::ZeroSlice { slice } => {
                write!(f, "every entry of slice {slice} is zero: it has no density")
            }
            Self::InvalidWeight { index, value } => write!(
                f,
                "item {index} has weight {}: weights must be finite and ≥ 0",
                Readable(value)
            ),
        }
    }
}

impl core::error::Error for InversionError {}

/// A number as a person reads it: `0`, `2.5`, `1e-45` (not `0e0` or 45 zeros), `inf`, `NaN`.
pub(crate) struct Readable(pub(crate) f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// `1 entry`, `2 entries`. In u64, which holds every `usize` and a reservoir's stream count.
struct Count(u64, &'static str, &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Count(n, one, many) = *self;
        write!(f, "{n} {}", if n == 1 { one } else { many })
    }
}

/// The integral h·Σv, or a typed error when f64 cannot hold it.
#[cfg(feature = "alloc")]
pub(crate) fn checked_integral(integral: f64) -> Result<f64, InversionError> {
    if integral > 0.0 && integral.is_finite() {
        Ok(integral)
    } else {
        Err(InversionError::IntegralNotRepresentable { integral })
    }
}
