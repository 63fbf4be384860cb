//! The seed notes' first two lessons: the Monte Carlo estimator F_N = 1/N Σ f(Xᵢ)/p(Xᵢ), and its
//! basic uniform form (b − a)/N Σ f(Xᵢ) on [a, b].
//!
//! Estimates ∫₀^π sin x dx = 2, prints the estimate, its standard error and 95% interval, then a
//! table of the RMSE against N over 64 independent seeds, with the fitted log–log slope: the
//! N^(−1/2) law.
//!
//! Run: `cargo run --release --example basic_estimator` (`-- --quick` for a smaller table).

use montecarlo::Pcg32;
use montecarlo::estimate::{Estimator, UniformInterval};

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (a, b) = (0.0f64, core::f64::consts::PI);
    let exact = 2.0;

    let mut estimator = UniformInterval::new(a, b, f64::sin).expect("a valid interval");
    let estimate = estimator.estimate(&mut Pcg32::new(42, 54), 100_000);
    let interval = estimate
        .confidence_interval(0.95)
        .expect("0.95 is a valid level");
    println!("∫₀^π sin x dx by (b − a)/N Σ sin(Xᵢ), N = 100000");
    println!("  estimate       {:.6}", estimate.value);
    println!("  standard error {:.6}", estimate.standard_error());
    println!(
        "  95% interval   [{:.6}, {:.6}]",
        interval.lower, interval.upper
    );
    println!(
        "  exact          {exact:.6}   (error {:+.2e})\n",
        estimate.value - exact
    );

    let seeds = 64u64;
    let max_log2 = if quick { 14 } else { 20 };
    println!(
        "{:>9} {:>12} {:>14} {:>12}",
        "N", "RMSE", "mean σ̂", "RMSE·√N"
    );
    let mut points = Vec::new();
    for log2_n in (4..=max_log2).step_by(2) {
        let n = 1u64 << log2_n;
        let mut squared_error = 0.0;
        let mut mean_standard_error = 0.0;
        for seed in 0..seeds {
            let estimate = estimator.estimate(&mut Pcg32::from_seed_and_index(2026, seed), n);
            squared_error += (estimate.value - exact).powi(2);
            mean_standard_error += estimate.standard_error();
        }
        let rmse = (squared_error / seeds as f64).sqrt();
        mean_standard_error /= seeds as f64;
        println!(
            "{n:>9} {rmse:>12.3e} {mean_standard_error:>14.3e} {:>12.4}",
            rmse * (n as f64).sqrt()
        );
        points.push(((n as f64).ln(), rmse.ln()));
    }
    println!(
        "\nfitted slope of log RMSE against log N: {:.3} (theory −0.5)",
        fitted_slope(&points)
    );
}

/// The least-squares slope of y on x.
fn fitted_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / n;
    let covariance: f64 = points.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    let variance: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    covariance / variance
}
