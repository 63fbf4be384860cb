//! The self-check: small problems run over the ranks and, on rank 0, in one process with the
//! library's own functions; every bit of the result must agree.
//!
//! Compared: the f64 bits of the value and of the variance of the mean, the sample count, the
//! degrees of freedom and the count of non-finite terms (and for RQMC the bits of the
//! skewness diagnostic), against `estimate_chunked` and `estimate_parallel` (plain MC) or
//! `replicated_with_diagnostics` (RQMC).

use core::fmt;

use mc_estimate::Estimate;
use mpi::traits::Communicator;

use crate::DistributedError;
use crate::problem::{McProblem, RqmcProblem};

/// What a case runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Plain MC with a chunking.
    Mc(McProblem),
    /// RQMC with a number of replicates.
    Rqmc(RqmcProblem),
}

/// One problem of the check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    /// A short name for the output line.
    pub name: &'static str,
    /// The problem.
    pub kind: Kind,
}

/// The check's problems: even and uneven chunk and replicate counts, fewer items than ranks
/// (a rank with nothing to do at 2 and 4 ranks), several waves, and zero samples.
pub fn cases() -> Vec<Case> {
    let mc = |name, samples, chunk_size| Case {
        name,
        kind: Kind::Mc(McProblem {
            samples,
            chunk_size,
            seed: 7,
        }),
    };
    let rqmc = |name, replicates, points| Case {
        name,
        kind: Kind::Rqmc(RqmcProblem {
            replicates,
            points,
            seed: 7,
        }),
    };
    vec![
        mc("mc even chunks", 1 << 20, 1 << 14),
        mc("mc uneven chunks", 654_321, 100_000),
        mc("mc 3 chunks", 250_000, 100_000),
        mc("mc 1 chunk", 1_000, 4_096),
        mc("mc several waves", 100_003, 10),
        mc("mc 0 samples", 0, 4_096),
        rqmc("rqmc even replicates", 16, 4_096),
        rqmc("rqmc uneven replicates", 7, 1_000),
        rqmc("rqmc 3 replicates", 3, 4_096),
        rqmc("rqmc 1 replicate", 1, 4_096),
    ]
}

/// Everything of an estimate that must agree, as bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fingerprint {
    /// `value.to_bits()`.
    pub value_bits: u64,
    /// `variance_of_mean.to_bits()`.
    pub variance_bits: u64,
    /// The number of terms averaged (samples or replicates).
    pub samples: u64,
    /// The degrees of freedom.
    pub degrees_of_freedom: u64,
    /// The non-finite terms.
    pub non_finite: u64,
    /// For RQMC, the bits of the replicates' skewness.
    pub skewness_bits: Option<u64>,
}

impl Fingerprint {
    /// The fingerprint of an estimate (with the skewness of a replicated one).
    pub fn new(estimate: &Estimate, skewness: Option<f64>) -> Self {
        Self {
            value_bits: estimate.value.to_bits(),
            variance_bits: estimate.variance_of_mean.to_bits(),
            samples: estimate.samples,
            degrees_of_freedom: estimate.degrees_of_freedom,
            non_finite: estimate.non_finite,
            skewness_bits: skewness.map(f64::to_bits),
        }
    }
}

impl fmt::Display for Fingerprint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "value {:#018x}, variance {:#018x}, n {}, dof {}, non-finite {}",
            self.value_bits,
            self.variance_bits,
            self.samples,
            self.degrees_of_freedom,
            self.non_finite
        )?;
        if let Some(bits) = self.skewness_bits {
            write!(f, ", skewness {bits:#018x}")?;
        }
        Ok(())
    }
}

/// The verdict on one case.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Verdict {
    /// Whether every bit agreed.
    pub passed: bool,
    /// The output line: `ok   NAME …` or `FAIL NAME …`.
    pub line: String,
}

/// "1 rank", "4 ranks".
pub fn ranks_text(ranks: u64) -> String {
    if ranks == 1 {
        "1 rank".to_owned()
    } else {
        format!("{ranks} ranks")
    }
}

fn describe(case: &Case, ranks: u64) -> String {
    let on = ranks_text(ranks);
    match case.kind {
        Kind::Mc(problem) => format!(
            "{}: {} samples in {} chunks of {} on {on}",
            case.name,
            problem.samples,
            problem.chunks(),
            problem.chunk_size
        ),
        Kind::Rqmc(problem) => format!(
            "{}: {} replicates of {} Sobol points on {on}",
            case.name, problem.replicates, problem.points
        ),
    }
}

/// Compares a distributed result with the one-process references (computed here).
pub fn judge(
    case: &Case,
    ranks: u64,
    distributed: Fingerprint,
) -> Result<Verdict, DistributedError> {
    let references = match case.kind {
        Kind::Mc(problem) => vec![
            (
                "estimate_chunked",
                Fingerprint::new(&problem.reference()?, None),
            ),
            (
                "estimate_parallel",
                Fingerprint::new(&problem.reference_parallel()?, None),
            ),
        ],
        Kind::Rqmc(problem) => {
            let reference = problem.reference()?;
            vec![(
                "replicated_with_diagnostics",
                Fingerprint::new(&reference.estimate, Some(reference.skewness)),
            )]
        }
    };
    let description = describe(case, ranks);
    let differing: Vec<_> = references
        .iter()
        .filter(|(_, reference)| *reference != distributed)
        .collect();
    if differing.is_empty() {
        let names: Vec<_> = references.iter().map(|(name, _)| *name).collect();
        return Ok(Verdict {
            passed: true,
            line: format!("ok   {description}: {distributed}, = {}", names.join(" = ")),
        });
    }
    let mut line = format!("FAIL {description}: distributed {distributed}");
    for (name, reference) in differing {
        line.push_str(&format!("; {name} {reference}"));
    }
    Ok(Verdict {
        passed: false,
        line,
    })
}

/// Runs `case` over the ranks of `comm` and judges it on rank 0 (`None` elsewhere).
/// Collective: every rank calls it with the same case.
pub fn run_case<C: Communicator>(
    comm: &C,
    case: &Case,
) -> Result<Option<Verdict>, DistributedError> {
    let ranks = comm.size() as u64;
    let distributed = match case.kind {
        Kind::Mc(problem) => crate::distributed_mc(comm, &problem)?
            .map(|total| Fingerprint::new(&total.to_estimate(), None)),
        Kind::Rqmc(problem) => crate::distributed_rqmc(comm, &problem)?
            .map(|report| Fingerprint::new(&report.estimate, Some(report.skewness))),
    };
    distributed
        .map(|fingerprint| judge(case, ranks, fingerprint))
        .transpose()
}

/// [`run_case`] on `ranks` simulated ranks, in one process without MPI.
pub fn simulate_case(case: &Case, ranks: u64) -> Result<Verdict, DistributedError> {
    let distributed = match case.kind {
        Kind::Mc(problem) => {
            Fingerprint::new(&crate::simulate_mc(&problem, ranks)?.to_estimate(), None)
        }
        Kind::Rqmc(problem) => {
            let report = crate::simulate_rqmc(&problem, ranks)?;
            Fingerprint::new(&report.estimate, Some(report.skewness))
        }
    };
    judge(case, ranks, distributed)
}
