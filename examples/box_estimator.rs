//! The seed notes' N-dimensional basic estimator: F_N = V/N Σ f(Xᵢ) on a box, V = Π (bᵢ − aᵢ).
//!
//! A 5-D integral with a known answer, ∫ over [0, π/2]⁵ of Π sin xᵢ = 1, by plain Monte Carlo
//! on PCG32 and by randomized QMC on Owen-scrambled Sobol points (Joe–Kuo, 5 dimensions), at
//! equal N. Prints the
//! estimate of each, then the RMSE over 32 independent seeds / scrambles against N.
//!
//! Run: `cargo run --release --example box_estimator` (`-- --quick` for a smaller table).

use montecarlo::Pcg32;
use montecarlo::estimate::{Estimator, UniformBox, replicated};
use montecarlo::qmc::{Sequence, Sobol, SobolScramble};

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

fn product_of_sines(point: &[f64; 5]) -> f64 {
    point.iter().map(|x| x.sin()).product()
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let exact = 1.0;
    let mut estimator =
        UniformBox::new([0.0; 5], [HALF_PI; 5], product_of_sines).expect("a valid box");
    println!(
        "∫ over [0, π/2]⁵ of Π sin xᵢ = 1, box volume V = (π/2)⁵ = {:.4}\n",
        estimator.volume()
    );

    let n = 1 << 14;
    let plain = estimator.estimate(&mut Pcg32::new(42, 54), n);
    println!(
        "plain MC,   N = {n}: {:.6} ± {:.2e} (error {:+.2e})",
        plain.value,
        plain.standard_error(),
        plain.value - exact
    );
    // Randomized QMC: 16 independent Owen scrambles of N/16 points, a t-interval over them.
    let rqmc = replicated(
        &mut estimator,
        |r| Sequence::new(Sobol::new(SobolScramble::Owen, r)),
        16,
        n / 16,
    )
    .expect("positive counts");
    println!(
        "Owen Sobol, N = {n} (16 scrambles × {}): {:.6} ± {:.2e} (error {:+.2e})\n",
        n / 16,
        rqmc.value,
        rqmc.standard_error(),
        rqmc.value - exact
    );

    let replicates = 32u64;
    let max_log2 = if quick { 12 } else { 18 };
    println!(
        "{:>8} {:>14} {:>16} {:>8}",
        "N", "RMSE plain MC", "RMSE Owen Sobol", "ratio"
    );
    for log2_n in (6..=max_log2).step_by(2) {
        let n = 1u64 << log2_n;
        let (mut plain_squared, mut sobol_squared) = (0.0, 0.0);
        for r in 0..replicates {
            let plain = estimator.estimate(&mut Pcg32::from_seed_and_index(7, r), n);
            let sobol = estimator.estimate(
                &mut Sequence::new(Sobol::new(SobolScramble::Owen, 1000 + r)),
                n,
            );
            plain_squared += (plain.value - exact).powi(2);
            sobol_squared += (sobol.value - exact).powi(2);
        }
        let plain_rmse = (plain_squared / replicates as f64).sqrt();
        let sobol_rmse = (sobol_squared / replicates as f64).sqrt();
        println!(
            "{n:>8} {plain_rmse:>14.3e} {sobol_rmse:>16.3e} {:>8.1}",
            plain_rmse / sobol_rmse
        );
    }
}
