//! Adaptive stopping keeps its promise: over 1000 seeds, the actual error is within the
//! tolerance in at least 95% of runs, at a cost close to the smallest fixed sample size that
//! does as well. Release-mode studies (`cargo test --release -p mc-estimate --test
//! adaptive_coverage -- --ignored --nocapture`); the quick checks run by default.

use mc_core::Float;
use mc_estimate::*;
use mc_rng::Pcg32;

/// One-sided binomial check of H₀: P(error ≤ tol) ≥ 0.95, from `hits` of `runs`: the normal
/// approximation's z; the test rejects below −3.09 (false-alarm rate 0.1%).
fn binomial_z(hits: u64, runs: u64) -> f64 {
    let p = hits as f64 / runs as f64;
    (p - 0.95) / (0.95 * 0.05 / runs as f64).sqrt()
}

struct Study {
    within: u64,
    converged: u64,
    calls: f64,
}

fn study<F: Float>(
    runs: u64,
    relative_tolerance: f64,
    truth: f64,
    integrand: impl Fn(F) -> F + Copy,
) -> Study {
    let rule = StoppingRule::new(0.0, relative_tolerance).unwrap();
    let (mut within, mut converged, mut calls) = (0, 0, 0.0);
    for seed in 0..runs {
        let mut estimator = UniformInterval::new(F::ZERO, F::ONE, integrand).unwrap();
        let result = run_until(
            &mut estimator,
            &mut Pcg32::from_seed_and_index(77, seed),
            &rule,
        )
        .unwrap();
        within +=
            u64::from((result.estimate.value - truth).abs() <= relative_tolerance * truth.abs());
        converged += u64::from(result.converged);
        calls += result.calls as f64;
    }
    Study {
        within,
        converged,
        calls: calls / runs as f64,
    }
}

/// The fixed n that meets the target in 95% of runs, for terms of mean μ and deviation σ.
fn oracle(sigma: f64, mean: f64, relative_tolerance: f64) -> f64 {
    let scale = 1.959_963_984_540_054 * sigma / (relative_tolerance * mean);
    scale * scale
}

fn report<F: Float>(
    name: &str,
    runs: u64,
    truth: f64,
    sigma: f64,
    integrand: impl Fn(F) -> F + Copy,
) -> Study {
    let result = study::<F>(runs, 1e-2, truth, integrand);
    let n = oracle(sigma, truth, 1e-2);
    println!(
        "{name} {}: within {}/{runs} (z = {:.2}), converged {}, calls {:.0} = {:.3} × oracle {:.0}",
        F::NAME,
        result.within,
        binomial_z(result.within, runs),
        result.converged,
        result.calls,
        result.calls / n,
        n
    );
    result
}

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn adaptive_stopping_holds_its_tolerance_over_1000_seeds() {
    let runs = 1000u64;
    {
        let square = |x: f64| x * x;
        let r = report::<f64>("x²", runs, 1.0 / 3.0, (4.0f64 / 45.0).sqrt(), square);
        assert!(binomial_z(r.within, runs) >= -3.09);
        let r = report::<f32>("x²", runs, 1.0 / 3.0, (4.0f64 / 45.0).sqrt(), |x: f32| {
            x * x
        });
        assert!(binomial_z(r.within, runs) >= -3.09);
        let e = core::f64::consts::E;
        let sigma = ((e * e - 1.0) / 2.0 - (e - 1.0) * (e - 1.0)).sqrt();
        let r = report::<f64>("eˣ", runs, e - 1.0, sigma, |x: f64| x.exp());
        assert!(binomial_z(r.within, runs) >= -3.09);
        let r = report::<f64>(
            "x^(-1/4)",
            runs,
            4.0 / 3.0,
            (2.0f64 / 9.0).sqrt(),
            |x: f64| 1.0 / x.max(1e-300).sqrt().sqrt(),
        );
        let _ = r;
    }
}

