//! RMSE against N on a smooth product integrand, over independent randomizations: the
//! log–log slope is measured over N = 2⁶..2¹⁴ and asserted with a margin.

use mc_qmc::{
    Halton, HaltonScramble, Independent, Kronecker, OwenSobol, PointSet, Sobol, SobolScramble,
    Stratified,
};

/// f(x) = Π_j (1 + w_j·((π/2)·sin(π x_j) − 1)) with product weights w_j = 1/(j+1)²: smooth,
/// ∫ f = 1 over [0,1]^d. (Unweighted, w_j = 1, the slopes over this range of N are still
/// pre-asymptotic for d ≥ 4: about −1.13 at d = 4.)
fn integrand(point: &[f64]) -> f64 {
    point
        .iter()
        .enumerate()
        .map(|(j, &x)| {
            let weight = 1.0 / ((j as f64 + 1.0) * (j as f64 + 1.0));
            1.0 + weight * (core::f64::consts::FRAC_PI_2 * (core::f64::consts::PI * x).sin() - 1.0)
        })
        .product()
}

// These sweeps take about a minute unoptimized: they run with `cargo test --release`.

const REPLICATES: u64 = 32;
const LOG2_N: core::ops::RangeInclusive<u32> = 6..=14;

/// Least-squares slope of log2(RMSE) against log2(N).
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    sxy / sxx
}

/// RMSE of the nested prefix estimates at N = 2^k, over `REPLICATES` seeds of `make`.
fn measured_slope<P: PointSet<f64>>(make: impl Fn(u64) -> P, dimensions: u32) -> f64 {
    let max_n = 1u64 << LOG2_N.end();
    let mut squared_errors = vec![0.0f64; *LOG2_N.end() as usize + 1];
    let mut point = vec![0.0f64; dimensions as usize];
    for replicate in 0..REPLICATES {
        let set = make(0x5eed_0000 + replicate);
        let mut sum = 0.0;
        for i in 0..max_n {
            for (d, x) in point.iter_mut().enumerate() {
                *x = set.sample(i, d as u32).unwrap();
            }
            sum += integrand(&point);
            let n = i + 1;
            if n.is_power_of_two() && LOG2_N.contains(&n.trailing_zeros()) {
                let error = sum / n as f64 - 1.0;
                squared_errors[n.trailing_zeros() as usize] += error * error;
            }
        }
    }
    let fit: Vec<(f64, f64)> = LOG2_N
        .map(|k| {
            (
                k as f64,
                (squared_errors[k as usize] / REPLICATES as f64)
                    .sqrt()
                    .log2(),
            )
        })
        .collect();
    slope(&fit)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow unoptimized: run with --release")]
fn owen_sobol_converges_at_about_n_to_the_minus_three_halves() {
    for d in 2..=5 {
        let s = measured_slope(|seed| Sobol::new(SobolScramble::Owen, seed), d);
        println!("Owen Sobol, d = {d}: slope {s:.3}");
        assert!(s <= -1.2, "Owen Sobol d = {d}: slope {s}");
    }
    for d in 2..=4 {
        let s = measured_slope(OwenSobol::new, d);
        println!("padded Owen Sobol, d = {d}: slope {s:.3}");
        assert!(s <= -1.2, "padded Owen Sobol d = {d}: slope {s}");
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow unoptimized: run with --release")]
fn independent_and_plain_monte_carlo_converge_at_n_to_the_minus_one_half() {
    for d in [2, 5] {
        let s = measured_slope(Independent::new, d);
        println!("independent, d = {d}: slope {s:.3}");
        assert!((-0.7..=-0.3).contains(&s), "independent d = {d}: slope {s}");
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow unoptimized: run with --release")]
fn other_randomized_sets_beat_monte_carlo() {
    for d in [2, 4] {
        let xor = measured_slope(|seed| Sobol::new(SobolScramble::DigitalShift, seed), d);
        let halton = measured_slope(|seed| Halton::new(HaltonScramble::Owen, seed), d);
        let permuted = measured_slope(
            |seed| Halton::new(HaltonScramble::DigitPermutation, seed),
            d,
        );
        let kronecker = measured_slope(|seed| Kronecker::roberts(d, seed).unwrap(), d);
        println!(
            "d = {d}: xor Sobol {xor:.3}, Owen Halton {halton:.3}, permuted Halton {permuted:.3}, R_d {kronecker:.3}"
        );
        for (name, s) in [
            ("xor Sobol", xor),
            ("Owen Halton", halton),
            ("permuted Halton", permuted),
            ("R_d", kronecker),
        ] {
            assert!(s <= -0.8, "{name}, d = {d}: slope {s}");
        }
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow unoptimized: run with --release")]
fn jittered_2d_converges_at_n_to_the_minus_one() {
    // N = 4^k points on a 2^k × 2^k grid: the theory gives N^(−1/2 − 1/d) = N^(−1) in 2D.
    let mut fit = Vec::new();
    for k in 3..=7u32 {
        let side = 1u32 << k;
        let n = (side * side) as u64;
        let mut squared = 0.0;
        for replicate in 0..REPLICATES {
            let set = Stratified::new_2d(side, side, replicate).unwrap();
            let mut sum = 0.0;
            for i in 0..n {
                let p: [f64; 2] = set.sample_2d(i, 0).unwrap();
                sum += integrand(&p);
            }
            squared += (sum / n as f64 - 1.0).powi(2);
        }
        fit.push((
            (n as f64).log2(),
            (squared / REPLICATES as f64).sqrt().log2(),
        ));
    }
    let s = slope(&fit);
    println!("jittered 2D: slope {s:.3}");
    assert!((-1.25..=-0.8).contains(&s), "jittered 2D: slope {s}");
}
