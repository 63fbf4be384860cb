//! The binary's command line.
//!
//! ```text
//! mc-distributed [--samples N] [--chunk-size N] [--seed S]     plain MC (the default)
//! mc-distributed --rqmc [--replicates R] [--points N] [--seed S]
//! mc-distributed --check                                      the bit-identity self-check
//! ```
//!
//! Counts are decimal integers, with optional `_` separators, or `AeB` for A·10ᴮ (`1e8`).

use core::fmt;

use crate::problem::{McProblem, RqmcProblem};

/// The default seed.
pub const DEFAULT_SEED: u64 = 2026;
/// The default number of plain MC samples, 10⁸ (a few seconds on one core).
pub const DEFAULT_SAMPLES: u64 = 100_000_000;
/// The default chunk size, 2¹⁶.
pub const DEFAULT_CHUNK_SIZE: u64 = 1 << 16;
/// The default number of RQMC replicates.
pub const DEFAULT_REPLICATES: u64 = 32;
/// The default number of points per replicate, 2²⁰.
pub const DEFAULT_POINTS: u64 = 1 << 20;

/// The usage text, printed by `--help` and after a usage error.
pub const USAGE: &str = "\
usage: mpirun -n RANKS mc-distributed [--samples N] [--chunk-size N] [--seed S]
       mpirun -n RANKS mc-distributed --rqmc [--replicates R] [--points N] [--seed S]
       mpirun -n RANKS mc-distributed --check
Estimates the integral of exp(-|x|^2) over [0,1]^4 with its chunks (or RQMC replicates)
spread over the MPI ranks (chunk c on rank c mod RANKS); rank 0 prints the estimate, its 95%
interval and the bits of mean and variance, which are the same for every number of ranks.
--check runs small problems both ways and exits 1 if any bit differs from the one-process
estimate. Counts: integers such as 65536, 1_000_000 or 1e8.";

/// What the binary was asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// Plain Monte Carlo.
    Mc(McProblem),
    /// Randomized QMC.
    Rqmc(RqmcProblem),
    /// The self-check.
    Check,
    /// Print the usage.
    Help,
}

/// A command line the binary cannot run (exit code 2).
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum UsageError {
    /// An argument that is not an option of the binary.
    UnknownArgument {
        /// The argument.
        argument: String,
    },
    /// An option that needs a value came last.
    MissingValue {
        /// The option.
        option: &'static str,
    },
    /// A value that is not a count.
    InvalidNumber {
        /// The option.
        option: &'static str,
        /// The value given.
        value: String,
    },
    /// A count that must be at least 1 was 0.
    Zero {
        /// The option.
        option: &'static str,
    },
    /// More points per replicate than the Sobol sequence has.
    TooManyPoints {
        /// The count given.
        points: u64,
    },
    /// An option given twice.
    Repeated {
        /// The option.
        option: &'static str,
    },
    /// An option that does not apply to the chosen mode.
    NotForMode {
        /// The option.
        option: &'static str,
        /// The mode ("plain MC", "--rqmc" or "--check").
        mode: &'static str,
    },
}

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownArgument { argument } => write!(f, "unknown argument `{argument}`"),
            Self::MissingValue { option } => write!(f, "`{option}` needs a value"),
            Self::InvalidNumber { option, value } => write!(
                f,
                "`{option}` = `{value}`: must be a whole number below 2⁶⁴ (65536, 1_000_000, 1e8)"
            ),
            Self::Zero { option } => write!(f, "`{option}` = 0: must be at least 1"),
            Self::TooManyPoints { points } => write!(
                f,
                "`--points` = {points}: must be at most {} (the Sobol sequence's points)",
                mc_qmc::SOBOL_POINTS
            ),
            Self::Repeated { option } => write!(f, "`{option}` given twice"),
            Self::NotForMode { option, mode } => {
                write!(f, "`{option}` does not apply to {mode}")
            }
        }
    }
}

impl std::error::Error for UsageError {}

