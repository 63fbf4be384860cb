//! `mc-distributed`: a Monte Carlo estimate with its chunks (or RQMC replicates) spread over
//! MPI ranks, bit-identical to the one-process estimate. Run it under `mpirun -n RANKS`; see
//! the crate's README and `--help`.
//!
//! Exit codes: 0 success, 1 a failed `--check` or a failed run, 2 a bad command line.
#![forbid(unsafe_code)]

use std::process::ExitCode;
use std::time::Instant;

use mc_distributed::check::{Fingerprint, cases, ranks_text, run_case};
use mc_distributed::cli::{Command, USAGE, parse};
use mc_distributed::problem::EXACT;
use mc_distributed::{DistributedError, distributed_mc, distributed_rqmc};
use mc_estimate::Estimate;
use mpi::traits::{Communicator, CommunicatorCollectives};

fn main() -> ExitCode {
    let Some(universe) = mpi::initialize() else {
        eprintln!("mc-distributed: MPI could not be initialized");
        return ExitCode::from(1);
    };
    let code = run(&universe.world());
    // Dropping the universe calls MPI_Finalize on every rank before the exit code is returned.
    drop(universe);
    code
}

fn run<C: Communicator>(world: &C) -> ExitCode {
    let is_root = world.rank() == 0;
    let command = match parse(std::env::args().skip(1)) {
        Ok(command) => command,
        Err(error) => {
            if is_root {
                eprintln!("mc-distributed: {error}\n{USAGE}");
            }
            return ExitCode::from(2);
        }
    };
    let outcome = match command {
        Command::Help => {
            if is_root {
                println!("{USAGE}");
            }
            Ok(true)
        }
        Command::Mc(problem) => {
            world.barrier();
            let start = Instant::now();
            distributed_mc(world, &problem).map(|total| {
                if let Some(total) = total {
                    let seconds = start.elapsed().as_secs_f64();
                    println!(
                        "plain MC of ∫_[0,1]⁴ exp(−|x|²) dx (exact {EXACT}): {} samples in {} chunks of {}, seed {}, on {} (chunk c on rank c mod {})",
                        problem.samples,
                        problem.chunks(),
                        problem.chunk_size,
                        problem.seed,
                        ranks_text(world.size() as u64),
                        world.size()
                    );
                    report(&total.to_estimate(), None, seconds);
                }
                true
            })
        }
        Command::Rqmc(problem) => {
            world.barrier();
            let start = Instant::now();
            distributed_rqmc(world, &problem).map(|result| {
                if let Some(result) = result {
                    let seconds = start.elapsed().as_secs_f64();
                    println!(
                        "RQMC of ∫_[0,1]⁴ exp(−|x|²) dx (exact {EXACT}): {} Owen-scrambled Sobol replicates of {} points, seed {}, on {} (replicate r on rank r mod {})",
                        problem.replicates,
                        problem.points,
                        problem.seed,
                        ranks_text(world.size() as u64),
                        world.size()
                    );
                    report(&result.estimate, Some(result.skewness), seconds);
                }
                true
            })
        }
        Command::Check => check(world),
    };
    match outcome {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(error) => {
            eprintln!("mc-distributed (rank {}): {error}", world.rank());
            ExitCode::from(1)
        }
    }
}

/// Prints an estimate, its 95% interval, its bits and the wall time (rank 0).
fn report(estimate: &Estimate, skewness: Option<f64>, seconds: f64) {
    match estimate.confidence_interval(0.95) {
        Ok(interval) => println!(
            "estimate {estimate}, interval [{}, {}]",
            interval.lower, interval.upper
        ),
        Err(error) => println!("estimate {estimate} (no interval: {error})"),
    }
    if let Some(skewness) = skewness {
        println!("replicate means' skewness {skewness:.3}");
    }
    println!(
        "bits: {} (the same for every number of ranks)",
        Fingerprint::new(estimate, skewness)
    );
    println!("wall time {seconds:.3} s");
}

/// Runs every case of the check; on rank 0 prints one line per case and a summary, and
/// returns whether all passed (other ranks return true).
fn check<C: Communicator>(world: &C) -> Result<bool, DistributedError> {
    let (mut passed, mut failed) = (0, 0);
    for case in cases() {
        if let Some(verdict) = run_case(world, &case)? {
            println!("{}", verdict.line);
            if verdict.passed {
                passed += 1;
            } else {
                failed += 1;
            }
        }
    }
    if world.rank() == 0 {
        println!(
            "bit-identity check on {}: {passed} passed, {failed} failed",
            ranks_text(world.size() as u64)
        );
    }
    Ok(failed == 0)
}
