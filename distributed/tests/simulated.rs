//! The whole distributed run but the transport (partition, serialization, reassembly, fold),
//! on simulated ranks in one process, against the library's one-process functions: every bit
//! must agree. The same as `--check` under mpirun, without MPI.

use mc_distributed::check::{Case, Fingerprint, Kind, judge, simulate_case};
use mc_distributed::problem::{McProblem, RqmcProblem};
use mc_distributed::{DistributedError, merge, simulate_mc, simulate_rqmc};
use mc_estimate::Accumulator;

fn mc(samples: u64, chunk_size: u64) -> McProblem {
    McProblem {
        samples,
        chunk_size,
        seed: 11,
    }
}

fn rqmc(replicates: u64, points: u64) -> RqmcProblem {
    RqmcProblem {
        replicates,
        points,
        seed: 11,
    }
}

#[test]
fn plain_mc_is_bit_identical_to_estimate_chunked_on_any_number_of_ranks() {
    // Even, uneven (13 chunks, the last short), fewer chunks than ranks, several waves,
    // zero samples.
    for problem in [
        mc(40_000, 1_000),
        mc(12_345, 1_000),
        mc(2_500, 1_000),
        mc(100, 4_096),
        mc(5_000, 1),
        mc(0, 64),
    ] {
        let reference = Fingerprint::new(&problem.reference().unwrap(), None);
        assert_eq!(
            reference,
            Fingerprint::new(&problem.reference_parallel().unwrap(), None)
        );
        for ranks in 1..=5 {
            let distributed =
                Fingerprint::new(&simulate_mc(&problem, ranks).unwrap().to_estimate(), None);
            assert_eq!(distributed, reference, "{problem:?} on {ranks} ranks");
        }
    }
}

#[test]
fn rqmc_is_bit_identical_to_replicated_on_any_number_of_ranks() {
    for problem in [
        rqmc(8, 256),
        rqmc(7, 100),
        rqmc(3, 256),
        rqmc(1, 256),
        rqmc(0, 256),
        rqmc(4, 0),
    ] {
        let reference = problem.reference().unwrap();
        let reference = Fingerprint::new(&reference.estimate, Some(reference.skewness));
        for ranks in 1..=5 {
            let report = simulate_rqmc(&problem, ranks).unwrap();
            let distributed = Fingerprint::new(&report.estimate, Some(report.skewness));
            assert_eq!(distributed, reference, "{problem:?} on {ranks} ranks");
        }
    }
}

#[test]
fn the_checks_cases_pass_simulated_on_two_ranks() {
    // Two of the binary's own cases, cheap enough for a debug build.
    for case in mc_distributed::check::cases()
        .into_iter()
        .filter(|case| matches!(case.name, "mc uneven chunks" | "rqmc uneven replicates"))
    {
        let verdict = simulate_case(&case, 2).unwrap();
        assert!(verdict.passed, "{}", verdict.line);
        assert!(verdict.line.starts_with("ok   "), "{}", verdict.line);
    }
}

#[test]
fn a_per_rank_partial_merge_is_not_bit_identical_and_the_judge_says_so() {
    // The shortcut the fold avoids: each rank merges its own chunks, rank 0 merges the partials.
    // It agrees to rounding but not in every bit, and judge() must catch that.
    let problem = mc(1 << 16, 1 << 10);
    let ranks = 2;
    let partials: Vec<Accumulator> = (0..ranks)
        .map(|rank| {
            let mut partial = Accumulator::new();
            for chunk in mc_distributed::partition::items_of_rank(0..problem.chunks(), ranks, rank)
            {
                partial.merge(&problem.chunk_state(chunk));
            }
            partial
        })
        .collect();
    let mut tree = Accumulator::new();
    for partial in &partials {
        tree.merge(partial);
    }
    let reference = problem.reference().unwrap();
    let tree_estimate = tree.to_estimate();
    assert!((tree_estimate.value - reference.value).abs() <= 1e-15);
    let shortcut = Fingerprint::new(&tree_estimate, None);
    let case = Case {
        name: "shortcut",
        kind: Kind::Mc(problem),
    };
    let verdict = judge(&case, ranks, shortcut).unwrap();
    assert_eq!(
        verdict.passed,
        shortcut == Fingerprint::new(&reference, None)
    );
    assert!(
        !verdict.passed,
        "the partial merge happened to agree: pick another problem"
    );
    assert!(
        verdict.line.starts_with("FAIL shortcut"),
        "{}",
        verdict.line
    );
}

#[test]
fn one_flipped_bit_fails_the_judge() {
    let problem = rqmc(4, 64);
    let reference = problem.reference().unwrap();
    let mut fingerprint = Fingerprint::new(&reference.estimate, Some(reference.skewness));
    let case = Case {
        name: "flipped",
        kind: Kind::Rqmc(problem),
    };
    assert!(judge(&case, 3, fingerprint).unwrap().passed);
    fingerprint.variance_bits ^= 1;
    assert!(!judge(&case, 3, fingerprint).unwrap().passed);
}

#[test]
fn accumulators_survive_the_wire_bit_for_bit() {
    let mut states = vec![Accumulator::new()];
    let mut odd = Accumulator::new();
    for x in [1e300, -1e300, 0.1, f64::NAN, f64::INFINITY, 5e-324, 3.0] {
        odd.push(x);
    }
    states.push(odd);
    states.push(mc(1_000, 1_000).chunk_state(0));
    let decoded = merge::decode(&merge::encode(&states).unwrap(), 0).unwrap();
    assert_eq!(decoded, states);
    for (decoded, state) in decoded.iter().zip(&states) {
        assert_eq!(decoded.mean().to_bits(), state.mean().to_bits());
        assert_eq!(
            decoded.sum_of_squared_deviations().to_bits(),
            state.sum_of_squared_deviations().to_bits()
        );
    }
}

#[test]
fn a_rank_that_sent_the_wrong_count_is_named() {
    let state = Accumulator::new();
    let error = merge::assemble(0..3, vec![vec![state.clone()], vec![], vec![state]]).unwrap_err();
    assert_eq!(
        error,
        DistributedError::WrongCount {
            rank: 1,
            expected: 1,
            received: 0
        }
    );
    assert!(
        merge::decode(b"not json", 2)
            .unwrap_err()
            .to_string()
            .contains("rank 2")
    );
}

#[test]
fn chunks_of_zero_samples_are_a_typed_error() {
    assert_eq!(
        simulate_mc(&mc(10, 0), 2).unwrap_err(),
        DistributedError::ZeroChunkSize
    );
}

#[test]
fn a_waves_bytes_fit_in_mpis_int_counts() {
    // Long floats everywhere (17 significant digits, 3-digit exponents); counts of at most 20
    // digits add at most 60 bytes to what this one holds.
    let mut state = Accumulator::new();
    for x in [
        -1.234_567_890_123_456_7e-300,
        9.876_543_210_987_654e300,
        f64::NAN,
    ] {
        state.push(x);
    }
    state.merge(&mc(1_000, 1_000).chunk_state(0));
    state.push(-2.345_678_901_234_567_8e-301);
    let one = merge::encode(std::slice::from_ref(&state)).unwrap().len();
    let per_item = one + 60;
    assert!(per_item <= 400, "{per_item} bytes per accumulator");
    let wave = mc_distributed::partition::ITEMS_PER_WAVE as usize;
    assert!(wave * per_item <= i32::MAX as usize);
}