/// Reads a count: decimal digits with optional `_` separators, or `AeB` = A·10ᴮ.
pub fn parse_count(option: &'static str, value: &str) -> Result<u64, UsageError> {
    let invalid = || UsageError::InvalidNumber {
        option,
        value: value.to_owned(),
    };
    let digits = |text: &str| -> Result<u64, UsageError> {
        let cleaned: String = text.chars().filter(|&c| c != '_').collect();
        if cleaned.is_empty() || !cleaned.chars().all(|c| c.is_ascii_digit()) {
            return Err(invalid());
        }
        cleaned.parse::<u64>().map_err(|_| invalid())
    };
    match value.split_once(['e', 'E']) {
        Some((mantissa, exponent)) => {
            let exponent = u32::try_from(digits(exponent)?).map_err(|_| invalid())?;
            10u64
                .checked_pow(exponent)
                .and_then(|power| digits(mantissa).ok()?.checked_mul(power))
                .ok_or_else(invalid)
        }
        None => digits(value),
    }
}

/// Parses the arguments after the program name.
///
/// ```
/// use mc_distributed::cli::{Command, UsageError, parse};
/// let Command::Mc(problem) = parse(["--samples", "1e6", "--chunk-size", "4096"]).unwrap() else {
///     panic!()
/// };
/// assert_eq!((problem.samples, problem.chunk_size), (1_000_000, 4096));
/// assert_eq!(parse(["--chunk-size", "0"]), Err(UsageError::Zero { option: "--chunk-size" }));
/// ```
pub fn parse<I, S>(arguments: I) -> Result<Command, UsageError>
where
    I: IntoIterator<Item = S>,
    S: AsRef<str>,
{
    const OPTIONS: [&str; 5] = [
        "--samples",
        "--chunk-size",
        "--replicates",
        "--points",
        "--seed",
    ];
    let mut values: [Option<u64>; 5] = [None; 5];
    let (mut rqmc, mut check, mut help) = (false, false, false);
    let mut arguments = arguments.into_iter();
    while let Some(argument) = arguments.next() {
        let argument = argument.as_ref();
        let (name, inline) = match argument.split_once('=') {
            Some((name, value)) if name.starts_with("--") => (name, Some(value.to_owned())),
            _ => (argument, None),
        };
        let flag = match name {
            "--rqmc" => Some((&mut rqmc, "--rqmc")),
            "--check" => Some((&mut check, "--check")),
            "--help" | "-h" => Some((&mut help, "--help")),
            _ => None,
        };
        if let Some((seen, option)) = flag {
            if inline.is_some() {
                return Err(UsageError::UnknownArgument {
                    argument: argument.to_owned(),
                });
            }
            if *seen {
                return Err(UsageError::Repeated { option });
            }
            *seen = true;
            continue;
        }
        let Some(index) = OPTIONS.iter().position(|&option| option == name) else {
            return Err(UsageError::UnknownArgument {
                argument: argument.to_owned(),
            });
        };
        let option = OPTIONS[index];
        let value = match inline {
            Some(value) => value,
            None => arguments
                .next()
                .map(|value| value.as_ref().to_owned())
                .ok_or(UsageError::MissingValue { option })?,
        };
        if values[index].is_some() {
            return Err(UsageError::Repeated { option });
        }
        values[index] = Some(parse_count(option, &value)?);
    }
    if help {
        return Ok(Command::Help);
    }
    let [samples, chunk_size, replicates, points, seed] = values;
    let given = |mode: &'static str, allowed: &[usize]| -> Result<(), UsageError> {
        match (0..OPTIONS.len()).find(|index| values[*index].is_some() && !allowed.contains(index))
        {
            Some(index) => Err(UsageError::NotForMode {
                option: OPTIONS[index],
                mode,
            }),
            None => Ok(()),
        }
    };
    let seed = seed.unwrap_or(DEFAULT_SEED);
    if check {
        if rqmc {
            return Err(UsageError::NotForMode {
                option: "--rqmc",
                mode: "--check",
            });
        }
        given("--check", &[])?;
        return Ok(Command::Check);
    }
    if rqmc {
        given("--rqmc", &[2, 3, 4])?;
        let points = points.unwrap_or(DEFAULT_POINTS);
        if points > mc_qmc::SOBOL_POINTS {
            return Err(UsageError::TooManyPoints { points });
        }
        return Ok(Command::Rqmc(RqmcProblem {
            replicates: replicates.unwrap_or(DEFAULT_REPLICATES),
            points,
            seed,
        }));
    }
    given("plain MC", &[0, 1, 4])?;
    let chunk_size = chunk_size.unwrap_or(DEFAULT_CHUNK_SIZE);
    if chunk_size == 0 {
        return Err(UsageError::Zero {
            option: "--chunk-size",
        });
    }
    Ok(Command::Mc(McProblem {
        samples: samples.unwrap_or(DEFAULT_SAMPLES),
        chunk_size,
        seed,
    }))
}