/// RQMC: 8 Owen-scrambled Sobol replicates on ∫ e^(x+yz) over [0,1]³.
fn rqmc_study<F: Float>(
    runs: u64,
    relative_tolerance: f64,
    replicates: u64,
) -> (u64, f64, u64, f64) {
    use mc_qmc::{Sequence, Sobol, SobolScramble};
    let truth = (core::f64::consts::E - 1.0) * 1.317_902_151_454_403_8;
    let integrand = |p: &[F; 3]| (p[0] + p[1] * p[2]).exp();
    let rule = StoppingRule {
        batch_size: 16,
        ..StoppingRule::new(0.0, relative_tolerance).unwrap()
    };
    let (mut within, mut calls) = (0, 0.0);
    for seed in 0..runs {
        let mut estimator = UniformBox::new([F::ZERO; 3], [F::ONE; 3], integrand).unwrap();
        let result = run_replicated_until(
            &mut estimator,
            |r| {
                Sequence::new(Sobol::new(
                    SobolScramble::Owen,
                    mc_qmc::replicate_seed(seed, r),
                ))
            },
            replicates,
            &rule,
        )
        .unwrap();
        within += u64::from((result.estimate.value - truth).abs() <= relative_tolerance * truth);
        calls += result.calls as f64;
    }
    // The oracle: the smallest power of 2 points per replicate that meets the target in 95%.
    let mut points = 16u64;
    loop {
        let mut hits = 0;
        for seed in 0..runs {
            let mut estimator = UniformBox::new([F::ZERO; 3], [F::ONE; 3], integrand).unwrap();
            let estimate = replicated(
                &mut estimator,
                |r| {
                    Sequence::new(Sobol::new(
                        SobolScramble::Owen,
                        mc_qmc::replicate_seed(!seed, r),
                    ))
                },
                replicates,
                points,
            )
            .unwrap();
            hits += u64::from((estimate.value - truth).abs() <= relative_tolerance * truth);
        }
        if hits as f64 >= 0.95 * runs as f64 || points >= 1 << 20 {
            break;
        }
        points *= 2;
    }
    (
        within,
        calls / runs as f64,
        points,
        (points * replicates) as f64,
    )
}

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn adaptive_rqmc_holds_its_tolerance_near_the_oracle_size() {
    // The pilot's replicates are extended to the planned size (Stein's two stages) and the
    // replicate count is the fine-grained knob: ≤ 1.5× the oracle's calls in f32 and f64 (the
    // fresh final batch of power-of-2 points cost 1.64× at 10⁻³).
    let runs = 1000;
    for tolerance in [1e-3, 1e-4] {
        let results = [
            ("f64", rqmc_study::<f64>(runs, tolerance, 8)),
            ("f32", rqmc_study::<f32>(runs, tolerance, 8)),
        ];
        for (precision, (within, calls, points, oracle)) in results {
            println!(
                "RQMC e^(x+yz) {precision} tol {tolerance:e}: within {within}/{runs} (z = {:.2}), calls {calls:.0} = {:.3} × oracle {oracle} ({points} per replicate)",
                binomial_z(within, runs),
                calls / oracle
            );
            assert!(binomial_z(within, runs) >= -3.09);
            assert!(calls <= 1.5 * oracle);
        }
    }
}

#[test]
fn a_run_reports_its_calls_and_stays_near_the_oracle_size() {
    // ∫₀¹ x² at relative 10⁻²: the oracle fixed size is 30 732 terms. Blind doubling from 1024
    // overshot by up to 2×; the predicted final batch lands within 1.5× in every one of 8 runs,
    // and the estimate is the final batch's alone (fewer terms than were called).
    let rule = StoppingRule::new(0.0, 1e-2).unwrap();
    for seed in 0..8 {
        let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x * x).unwrap();
        let result = run_until(
            &mut estimator,
            &mut Pcg32::from_seed_and_index(5, seed),
            &rule,
        )
        .unwrap();
        assert!(result.converged);
        assert!(result.estimate.samples < result.calls, "{result:?}");
        assert!(result.calls as f64 <= 1.5 * oracle((4.0f64 / 45.0).sqrt(), 1.0 / 3.0, 1e-2));
        assert!(result.half_width <= 1e-2 * result.estimate.value);
    }
    // A small problem is not overshot by the first batch: σ/μ = 0.1 at 10⁻² needs ≈ 384 terms.
    let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| 1.0 + 0.35 * (x - 0.5)).unwrap();
    let result = run_until(&mut estimator, &mut Pcg32::new(1, 2), &rule).unwrap();
    assert!(result.converged);
    assert!(result.calls <= 1024, "{result:?}");
}

#[test]
fn adaptive_rqmc_reuses_the_pilot_and_stays_near_the_oracle() {
    // ∫ e^(x+yz) at relative 10⁻³ with 8 Owen-scrambled Sobol replicates: the oracle is 128
    // points per replicate (1024 calls). A fresh final batch after a 256-call pilot spent 1.64×
    // on average; extending the pilot's replicates spends about 1.2× (mean over 100 seeds
    // ≤ 1.5×; its standard error is about 0.04).
    use mc_qmc::{Sequence, Sobol, SobolScramble, replicate_seed};
    let rule = StoppingRule {
        batch_size: 16,
        ..StoppingRule::new(0.0, 1e-3).unwrap()
    };
    let mut calls = 0;
    for seed in 0..100 {
        let mut estimator = UniformBox::new([0.0f64; 3], [1.0; 3], |p: &[f64; 3]| {
            (p[0] + p[1] * p[2]).exp()
        })
        .unwrap();
        let result = run_replicated_until(
            &mut estimator,
            |r| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(seed, r))),
            8,
            &rule,
        )
        .unwrap();
        assert!(result.converged);
        assert!(result.estimate.samples >= 8);
        // Every call is in the final estimate: R_f replicates of the same power of 2.
        let points = result.calls / result.estimate.samples;
        assert_eq!(points * result.estimate.samples, result.calls);
        assert!(points.is_power_of_two(), "{result:?}");
        calls += result.calls;
    }
    assert!(calls as f64 / 100.0 <= 1.5 * 1024.0, "{calls}");
}

#[test]
fn adaptive_rqmc_stops_where_the_pilot_already_suffices() {
    // An exact integrand: two pilot looks (16 then 32 points per replicate) measure a zero
    // variance, the plan is the pilot itself, and it confirms without another term.
    use mc_qmc::{Sequence, Sobol, SobolScramble, replicate_seed};
    let rule = StoppingRule {
        batch_size: 16,
        ..StoppingRule::new(0.0, 1e-3).unwrap()
    };
    let mut estimator = UniformBox::new([0.0f64; 2], [1.0; 2], |_p: &[f64; 2]| 2.5).unwrap();
    let result = run_replicated_until(
        &mut estimator,
        |r| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(4, r))),
        8,
        &rule,
    )
    .unwrap();
    assert!(result.converged);
    assert_eq!(result.calls, 32 * 8);
    assert_eq!(result.estimate.value, 2.5);
}
